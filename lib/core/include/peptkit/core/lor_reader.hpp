// Reading LOR files in chunks, whatever their format.
//
// A reader converts one scanner's file format into LorBlock columns (mm, ms) and nothing else
// (the `pept` library's "a scanner is a single function" idea). Readers stream: memory stays
// bounded whatever the file size. Every reader checks that values are finite and that time
// never goes backwards, and names the file and the line, row or byte offset when they are not.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "peptkit/core/lor_block.hpp"

namespace peptkit::core {

// No coordinate of a real camera or rig lies a kilometre from its origin: a larger one is a
// corrupt value or a unit mistake, and is refused.
inline constexpr double default_max_coordinate_mm = 1e6;

struct LorReaderOptions {
    // A format's name (lor_formats.hpp: "csv", "screens", "hdf5", "adac"), or "auto": by the
    // file's extension.
    std::string format = "auto";
    // Parallel-screens files: screen separation (mm); overrides the file's Separation= header.
    std::optional<double> separation;
    // The largest |x|, |y|, |z| accepted (mm); a larger one is an error naming it.
    double max_coordinate = default_max_coordinate_mm;
};

class LorReader {
  public:
    virtual ~LorReader() = default;
    // Appends at most `max_lors` LORs to `out`; returns how many were appended, 0 at the end.
    virtual std::size_t read(LorBlock& out, std::size_t max_lors) = 0;
    // Writes at most out.size LORs into `out` (columns that exist already: the streaming
    // driver's buffers); returns how many, 0 at the end. By default through read() and a copy;
    // a reader that can fill columns directly does so.
    virtual std::size_t read_into(const LorSpan& out);
    // For progress reports: bytes consumed so far and in all (0 when unknown).
    virtual std::uint64_t bytes_done() const = 0;
    virtual std::uint64_t bytes_total() const = 0;
    // Problems that did not stop reading (e.g. a cut-off last line that was skipped).
    virtual std::vector<std::string> warnings() const { return warnings_; }

  protected:
    void warn(std::string message) { warnings_.push_back(std::move(message)); }

  private:
    std::vector<std::string> warnings_;
    LorBlock scratch_;  // read_into's default
};

// Opens one LOR file; the format comes from options.format or, if "auto", from the name.
std::unique_ptr<LorReader> open_lor_reader(const std::string& path,
                                           const LorReaderOptions& options = {});

// Opens several files of one acquisition as one stream, in the order given. A file whose first
// time is earlier than the previous file's last time (its clock restarted) has the previous
// file's last time added to all its times, so time keeps increasing (for formats whose clock
// restarts with every file, as ADAC Forte .daNN files, this is always done, as the `pept`
// library does).
std::unique_ptr<LorReader> open_lor_readers(const std::vector<std::string>& paths,
                                            const LorReaderOptions& options = {});

// Reads a whole file into memory (tests and small files).
LorBlock read_all_lors(const std::string& path, const LorReaderOptions& options = {});
LorBlock read_all_lors(LorReader& reader);

// Readers for the text formats, from memory or from a file (also used by the fuzz targets).
std::unique_ptr<LorReader> make_csv_lor_reader(const std::string& path,
                                               const LorReaderOptions& options = {});
std::unique_ptr<LorReader> make_csv_lor_reader_from_memory(std::string name,
                                                           std::string_view contents,
                                                           const LorReaderOptions& options = {});
std::unique_ptr<LorReader> make_screens_lor_reader(const std::string& path,
                                                   const LorReaderOptions& options = {});
std::unique_ptr<LorReader> make_screens_lor_reader_from_memory(
    std::string name, std::string_view contents, const LorReaderOptions& options = {});
// The HDF5 /lors reader (hdf5_lor_reader.cpp).
std::unique_ptr<LorReader> make_hdf5_lor_reader(const std::string& path,
                                                const LorReaderOptions& options = {});

// Checks values and time order as LORs arrive; shared by every reader: times finite and never
// going backwards, coordinates finite and within the bound.
class LorStreamCheck {
  public:
    explicit LorStreamCheck(std::string file, double max_coordinate = default_max_coordinate_mm)
        : file_(std::move(file)), max_(max_coordinate) {}
    // Throws InputError naming the position as "KIND POSITION" (e.g. "line 12", "/lors row 7",
    // "byte 4096"); the message is built only on error.
    void check(const LorRow& r, const char* kind, std::uint64_t position) {
        // |v| <= bound is false for NaN and infinities too.
        bool ok = std::isfinite(r[0]) && !(any_ && r[0] < last_t_);
        for (std::size_t k = 1; k < 7; ++k) ok &= std::abs(r[k]) <= max_;
        if (!ok) fail(r, kind, position);
        last_t_ = r[0];
        any_ = true;
    }

    // The same for all the LORs of `lors`, the first at `first_position`: one vectorised pass
    // over the columns, and the row-by-row check only to name a bad LOR.
    void check_columns(const LorView& lors, const char* kind, std::uint64_t first_position);

  private:
    [[noreturn]] void fail(const LorRow& r, const char* kind, std::uint64_t position) const;
    std::string file_;
    double max_;
    double last_t_ = -1e308;
    bool any_ = false;
};

}  // namespace peptkit::core
