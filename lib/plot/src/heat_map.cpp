#include "peptkit/plot/heat_map.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "canvas.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/plot/ticks.hpp"

namespace peptkit::plot {

namespace {

// The colour range: the fixed ends where given, the finite data's otherwise.
std::pair<double, double> colour_range(const HeatMap& m) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, big = 0.0;
    for (double v : m.values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        big = std::max(big, std::abs(v));
    }
    if (m.scale == ColourScale::diverging) {
        lo = -big;
        hi = big;
    }
    if (!m.min && !m.max && !(hi > lo)) {
        const double span = lo != 0.0 ? 0.5 * std::abs(lo) : 0.5;
        lo -= span;
        hi += span;
    }
    if (m.min) lo = *m.min;
    if (m.max) hi = *m.max;
    if (!(hi > lo)) {
        throw core::ParameterError("heat map: empty colour range [" + tick_label(lo) + ", " +
                                   tick_label(hi) + "]");
    }
    return {lo, hi};
}

void validate(const HeatMap& m, double plot_size, double scale) {
    if (m.nx == 0 || m.ny == 0) throw core::ParameterError("heat map: no cells to draw");
    if (m.values.size() != m.nx * m.ny) {
        throw core::ParameterError("heat map: " + std::to_string(m.values.size()) + " values for " +
                                   std::to_string(m.nx) + " x " + std::to_string(m.ny) + " cells");
    }
    if (!(m.dx > 0.0) || !(m.dy > 0.0) || !std::isfinite(m.dx) || !std::isfinite(m.dy) ||
        !std::isfinite(m.x0) || !std::isfinite(m.y0)) {
        throw core::ParameterError("heat map: the cell size must be > 0 and the corner finite");
    }
    if (std::none_of(m.values.begin(), m.values.end(), [](double v) { return std::isfinite(v); })) {
        throw core::ParameterError("heat map '" + m.title + "': no cell has a value (all NaN)");
    }
    if (m.arrow_u.size() != m.arrow_v.size() ||
        (!m.arrow_u.empty() && m.arrow_u.size() != m.values.size())) {
        throw core::ParameterError("heat map: arrows need two components per cell (" +
                                   std::to_string(m.values.size()) + " each), got " +
                                   std::to_string(m.arrow_u.size()) + " and " +
                                   std::to_string(m.arrow_v.size()));
    }
    if ((m.min && !std::isfinite(*m.min)) || (m.max && !std::isfinite(*m.max))) {
        throw core::ParameterError("heat map: a fixed colour range must be finite");
    }
    if (!(plot_size >= 50.0 && plot_size <= 4000.0) || !(scale > 0.0 && scale <= 8.0)) {
        throw core::ParameterError(
            "heat map: plot size must be in [50, 4000] points, scale in (0, 8]");
    }
}

// Ticks over [lo, hi] no closer than `min_gap` pixels at `ppu` pixels per unit.
std::vector<double> spaced_ticks(double lo, double hi, double length_px, double min_gap,
                                 const std::function<double(double)>& label_size) {
    for (int target = std::clamp(static_cast<int>(length_px / min_gap), 2, 8); target >= 2;
         --target) {
        std::vector<double> t = nice_ticks(lo, hi, target);
        if (t.size() < 2) return t;
        const double gap = (t[1] - t[0]) / (hi - lo) * length_px;
        double widest = 0.0;
        for (double v : t) widest = std::max(widest, label_size(v));
        if (gap >= widest + 0.5 * min_gap || target == 2) return t;
    }
    return {};
}

// A tick label as printed: a true minus sign (U+2212) instead of the hyphen.
std::string printed(double v) {
    std::string t = tick_label(v);
    if (!t.empty() && t[0] == '-') t.replace(0, 1, "\u2212");
    return t;
}

// The power of ten taken out of the colour bar's labels (into its title) when they would be
// very small or large numbers: 0 when none is needed.
int common_exponent(const std::vector<double>& ticks) {
    double big = 0.0;
    for (double v : ticks) big = std::max(big, std::abs(v));
    if (big == 0.0 || (big >= 1e-2 && big < 1e4)) return 0;
    return static_cast<int>(std::floor(std::log10(big) + 1e-9));
}

}  // namespace

#ifdef PEPTKIT_HAVE_CAIRO

