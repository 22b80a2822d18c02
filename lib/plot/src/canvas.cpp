#include "canvas.hpp"

#ifdef PEPTKIT_HAVE_CAIRO

#include <cerrno>
#include <cstring>

#include "peptkit/core/atomic_file.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/provenance.hpp"

namespace peptkit::plot::detail {

namespace {

constexpr double script_size = 0.7;     // of the font size
constexpr double subscript_drop = 0.2;  // of the font size, below the baseline
constexpr double superscript_rise = 0.38;

}  // namespace

std::vector<TextRun> parse_rich_text(const std::string& s) {
    std::vector<TextRun> runs;
    auto append = [&runs](const std::string& text, int level) {
        if (text.empty()) return;
        if (!runs.empty() && runs.back().level == level) {
            runs.back().text += text;
        } else {
            runs.push_back({text, level});
        }
    };
    for (std::size_t i = 0; i < s.size();) {
        const char c = s[i];
        if (c == '\\' && i + 1 < s.size() && (s[i + 1] == '_' || s[i + 1] == '^')) {
            append(std::string(1, s[i + 1]), 0);
            i += 2;
        } else if ((c == '_' || c == '^') && i + 1 < s.size()) {
            const int level = c == '_' ? -1 : 1;
            if (s[i + 1] == '{') {
                const std::size_t close = s.find('}', i + 2);
                const std::size_t end = close == std::string::npos ? s.size() : close;
                append(s.substr(i + 2, end - (i + 2)), level);
                i = close == std::string::npos ? s.size() : close + 1;
            } else {
                // One character, which may take several bytes in UTF-8.
                std::size_t n = 1;
                while (i + 1 + n < s.size() &&
                       (static_cast<unsigned char>(s[i + 1 + n]) & 0xC0) == 0x80) {
                    ++n;
                }
                append(s.substr(i + 1, n), level);
                i += 1 + n;
            }
        } else {
            append(std::string(1, c), 0);
            ++i;
        }
    }
    return runs;
}

Canvas::Canvas(int width, int height) : width_(width), height_(height) {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    cr_ = cairo_create(surface_);
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    set_font_size(font_size_);
}

Canvas::~Canvas() {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
}

void Canvas::set_font_size(double size) {
    font_size_ = size;
    cairo_set_font_size(cr_, size);
}

double Canvas::text_width(const std::string& s) const {
    double w = 0.0;
    for (const TextRun& run : parse_rich_text(s)) {
        cairo_set_font_size(cr_, run.level == 0 ? font_size_ : script_size * font_size_);
        cairo_text_extents_t e;
        cairo_text_extents(cr_, run.text.c_str(), &e);
        w += e.x_advance;
    }
    cairo_set_font_size(cr_, font_size_);
    return w;
}

double Canvas::line_height() const {
    cairo_font_extents_t f;
    cairo_font_extents(cr_, &f);
    return f.ascent + f.descent;
}

void Canvas::text(const std::string& s, double x, double y, double ax, double ay,
                  double angle) const {
    cairo_font_extents_t f;
    cairo_font_extents(cr_, &f);
    const double w = text_width(s);
    cairo_save(cr_);
    cairo_translate(cr_, x, y);
    cairo_rotate(cr_, -angle);
    double pen = -ax * w;
    const double baseline = -ay * (f.ascent + f.descent) + f.ascent;
    for (const TextRun& run : parse_rich_text(s)) {
        const bool script = run.level != 0;
        cairo_set_font_size(cr_, script ? script_size * font_size_ : font_size_);
        const double shift = run.level < 0   ? subscript_drop * font_size_
                             : run.level > 0 ? -superscript_rise * font_size_
                                             : 0.0;
        cairo_move_to(cr_, pen, baseline + shift);
        cairo_show_text(cr_, run.text.c_str());
        cairo_text_extents_t e;
        cairo_text_extents(cr_, run.text.c_str(), &e);
        pen += e.x_advance;
    }
    cairo_restore(cr_);
    cairo_set_font_size(cr_, font_size_);
}

double Canvas::plain_text_width(const std::string& s) const {
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
}

void Canvas::plain_text(const std::string& s, double x, double y, double ax, double ay) const {
    cairo_text_extents_t e;
    cairo_font_extents_t f;
    cairo_text_extents(cr_, s.c_str(), &e);
    cairo_font_extents(cr_, &f);
    cairo_move_to(cr_, x - ax * e.x_advance, y - ay * (f.ascent + f.descent) + f.ascent);
    cairo_show_text(cr_, s.c_str());
}

void Canvas::write_png(const std::string& path, const std::string& provenance) const {
    cairo_surface_flush(surface_);
    core::ProvenanceFile side(path, provenance);
    core::AtomicFile file(path);
    errno = 0;
    const cairo_status_t status = cairo_surface_write_to_png(surface_, file.temp_path().c_str());
    if (status != CAIRO_STATUS_SUCCESS) {
        const std::string cause =
            errno != 0 ? std::strerror(errno) : cairo_status_to_string(status);
        throw core::OutputError(path + ": cannot write the PNG (" + cause + ")");
    }
    side.commit();
    try {
        file.commit();
    } catch (...) {
        side.withdraw();
        throw;
    }
}

}  // namespace peptkit::plot::detail

#endif
