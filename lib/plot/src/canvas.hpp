// The one drawing surface of the figures (private; only with Cairo): an image surface with its
// context, text anchored at a point (plain, or with sub- and superscripts: "phi_S", "v_{xy}",
// "mm^3"), and the PNG written atomically with its provenance beside it. The charts
// (chart.cpp) and the heat maps (heat_map.cpp) draw on it.
#pragma once

#ifdef PEPTKIT_HAVE_CAIRO

#include <cairo.h>

#include <string>
#include <vector>

#include "peptkit/plot/colour.hpp"

namespace peptkit::plot::detail {

// A run of text at one level: 0 the baseline, -1 a subscript, +1 a superscript.
struct TextRun {
    std::string text;
    int level = 0;
};

// "phi_S" -> {"phi", 0}, {"S", -1}; "_{xy}" takes the group; "\_" is a plain underscore.
std::vector<TextRun> parse_rich_text(const std::string& s);

class Canvas {
  public:
    Canvas(int width, int height);
    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    cairo_t* cr() const { return cr_; }
    int width() const { return width_; }
    int height() const { return height_; }

    void set_font_size(double size);
    void set_colour(const Rgb& c) const { cairo_set_source_rgb(cr_, c.r, c.g, c.b); }
    // The advance width of rich text at the current font size, and the line height (ascent
    // plus descent of the font).
    double text_width(const std::string& s) const;
    double line_height() const;
    // Rich text anchored at (x, y): ax = 0 left, 0.5 centre, 1 right; ay = 0 top, 0.5 middle,
    // 1 bottom of the line. `angle` in radians, anticlockwise (pi/2: reading upwards).
    void text(const std::string& s, double x, double y, double ax, double ay,
              double angle = 0.0) const;
    // The same for text as it is (no sub- or superscripts), unrotated, at the font size set
    // last: its advance width, and the text anchored at (x, y) as above.
    double plain_text_width(const std::string& s) const;
    void plain_text(const std::string& s, double x, double y, double ax, double ay) const;

    // Writes the image to `path` (temporary name, then renamed) and the provenance (if any) to
    // PATH's .provenance.txt; throws OutputError on failure.
    void write_png(const std::string& path, const std::string& provenance) const;

  private:
    cairo_surface_t* surface_ = nullptr;
    cairo_t* cr_ = nullptr;
    int width_ = 0, height_ = 0;
    double font_size_ = 12.0;
};

}  // namespace peptkit::plot::detail

#endif