namespace {

using detail::Canvas;

constexpr Rgb ink{0.0, 0.0, 0.0};
constexpr Rgb paper{1.0, 1.0, 1.0};

struct Fonts {
    double tick, label, title;
};

// Everything measured before the image exists: sizes in pixels.
struct Plan {
    HeatMapLayout layout;
    std::vector<double> xticks, yticks, bticks;
    double u = 1.0;  // pixels per point
    Fonts fonts{};
    double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
    double title_x = 0, title_y = 0;
    double ylabel_x = 0, vlabel_x = 0, xlabel_y = 0;
    bool has_nan = false;
    int bar_exponent = 0;     // the colour bar's labels are in units of 10^bar_exponent
    std::string value_label;  // with that power of ten, if any
    std::string bar_label(double v) const { return printed(v / std::pow(10.0, bar_exponent)); }
};

// Pixels of the map's area: cells of a whole number of pixels when they are square and at
// least 4 pixels wide, so that every cell has the same size.
double pixels_per_mm(const HeatMap& m, double longest_px) {
    const double wmm = static_cast<double>(m.nx) * m.dx, hmm = static_cast<double>(m.ny) * m.dy;
    double ppm = longest_px / std::max(wmm, hmm);
    if (m.dx == m.dy && std::floor(m.dx * ppm) >= 4.0) ppm = std::floor(m.dx * ppm) / m.dx;
    return ppm;
}

Plan plan_layout(const HeatMap& m, double plot_size, double scale) {
    Plan p;
    p.u = scale;
    const double u = scale;
    p.fonts = {10.5 * u, 12.0 * u, 13.0 * u};
    const auto [vlo, vhi] = colour_range(m);
    HeatMapLayout& L = p.layout;
    L.value_min = vlo;
    L.value_max = vhi;
    p.has_nan =
        std::any_of(m.values.begin(), m.values.end(), [](double v) { return std::isnan(v); });

    const double ppm = pixels_per_mm(m, plot_size * u);
    L.pixels_per_mm = ppm;
    const int pw = static_cast<int>(std::lround(static_cast<double>(m.nx) * m.dx * ppm));
    const int ph = static_cast<int>(std::lround(static_cast<double>(m.ny) * m.dy * ppm));
    p.x_lo = m.x0;
    p.x_hi = m.x0 + static_cast<double>(m.nx) * m.dx;
    p.y_lo = m.y0;
    p.y_hi = m.y0 + static_cast<double>(m.ny) * m.dy;

    // Measuring needs a context: a scratch one.
    Canvas scratch(1, 1);
    scratch.set_font_size(p.fonts.tick);
    const double tick_h = scratch.line_height();
    auto width_of = [&scratch](double v) { return scratch.text_width(printed(v)); };
    auto height_of = [tick_h](double) { return tick_h; };
    p.xticks = spaced_ticks(p.x_lo, p.x_hi, pw, 40.0 * u, width_of);
    p.yticks = spaced_ticks(p.y_lo, p.y_hi, ph, 28.0 * u, height_of);
    p.bticks = spaced_ticks(vlo, vhi, ph, 28.0 * u, height_of);
    double ytick_w = 0.0, btick_w = 0.0;
    for (double v : p.yticks) ytick_w = std::max(ytick_w, width_of(v));
    p.bar_exponent = common_exponent(p.bticks);
    p.value_label = m.value_label;
    if (p.bar_exponent != 0) {
        const std::string power = "\u00d710^{" + printed(p.bar_exponent) + "}";
        p.value_label = m.value_label.empty() ? power : m.value_label + " (" + power + ")";
    }
    for (double v : p.bticks) btick_w = std::max(btick_w, scratch.text_width(p.bar_label(v)));
    const double nan_w = p.has_nan ? scratch.text_width("no data") : 0.0;
    scratch.set_font_size(p.fonts.label);
    const double label_h = scratch.line_height();
    const double ylabel_w = scratch.text_width(m.y_label);
    const double vlabel_w = scratch.text_width(p.value_label);
    scratch.set_font_size(p.fonts.title);
    const double title_h = m.title.empty() ? 0.0 : scratch.line_height();
    const double title_w = m.title.empty() ? 0.0 : scratch.text_width(m.title);

    const double pad = 8.0 * u, tick_len = 4.0 * u, gap = 3.0 * u;
    // Horizontally: [pad][y label][gap][y tick labels][gap][ticks][map][bar gap][bar][ticks]
    // [gap][bar tick labels][gap][value label][pad].
    double left = pad + (m.y_label.empty() ? 0.0 : label_h + 2.0 * gap) + ytick_w + gap + tick_len;
    const double centre_offset = 0.5 * pw;
    if (left + centre_offset - 0.5 * title_w < pad) left = pad + 0.5 * title_w - centre_offset;
    double top = pad + (m.title.empty() ? 0.5 * tick_h : title_h + 8.0 * u);
    // Rotated labels longer than the map is high stick out above and below it.
    const double overhang = 0.5 * (std::max(ylabel_w, vlabel_w) - ph);
    top = std::max(top, pad + overhang);

    L.plot_left = static_cast<int>(std::lround(left));
    L.plot_top = static_cast<int>(std::lround(top));
    L.plot_right = L.plot_left + pw;
    L.plot_bottom = L.plot_top + ph;
    L.bar_left = L.plot_right + static_cast<int>(std::lround(14.0 * u));
    L.bar_right = L.bar_left + static_cast<int>(std::lround(12.0 * u));
    L.bar_top = L.plot_top;
    L.bar_bottom = L.plot_bottom;

    p.ylabel_x = pad + 0.5 * label_h;
    p.vlabel_x = L.bar_right + tick_len + gap + btick_w + 2.0 * gap + 0.5 * label_h;
    double right = p.value_label.empty() ? L.bar_right + tick_len + gap + btick_w + pad
                                         : p.vlabel_x + 0.5 * label_h + pad;
    L.nan_key = p.has_nan;
    const double swatch = 10.0 * u;
    if (p.has_nan) {
        L.nan_key_x = static_cast<int>(std::lround(L.bar_left + 0.5 * swatch));
        L.nan_key_y = static_cast<int>(std::lround(L.plot_bottom + tick_len + gap + 0.5 * tick_h));
        right = std::max(right, L.bar_left + swatch + gap + nan_w + pad);
    }
    p.title_x = L.plot_left + 0.5 * pw;
    p.title_y = pad;
    right = std::max(right, p.title_x + 0.5 * title_w + pad);

    p.xlabel_y = L.plot_bottom + tick_len + gap + tick_h + 6.0 * u;
    double bottom = m.x_label.empty() ? L.plot_bottom + tick_len + gap + tick_h + pad
                                      : p.xlabel_y + label_h + pad;
    bottom = std::max(bottom, L.plot_bottom + overhang + pad);
    L.width = static_cast<int>(std::ceil(right));
    L.height = static_cast<int>(std::ceil(bottom));

    L.column_edges.resize(m.nx + 1);
    for (std::size_t i = 0; i <= m.nx; ++i) {
        L.column_edges[i] =
            L.plot_left + static_cast<int>(std::lround(static_cast<double>(i) * m.dx * ppm));
    }
    L.column_edges[m.nx] = L.plot_right;
    L.row_edges.resize(m.ny + 1);
    for (std::size_t j = 0; j <= m.ny; ++j) {
        L.row_edges[j] =
            L.plot_bottom - static_cast<int>(std::lround(static_cast<double>(j) * m.dy * ppm));
    }
    L.row_edges[m.ny] = L.plot_top;
    return p;
}

double fraction(double v, double lo, double hi) {
    return std::isnan(v) ? v : (v - lo) / (hi - lo);
}

void fill_rect(cairo_t* cr, int x0, int y0, int x1, int y1) {
    cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    cairo_fill(cr);
}

void draw_cells(Canvas& c, const HeatMap& m, const HeatMapLayout& L) {
    cairo_t* cr = c.cr();
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (std::size_t i = 0; i < m.nx; ++i) {
        for (std::size_t j = 0; j < m.ny; ++j) {
            c.set_colour(
                colour_at(m.scale, fraction(m.values[i * m.ny + j], L.value_min, L.value_max)));
            fill_rect(cr, L.column_edges[i], L.row_edges[j + 1], L.column_edges[i + 1],
                      L.row_edges[j]);
        }
    }
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
}

// One arrow from (x0, y0) to (x1, y1), pixels: a shaft and a filled head.
void draw_arrow(cairo_t* cr, double x0, double y0, double x1, double y1, double u) {
    const double len = std::hypot(x1 - x0, y1 - y0);
    if (len < 1e-9) return;
    const double ex = (x1 - x0) / len, ey = (y1 - y0) / len;
    const double head = std::min(0.4 * len, 5.0 * u), half = 0.45 * head;
    const double bx = x1 - head * ex, by = y1 - head * ey;
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, bx, by);
    cairo_stroke(cr);
    cairo_move_to(cr, x1, y1);
    cairo_line_to(cr, bx - half * ey, by + half * ex);
    cairo_line_to(cr, bx + half * ey, by - half * ex);
    cairo_close_path(cr);
    cairo_fill(cr);
}

