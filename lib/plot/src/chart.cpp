#include "peptkit/plot/chart.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "peptkit/core/error.hpp"
#include "peptkit/plot/palette.hpp"
#include "peptkit/plot/ticks.hpp"

#ifdef PEPTKIT_HAVE_CAIRO
#include <cairo.h>

#include "canvas.hpp"
#endif

namespace peptkit::plot {

namespace {

struct Range {
    double lo = 0.0, hi = 1.0;
};

// The data range of one axis, padded and extended to the ticks.
Range axis_range(const Axis& axis, const std::vector<double>& values) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (!(lo <= hi)) lo = hi = axis.log ? 1.0 : 0.0;
    Range r;
    if (axis.log) {
        double l0 = std::log10(lo), l1 = std::log10(hi);
        if (l1 - l0 < 1e-9) {
            l0 -= 0.5;
            l1 += 0.5;
        }
        const double pad = 0.05 * (l1 - l0);
        r = {std::pow(10.0, l0 - pad), std::pow(10.0, l1 + pad)};
    } else {
        if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
            lo -= 0.5;
            hi += 0.5;
        }
        const double pad = 0.08 * (hi - lo);
        r = {lo - pad, hi + pad};
        if (lo >= 0.0 && r.lo < 0.0) r.lo = 0.0;
    }
    if (axis.min) r.lo = *axis.min;
    if (axis.max) r.hi = *axis.max;
    if (!(r.hi > r.lo))
        throw core::ParameterError("plot: empty axis range for '" + axis.label + "'");
    return r;
}

#ifdef PEPTKIT_HAVE_CAIRO

using detail::Canvas;

void draw_marker(cairo_t* cr, double x, double y, std::size_t shape) {
    const double s = 4.5;
    switch (shape % 4) {
        case 0:
            cairo_arc(cr, x, y, s, 0, 2 * M_PI);
            break;
        case 1:
            cairo_rectangle(cr, x - s, y - s, 2 * s, 2 * s);
            break;
        case 2:
            cairo_move_to(cr, x, y - 1.3 * s);
            cairo_line_to(cr, x + 1.2 * s, y + 0.9 * s);
            cairo_line_to(cr, x - 1.2 * s, y + 0.9 * s);
            cairo_close_path(cr);
            break;
        default:
            cairo_move_to(cr, x, y - 1.3 * s);
            cairo_line_to(cr, x + 1.3 * s, y);
            cairo_line_to(cr, x, y + 1.3 * s);
            cairo_line_to(cr, x - 1.3 * s, y);
            cairo_close_path(cr);
            break;
    }
    cairo_fill(cr);
}

// A straight line in the colour set last.
void stroke_line(cairo_t* cr, double x0, double y0, double x1, double y1) {
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
}

// Where the plot area lies in the image, and how data values map onto it.
struct Frame {
    Range rx, ry;
    bool xlog = false, ylog = false;
    double left = 0.0, right = 0.0, top = 0.0, bottom = 0.0;

    static double map(double v, const Range& r, bool log, double a, double b) {
        const double f =
            log ? (std::log10(v) - std::log10(r.lo)) / (std::log10(r.hi) - std::log10(r.lo))
                : (v - r.lo) / (r.hi - r.lo);
        return a + f * (b - a);
    }
    double px(double v) const { return map(v, rx, xlog, left, right); }
    double py(double v) const { return map(v, ry, ylog, bottom, top); }
};

// The plot area: room on the left for the widest y tick label and the y label, below for the
// x labels, above for the title.
Frame lay_out(const Canvas& p, const Chart& c, const Range& rx, const Range& ry,
              const std::vector<double>& ty, int width, int height) {
    double ylabel_w = 0.0;
    for (double v : ty) ylabel_w = std::max(ylabel_w, p.plain_text_width(tick_label(v)));
    Frame f;
    f.rx = rx;
    f.ry = ry;
    f.xlog = c.x.log;
    f.ylog = c.y.log;
    f.left = 30.0 + ylabel_w + (c.y.label.empty() ? 0.0 : 22.0);
    f.right = width - 20.0;
    f.top = c.title.empty() ? 20.0 : 44.0;
    f.bottom = height - (c.x.label.empty() ? 36.0 : 58.0);
    return f;
}

