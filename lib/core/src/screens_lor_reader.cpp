// LORs from the facility's "parallel screens" text export: a free-text header with
// "Separation= S", then rows "t x1 y1 x2 y2" (the screens are the planes z = 0 and z = S).
#include <array>
#include <charconv>
#include <cmath>

#include "peptkit/core/lor_reader.hpp"
#include "text_rows.hpp"

namespace peptkit::core {

namespace {

// Free-text header with "Separation= S", then rows "t x1 y1 x2 y2" (z1 = 0, z2 = S).
class ScreensLorReader final : public LorReader {
  public:
    ScreensLorReader(std::unique_ptr<TextLines> lines, const LorReaderOptions& options)
        : lines_(std::move(lines)),
          check_(lines_->name(), options.max_coordinate),
          separation_(options.separation),
          flag_separation_(options.separation.has_value()) {}

    std::size_t read(LorBlock& out, std::size_t max_lors) override {
        std::size_t n = 0;
        std::string_view line;
        std::array<double, 5> v{};
        while (n < max_lors && lines_->next(line)) {
            if (is_blank(line) || is_comment(line)) continue;
            FieldParse p = parse_number_fields(line, v);
            if (!in_data_) {
                if (p.status != FieldStatus::ok || p.count != 5) {
                    read_header_line(line);
                    continue;
                }
                in_data_ = true;
                if (!separation_) {
                    throw InputError::at_line(
                        lines_->name(), lines_->line_number(),
                        "parallel-screens data starts here but no 'Separation=' header line came "
                        "before it, and no screen separation (mm) was given");
                }
            }
            if (p.status != FieldStatus::ok) {
                throw InputError::at_line(lines_->name(), lines_->line_number(),
                                          describe_field_problem(p));
            }
            short_.check(*lines_);
            if (p.count != 5) {
                if (p.count < 5) {
                    short_.hold(*lines_, p.count, 5, "t x1 y1 x2 y2");
                    continue;
                }
                throw InputError::at_line(
                    lines_->name(), lines_->line_number(),
                    "expected 5 columns (t x1 y1 x2 y2), found " + std::to_string(p.count));
            }
            LorRow r{v[0], v[1], v[2], 0.0, v[3], v[4], *separation_};
            check_.check(r, "line", lines_->line_number());
            out.push_back(r);
            ++n;
        }
        if (n < max_lors) {
            if (auto w = short_.at_end(*lines_)) warn(*w);
        }
        if (n < max_lors && !in_data_ && !separation_found_) {
            // The end, and nothing that marks a parallel-screens export.
            throw InputError::in_file(lines_->name(),
                                      header_lines_ == 0
                                          ? "empty: no parallel-screens header or data"
                                          : "no 'Separation=' header line and no rows "
                                            "'t x1 y1 x2 y2': not a parallel-screens export?");
        }
        return n;
    }
    std::uint64_t bytes_done() const override { return lines_->bytes_done(); }
    std::uint64_t bytes_total() const override { return lines_->bytes_total(); }

  private:
    void read_header_line(std::string_view line) {
        ++header_lines_;
        auto pos = line.find("Separation=");
        if (pos == std::string_view::npos) return;
        std::string_view rest = trim(line.substr(pos + 11));
        double s = 0.0;
        auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), s);
        if (ec != std::errc() || !std::isfinite(s) || s <= 0.0) {
            throw InputError::at_line(lines_->name(), lines_->line_number(),
                                      "'Separation=' must be followed by a positive number (mm)");
        }
        (void)ptr;
        if (separation_found_) {
            throw InputError::at_line(lines_->name(), lines_->line_number(),
                                      "a second 'Separation=' line (the first is line " +
                                          std::to_string(separation_line_) +
                                          "): which separation is meant?");
        }
        separation_found_ = true;
        separation_line_ = lines_->line_number();
        if (!flag_separation_) separation_ = s;
    }

    std::unique_ptr<TextLines> lines_;
    LorStreamCheck check_;
    std::optional<double> separation_;
    bool flag_separation_;
    ShortRowGuard short_;
    bool in_data_ = false;
    bool separation_found_ = false;
    std::uint64_t separation_line_ = 0;
    std::size_t header_lines_ = 0;
};

}  // namespace

std::unique_ptr<LorReader> make_screens_lor_reader(const std::string& path,
                                                   const LorReaderOptions& options) {
    return std::make_unique<ScreensLorReader>(std::make_unique<TextLines>(path), options);
}

std::unique_ptr<LorReader> make_screens_lor_reader_from_memory(std::string name,
                                                               std::string_view contents,
                                                               const LorReaderOptions& options) {
    return std::make_unique<ScreensLorReader>(
        std::make_unique<TextLines>(std::move(name), contents), options);
}

}  // namespace peptkit::core