void draw_arrows(Canvas& c, const HeatMap& m, const HeatMapLayout& L, double u) {
    if (m.arrow_u.empty()) return;
    const std::size_t k = m.arrow_every > 0
                              ? m.arrow_every
                              : std::max<std::size_t>(1, (std::max(m.nx, m.ny) + 24) / 25);
    struct Arrow {
        double cx, cy, u, v;
        bool light;  // drawn light on a dark cell
    };
    std::vector<Arrow> arrows;
    double longest = 0.0;
    for (std::size_t i = k / 2; i < m.nx; i += k) {
        for (std::size_t j = k / 2; j < m.ny; j += k) {
            const std::size_t n = i * m.ny + j;
            const double au = m.arrow_u[n], av = m.arrow_v[n];
            if (!std::isfinite(au) || !std::isfinite(av) || !std::isfinite(m.values[n])) continue;
            const double cx = 0.5 * (L.column_edges[i] + L.column_edges[i + 1]);
            const double cy = 0.5 * (L.row_edges[j] + L.row_edges[j + 1]);
            const Rgb under = colour_at(m.scale, fraction(m.values[n], L.value_min, L.value_max));
            arrows.push_back({cx, cy, au, av, to_cielab(under).l < 50.0});
            longest = std::max(longest, std::hypot(au, av));
        }
    }
    if (!(longest > 0.0)) return;
    const double cell_px = static_cast<double>(k) * std::min(m.dx, m.dy) * L.pixels_per_mm;
    const double per_unit = 0.9 * cell_px / longest;
    cairo_t* cr = c.cr();
    cairo_save(cr);
    cairo_rectangle(cr, L.plot_left, L.plot_top, L.plot_right - L.plot_left,
                    L.plot_bottom - L.plot_top);
    cairo_clip(cr);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_line_width(cr, std::max(1.0, 0.8 * u));
    for (const Arrow& a : arrows) {
        // Image y grows downwards, the map's vertical axis upwards.
        const double hx = 0.5 * per_unit * a.u, hy = -0.5 * per_unit * a.v;
        if (2.0 * std::hypot(hx, hy) < 1.5 * u) continue;  // too short to show a direction
        c.set_colour(a.light ? paper : ink);
        draw_arrow(cr, a.cx - hx, a.cy - hy, a.cx + hx, a.cy + hy, u);
    }
    cairo_restore(cr);
}

