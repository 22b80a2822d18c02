// A line / scatter chart written as PNG with Cairo: axes with "nice" ticks (linear or
// logarithmic), axis labels, a title and a legend. For benchmark figures and quick looks, not
// for publication typesetting.
//
//   peptkit::plot::Chart c;
//   c.title = "Accuracy";  c.x.label = "speed (m/s)";  c.x.log = true;  c.y.label = "RMS (mm)";
//   c.add({"10 MBq", {0.1, 1.0}, {0.8, 2.1}});
//   c.write_png("fig.png");   // atomically (temporary name, then renamed)
//
// Ticks: ticks.hpp; the series' colours: palette.hpp. Without Cairo (PEPTKIT_HAVE_CAIRO
// undefined when the library was built) write_png throws OutputError.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace peptkit::plot {

struct Series {
    std::string label;
    std::vector<double> x, y;
    bool lines = true;    // join the points
    bool markers = true;  // draw a marker at each point
};

struct Axis {
    std::string label;
    bool log = false;                // logarithmic (all values must be > 0)
    std::optional<double> min, max;  // fixed range; otherwise from the data, padded
};

class Chart {
  public:
    std::string title;
    Axis x, y;
    std::vector<Series> series;

    void add(Series s) { series.push_back(std::move(s)); }
    // Throws ParameterError if there is nothing to draw, x and y differ in length, or a log
    // axis meets a value <= 0; OutputError if the file cannot be written.
    // `provenance` (provenance.hpp; empty: none) goes to PATH's .provenance.txt beside it.
    void write_png(const std::string& path, int width = 800, int height = 560,
                   const std::string& provenance = {}) const;
};

}  // namespace peptkit::plot