// Grid lines, ticks with their labels, and the frame of the plot area.
void draw_axes(const Canvas& p, const Frame& f, const std::vector<double>& tx,
               const std::vector<double>& ty) {
    cairo_t* cr = p.cr();
    cairo_set_line_width(cr, 1.0);
    for (double v : tx) {
        const double X = std::round(f.px(v)) + 0.5;
        cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
        stroke_line(cr, X, f.top, X, f.bottom);
        cairo_set_source_rgb(cr, 0, 0, 0);
        stroke_line(cr, X, f.bottom, X, f.bottom + 5);
        p.plain_text(tick_label(v), X, f.bottom + 8, 0.5, 0.0);
    }
    for (double v : ty) {
        const double Y = std::round(f.py(v)) + 0.5;
        cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
        stroke_line(cr, f.left, Y, f.right, Y);
        cairo_set_source_rgb(cr, 0, 0, 0);
        stroke_line(cr, f.left - 5, Y, f.left, Y);
        p.plain_text(tick_label(v), f.left - 8, Y, 1.0, 0.5);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_rectangle(cr, f.left + 0.5, f.top + 0.5, f.right - f.left, f.bottom - f.top);
    cairo_stroke(cr);
}

// The axis labels (y rotated) and the title, a little larger.
void draw_labels(Canvas& p, const Chart& c, const Frame& f, int height, double fs) {
    cairo_t* cr = p.cr();
    if (!c.x.label.empty())
        p.plain_text(c.x.label, 0.5 * (f.left + f.right), height - 26.0, 0.5, 0.0);
    if (!c.y.label.empty()) {
        cairo_save(cr);
        cairo_translate(cr, 16.0, 0.5 * (f.top + f.bottom));
        cairo_rotate(cr, -M_PI / 2);
        p.plain_text(c.y.label, 0.0, 0.0, 0.5, 0.5);
        cairo_restore(cr);
    }
    if (!c.title.empty()) {
        p.set_font_size(fs + 3);
        p.plain_text(c.title, 0.5 * (f.left + f.right), 14.0, 0.5, 0.0);
        p.set_font_size(fs);
    }
}

// The series, clipped to the plot area: lines broken at non-finite points, then markers.
void draw_series(const Canvas& p, const Chart& c, const Frame& f) {
    cairo_t* cr = p.cr();
    cairo_save(cr);
    cairo_rectangle(cr, f.left, f.top, f.right - f.left, f.bottom - f.top);
    cairo_clip(cr);
    for (std::size_t k = 0; k < c.series.size(); ++k) {
        const Series& s = c.series[k];
        const Rgb col = series_colour(k);
        cairo_set_source_rgb(cr, col.r, col.g, col.b);
        if (s.lines && s.x.size() > 1) {
            cairo_set_line_width(cr, 2.0);
            bool pen = false;
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
                    pen = false;
                    continue;
                }
                if (pen) {
                    cairo_line_to(cr, f.px(s.x[i]), f.py(s.y[i]));
                } else {
                    cairo_move_to(cr, f.px(s.x[i]), f.py(s.y[i]));
                }
                pen = true;
            }
            cairo_stroke(cr);
        }
        if (s.markers) {
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
                    draw_marker(cr, f.px(s.x[i]), f.py(s.y[i]), k);
                }
            }
        }
    }
    cairo_restore(cr);
}

// How much of the series a box at (cx, cy) of size bw x bh would hide: the markers (20 each)
// and the lines sampled at 20 points per segment (1 each).
int hidden_by_box(const Chart& c, const Frame& f, double cx, double cy, double bw, double bh) {
    int hidden = 0;
    for (const auto& s : c.series) {
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            const bool segment = s.lines && i + 1 < s.x.size();
            const int steps = segment ? 20 : 1;
            for (int k = 0; k < steps; ++k) {
                const double t = static_cast<double>(k) / steps;
                const double X =
                    segment ? f.px(s.x[i]) + t * (f.px(s.x[i + 1]) - f.px(s.x[i])) : f.px(s.x[i]);
                const double Y =
                    segment ? f.py(s.y[i]) + t * (f.py(s.y[i + 1]) - f.py(s.y[i])) : f.py(s.y[i]);
                if (X > cx - 6 && X < cx + bw + 6 && Y > cy - 6 && Y < cy + bh + 6) {
                    hidden += k == 0 ? 20 : 1;  // a marker counts more than a line
                }
            }
        }
    }
    return hidden;
}

