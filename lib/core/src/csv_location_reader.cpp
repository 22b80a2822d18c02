// Locations (and tracks) from CSV: a header naming the columns, then one row per location.
#include <array>

#include "integer_value.hpp"
#include "peptkit/core/csv_header.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/location_formats.hpp"
#include "peptkit/core/text_lines.hpp"
#include "peptkit/core/time_order.hpp"

namespace peptkit::core {

namespace {

class CsvLocationReader final : public LocationReader {
  public:
    explicit CsvLocationReader(std::unique_ptr<TextLines> lines) : lines_(std::move(lines)) {}

    std::size_t read(LocationBlock& out, std::size_t max_locations) override {
        std::size_t n = 0;
        std::string_view line;
        while (n < max_locations && lines_->next(line)) {
            const std::string_view text = trim(line);
            if (text.empty() || text.front() == '#') continue;
            if (column_.front() < 0) {
                read_header(line);
                continue;
            }
            const FieldParse p = parse_number_fields(line, values_);
            if (p.status != FieldStatus::ok) fail(describe_field_problem(p));
            if (p.count != values_.size()) {
                fail("expected " + std::to_string(values_.size()) +
                     " columns as the header says, found " + std::to_string(p.count));
            }
            const double t = values_[column_[0]];
            if (auto problem = times_.check(t); !problem.empty()) fail(problem);
            std::int32_t label = 0, size = 0;
            if (column_[5] >= 0) check(read_integer_value("label", values_[column_[5]], -1, label));
            if (column_[6] >= 0) {
                check(read_integer_value("cluster_size", values_[column_[6]], 0, size));
            }
            out.push_back(t, values_[column_[1]], values_[column_[2]], values_[column_[3]],
                          column_[4] >= 0 ? values_[column_[4]] : 0.0, label, size);
            ++n;
        }
        if (n == 0 && column_.front() < 0) {
            throw InputError::in_file(lines_->name(),
                                      "empty: expected a header line naming the columns t,x,y,z "
                                      "(ms, mm) and rows below it");
        }
        return n;
    }
    std::uint64_t done() const override { return lines_->bytes_done(); }
    std::uint64_t total() const override { return lines_->bytes_total(); }
    const std::string& name() const override { return lines_->name(); }
    bool has_labels() const override { return column_[5] >= 0; }

  private:
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError::at_line(lines_->name(), lines_->line_number(), what);
    }
    void check(const std::string& problem) const {
        if (!problem.empty()) fail(problem);
    }

    void read_header(std::string_view line) {
        const CsvHeader header(line);
        const std::array<const char*, 7> wanted{"t",     "x",     "y",           "z",
                                                "error", "label", "cluster_size"};
        for (std::size_t k = 0; k < wanted.size(); ++k) column_[k] = header.find(wanted[k]);
        if (column_[0] < 0 || column_[1] < 0 || column_[2] < 0 || column_[3] < 0) {
            column_.fill(-1);
            fail(
                "expected a header line naming the columns t,x,y,z (ms, mm; optionally error), "
                "found '" +
                header.shown() + "'");
        }
        values_.assign(header.size(), 0.0);
    }

    std::unique_ptr<TextLines> lines_;
    // t, x, y, z, error, label, cluster_size -> field
    std::array<int, 7> column_{-1, -1, -1, -1, -1, -1, -1};
    std::vector<double> values_;
    TimeOrder times_;
};

}  // namespace

std::unique_ptr<LocationReader> open_csv_location_reader(const std::string& path) {
    return std::make_unique<CsvLocationReader>(std::make_unique<TextLines>(path));
}

std::unique_ptr<LocationReader> make_csv_location_reader_from_memory(std::string name,
                                                                     std::string_view contents) {
    return std::make_unique<CsvLocationReader>(
        std::make_unique<TextLines>(std::move(name), contents));
}

}  // namespace peptkit::core
