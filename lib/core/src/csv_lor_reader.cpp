// LORs from CSV (the `pept` library's LineData layout): t,x1,y1,z1,x2,y2,z2 per line.
//
// A first line that does not start like a number is a header. It must name the seven columns
// (in any order, whatever their case), and the rows are then read by those names; a headerless
// file is read in the order t,x1,y1,z1,x2,y2,z2. A header that names other columns is refused;
// when the file is a parallel-screens export (its free-text header, recognised as the format
// table recognises it), the message says so and names that format.
#include <array>
#include <cstdint>
#include <string>

#include "peptkit/core/csv_header.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_formats.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/core/quoted_text.hpp"
#include "text_rows.hpp"

namespace peptkit::core {

namespace {

// t,x1,y1,z1,x2,y2,z2 per line; optional header; '#' comments; comma or white space.
class CsvLorReader final : public LorReader {
  public:
    CsvLorReader(std::unique_ptr<TextLines> lines, const LorReaderOptions& options)
        : lines_(std::move(lines)), check_(lines_->name(), options.max_coordinate) {
        for (std::size_t k = 0; k < 7; ++k) column_[k] = k;
    }

    std::size_t read(LorBlock& out, std::size_t max_lors) override {
        std::size_t n = 0;
        std::string_view line;
        std::array<double, 7> fields{}, v{};
        while (n < max_lors && lines_->next(line)) {
            if (is_blank(line) || is_comment(line)) continue;
            if (!seen_first_ && looks_like_header(line)) {
                seen_first_ = true;
                read_header(line);
                continue;
            }
            seen_first_ = true;
            FieldParse p = parse_number_fields(line, permuted_ ? fields : v);
            if (p.status != FieldStatus::ok) {
                throw InputError::at_line(lines_->name(), lines_->line_number(),
                                          describe_field_problem(p));
            }
            short_.check(*lines_);
            if (p.count != 7) {
                if (p.count < 7) {
                    short_.hold(*lines_, p.count, 7, "t,x1,y1,z1,x2,y2,z2");
                    continue;
                }
                // pandas' to_csv() writes its index first, a column without a name.
                const char* index =
                    unnamed_first_
                        ? ": the header's first column has no name, as pandas' to_csv() writes "
                          "its index (write the file with to_csv(index=False), or drop that "
                          "column)"
                        : "";
                throw InputError::at_line(
                    lines_->name(), lines_->line_number(),
                    "expected 7 columns (t,x1,y1,z1,x2,y2,z2), found " + std::to_string(p.count) +
                        (header_.empty() ? "" : " under the header '" + header_ + "'") + index);
            }
            if (permuted_) {
                for (std::size_t k = 0; k < 7; ++k) v[k] = fields[column_[k]];
            }
            check_.check(v, "line", lines_->line_number());
            out.push_back(v);
            ++n;
        }
        if (n < max_lors) {
            if (auto w = short_.at_end(*lines_)) warn(*w);
        }
        return n;
    }
    std::uint64_t bytes_done() const override { return lines_->bytes_done(); }
    std::uint64_t bytes_total() const override { return lines_->bytes_total(); }

  private:
    // The header's names give the field of each column t, x1, ..., z2.
    void read_header(std::string_view line) {
        static constexpr std::array<const char*, 7> names{"t", "x1", "y1", "z1", "x2", "y2", "z2"};
        const CsvHeader header(line);
        bool ok = header.size() == 7;
        for (std::size_t k = 0; k < 7 && ok; ++k) {
            const int at = header.find(names[k]);
            ok = at >= 0;
            column_[k] = ok ? static_cast<std::size_t>(at) : k;
        }
        if (!ok) {
            std::string found;
            for (const auto& name : header.names()) found += (found.empty() ? "" : ",") + name;
            found = quoted_text(found, 80);
            const std::uint64_t at = lines_->line_number();
            const bool screens = is_screens_export(line);
            throw InputError::at_line(
                lines_->name(), at,
                "the header line names the columns '" + found +
                    "', but a CSV LOR file's header names t,x1,y1,z1,x2,y2,z2 (in any order)" +
                    (screens ? ": this looks like a parallel-screens export (format 'screens')"
                             : ""));
        }
        permuted_ = false;
        for (std::size_t k = 0; k < 7; ++k) permuted_ |= column_[k] != k;
        header_ = quoted_text(trim(line), 80);
        const std::string_view head = trim(line);
        unnamed_first_ = !head.empty() && head.front() == ',';
    }

    // Whether the file, from its header line on, is a parallel-screens export, as the format
    // table recognises one (looks_like_screens_export, lor_formats.hpp) on up to 64 KiB of it:
    // its free-text header comes before the CSV rows would, so the lines after `header_line`
    // are read (the reader is about to fail, so it does not need them).
    bool is_screens_export(std::string_view header_line) {
        constexpr std::size_t head_bytes = std::size_t{64} << 10;
        std::string head(header_line);
        std::string_view line;
        try {
            while (head.size() < head_bytes && lines_->next(line)) {
                head += '\n';
                head.append(line.substr(0, head_bytes));
            }
        } catch (const InputError&) {
            // An unreadable line further on: judged by what came before it.
        }
        return looks_like_screens_export(head);
    }

    std::unique_ptr<TextLines> lines_;
    LorStreamCheck check_;
    ShortRowGuard short_;
    bool seen_first_ = false;
    std::array<std::size_t, 7> column_{};  // field of t, x1, y1, z1, x2, y2, z2
    bool permuted_ = false;
    std::string header_;          // the header line, quoted for messages ("" : none)
    bool unnamed_first_ = false;  // its first column has no name (a pandas index)
};

}  // namespace

std::unique_ptr<LorReader> make_csv_lor_reader(const std::string& path,
                                               const LorReaderOptions& options) {
    return std::make_unique<CsvLorReader>(std::make_unique<TextLines>(path), options);
}

std::unique_ptr<LorReader> make_csv_lor_reader_from_memory(std::string name,
                                                           std::string_view contents,
                                                           const LorReaderOptions& options) {
    return std::make_unique<CsvLorReader>(std::make_unique<TextLines>(std::move(name), contents),
                                          options);
}

}  // namespace peptkit::core