// A straight line in the current colour.
void line(cairo_t* cr, double x0, double y0, double x1, double y1) {
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
}

// A frame just outside the rectangle [x0, x1) x [y0, y1), so it hides no pixel inside.
void frame_outside(cairo_t* cr, int x0, int y0, int x1, int y1, double lw) {
    cairo_set_line_width(cr, lw);
    cairo_rectangle(cr, x0 - 0.5 * lw, y0 - 0.5 * lw, x1 - x0 + lw, y1 - y0 + lw);
    cairo_stroke(cr);
}

void draw_axes(Canvas& c, const HeatMap& m, const Plan& p) {
    const HeatMapLayout& L = p.layout;
    const double u = p.u, lw = std::round(std::max(1.0, u));
    const double tick_len = 4.0 * u, gap = 3.0 * u;
    cairo_t* cr = c.cr();
    c.set_colour(ink);
    frame_outside(cr, L.plot_left, L.plot_top, L.plot_right, L.plot_bottom, lw);
    c.set_font_size(p.fonts.tick);
    cairo_set_line_width(cr, lw);
    const double ppm = L.pixels_per_mm;
    for (double v : p.xticks) {
        const double x = L.plot_left + (v - p.x_lo) * ppm;
        line(cr, x, L.plot_bottom + lw, x, L.plot_bottom + lw + tick_len);
        c.text(printed(v), x, L.plot_bottom + lw + tick_len + gap, 0.5, 0.0);
    }
    for (double v : p.yticks) {
        const double y = L.plot_bottom - (v - p.y_lo) * ppm;
        line(cr, L.plot_left - lw, y, L.plot_left - lw - tick_len, y);
        c.text(printed(v), L.plot_left - lw - tick_len - gap, y, 1.0, 0.5);
    }
    c.set_font_size(p.fonts.label);
    if (!m.x_label.empty())
        c.text(m.x_label, 0.5 * (L.plot_left + L.plot_right), p.xlabel_y, 0.5, 0.0);
    if (!m.y_label.empty()) {
        c.text(m.y_label, p.ylabel_x, 0.5 * (L.plot_top + L.plot_bottom), 0.5, 0.5, M_PI / 2);
    }
    if (!m.title.empty()) {
        c.set_font_size(p.fonts.title);
        c.text(m.title, p.title_x, p.title_y, 0.5, 0.0);
    }
}