// The legend inside the plot, in the corner that hides the fewest points of the series.
void draw_legend(const Canvas& p, const Chart& c, const Frame& f, double fs) {
    cairo_t* cr = p.cr();
    double lw = 0.0;
    for (const auto& s : c.series) lw = std::max(lw, p.plain_text_width(s.label));
    const double row = fs + 6.0;
    const double bw = lw + 46.0, bh = row * static_cast<double>(c.series.size()) + 8.0;
    double bx = f.left + 10.0, by = f.top + 10.0;
    int fewest = std::numeric_limits<int>::max();
    for (int corner = 0; corner < 4; ++corner) {
        const double cx = corner % 2 == 0 ? f.left + 10.0 : f.right - 10.0 - bw;
        const double cy = corner < 2 ? f.top + 10.0 : f.bottom - 10.0 - bh;
        const int hidden = hidden_by_box(c, f, cx, cy, bw, bh);
        if (hidden < fewest) {
            fewest = hidden;
            bx = cx;
            by = cy;
        }
    }
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < c.series.size(); ++k) {
        const Rgb col = series_colour(k);
        const double yk = by + 4.0 + row * (static_cast<double>(k) + 0.5);
        cairo_set_source_rgb(cr, col.r, col.g, col.b);
        if (c.series[k].lines) {
            cairo_set_line_width(cr, 2.0);
            stroke_line(cr, bx + 6.0, yk, bx + 32.0, yk);
        }
        if (c.series[k].markers) draw_marker(cr, bx + 19.0, yk, k);
        cairo_set_source_rgb(cr, 0, 0, 0);
        p.plain_text(c.series[k].label, bx + 40.0, yk, 0.0, 0.5);
    }
}

#endif

// Checks that the series can be drawn, and collects all their x and y values.
void collect_values(const Chart& c, std::vector<double>& xs, std::vector<double>& ys) {
    if (c.series.empty()) throw core::ParameterError("plot: no series to draw");
    for (const auto& s : c.series) {
        if (s.x.size() != s.y.size()) {
            throw core::ParameterError("plot: series '" + s.label + "' has " +
                                       std::to_string(s.x.size()) + " x values and " +
                                       std::to_string(s.y.size()) + " y values");
        }
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if ((c.x.log && !(s.x[i] > 0.0)) || (c.y.log && !(s.y[i] > 0.0))) {
                throw core::ParameterError("plot: series '" + s.label +
                                           "' has a value <= 0 on a logarithmic axis");
            }
        }
        xs.insert(xs.end(), s.x.begin(), s.x.end());
        ys.insert(ys.end(), s.y.begin(), s.y.end());
    }
}

}  // namespace

void Chart::write_png(const std::string& path, int width, int height,
                      const std::string& provenance) const {
    std::vector<double> xs, ys;
    collect_values(*this, xs, ys);
    if (width < 200 || height < 150) throw core::ParameterError("plot: image too small");
    const Range rx = axis_range(x, xs);
    const Range ry = axis_range(y, ys);
#ifndef PEPTKIT_HAVE_CAIRO
    (void)rx;
    (void)ry;
    (void)provenance;
    throw core::OutputError(path + ": this build has no Cairo, so it cannot write PNG figures");
#else
    Canvas p(width, height);
    cairo_set_source_rgb(p.cr(), 1, 1, 1);
    cairo_paint(p.cr());
    const double fs = 13.0;
    p.set_font_size(fs);

    const std::vector<double> tx = x.log ? log_ticks(rx.lo, rx.hi) : nice_ticks(rx.lo, rx.hi);
    const std::vector<double> ty = y.log ? log_ticks(ry.lo, ry.hi) : nice_ticks(ry.lo, ry.hi);
    const Frame f = lay_out(p, *this, rx, ry, ty, width, height);
    draw_axes(p, f, tx, ty);
    draw_labels(p, *this, f, height, fs);
    draw_series(p, *this, f);
    draw_legend(p, *this, f, fs);

    p.write_png(path, provenance);
#endif
}

}  // namespace peptkit::plot