void draw_colour_bar(Canvas& c, const HeatMap& m, const Plan& p) {
    const HeatMapLayout& L = p.layout;
    const double u = p.u, lw = std::round(std::max(1.0, u));
    const double tick_len = 4.0 * u, gap = 3.0 * u;
    cairo_t* cr = c.cr();
    // One row of pixels per colour: the bottom row is the low end, the top row the high end.
    const int rows = L.bar_bottom - L.bar_top;
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    for (int r = 0; r < rows; ++r) {
        const double t = rows > 1 ? static_cast<double>(r) / (rows - 1) : 0.5;
        c.set_colour(colour_at(m.scale, t));
        fill_rect(cr, L.bar_left, L.bar_bottom - 1 - r, L.bar_right, L.bar_bottom - r);
    }
    cairo_set_antialias(cr, CAIRO_ANTIALIAS_DEFAULT);
    c.set_colour(ink);
    frame_outside(cr, L.bar_left, L.bar_top, L.bar_right, L.bar_bottom, lw);
    c.set_font_size(p.fonts.tick);
    cairo_set_line_width(cr, lw);
    const double span = L.value_max - L.value_min;
    for (double v : p.bticks) {
        const double y = L.bar_bottom - 0.5 - (v - L.value_min) / span * (rows - 1);
        line(cr, L.bar_right + lw, y, L.bar_right + lw + tick_len, y);
        c.text(p.bar_label(v), L.bar_right + lw + tick_len + gap, y, 0.0, 0.5);
    }
    if (!p.value_label.empty()) {
        c.set_font_size(p.fonts.label);
        c.text(p.value_label, p.vlabel_x, 0.5 * (L.bar_top + L.bar_bottom), 0.5, 0.5, M_PI / 2);
    }
    if (L.nan_key) {
        const double s = 10.0 * u;
        const double x0 = L.nan_key_x - 0.5 * s, y0 = L.nan_key_y - 0.5 * s;
        c.set_colour(nan_colour(m.scale));
        cairo_rectangle(cr, x0, y0, s, s);
        cairo_fill_preserve(cr);
        c.set_colour(ink);
        cairo_set_line_width(cr, 0.5 * lw);
        cairo_stroke(cr);
        c.set_font_size(p.fonts.tick);
        c.text("no data", x0 + s + gap, L.nan_key_y, 0.0, 0.5);
    }
}

}  // namespace

HeatMapLayout HeatMap::write_png(const std::string& path, const std::string& provenance,
                                 double plot_size, double scale) const {
    validate(*this, plot_size, scale);
    const Plan p = plan_layout(*this, plot_size, scale);
    Canvas c(p.layout.width, p.layout.height);
    cairo_set_source_rgb(c.cr(), 1, 1, 1);
    cairo_paint(c.cr());
    draw_cells(c, *this, p.layout);
    draw_arrows(c, *this, p.layout, p.u);
    draw_axes(c, *this, p);
    draw_colour_bar(c, *this, p);
    c.write_png(path, provenance);
    return p.layout;
}

#else

HeatMapLayout HeatMap::write_png(const std::string& path, const std::string&, double plot_size,
                                 double scale) const {
    validate(*this, plot_size, scale);
    (void)colour_range(*this);
    throw core::OutputError(path + ": this build has no Cairo, so it cannot write PNG figures");
}

#endif

}  // namespace peptkit::plot
