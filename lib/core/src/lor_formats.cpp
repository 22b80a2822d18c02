// The table of LOR file formats.
#include "peptkit/core/lor_formats.hpp"

#include <algorithm>
#include <array>

#include "peptkit/core/adac_reader.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/input_head.hpp"
#include "peptkit/core/text_lines.hpp"

namespace peptkit::core {

namespace {

// HDF5's signature, at the start of the file (peptkit and h5py write no user block).
bool is_hdf5(std::string_view head) {
    return head.starts_with("\x89HDF\r\n\x1a\n");
}

// Text: no NUL byte in the first bytes.
bool is_text(std::string_view head) {
    return head.find('\0') == std::string_view::npos;
}

// ADAC's coordinates are bounded by its 10-bit channels: it takes no options.
std::unique_ptr<LorReader> open_adac(const std::string& path, const LorReaderOptions&) {
    return make_adac_lor_reader(path);
}

constexpr std::array<LorFormat, 4> lor_format_table{{
    {"csv", ".csv .txt", "text, one LOR per line: t,x1,y1,z1,x2,y2,z2 (ms, mm)",
     make_csv_lor_reader, make_csv_lor_writer, TimeJoin::absolute, nullptr},
    {"screens", "",
     "the parallel-screens text export: a header with Separation=, rows t x1 y1 x2 y2",
     make_screens_lor_reader, nullptr, TimeJoin::restarts_if_earlier, looks_like_screens_export},
    {"hdf5", ".h5 .hdf5", "HDF5 dataset /lors (N, 7)", make_hdf5_lor_reader, make_hdf5_lor_writer,
     TimeJoin::absolute, is_hdf5},
    {"adac", ".daNN", "ADAC Forte binary list mode (.da01, .da02, ...)", open_adac, nullptr,
     TimeJoin::restarts, nullptr},
}};

}  // namespace

bool looks_like_screens_export(std::string_view head) {
    std::size_t from = 0;
    while (from < head.size()) {
        const std::size_t to = std::min(head.find('\n', from), head.size());
        const std::string_view line = trim(head.substr(from, to - from));
        from = to + 1;
        if (line.empty() || line.front() == '#') continue;
        if (line.find("Separation=") != std::string_view::npos) return true;
        const char c = line.front();
        if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.') return false;
    }
    return false;
}

std::span<const LorFormat> lor_formats() {
    return lor_format_table;
}

const LorFormat& lor_format_named(std::string_view name) {
    if (const LorFormat* f = format_by_name(lor_formats(), name)) return *f;
    throw ParameterError("unknown LOR format '" + std::string(name) + "' (expected " +
                         lor_format_choices() + ")");
}

const LorFormat& lor_format_for(const std::string& path, const LorReaderOptions& options) {
    if (options.format != "auto") return lor_format_named(options.format);
    const std::string head = input_head(path);
    for (const LorFormat& f : lor_formats()) {
        if (f.recognise != nullptr && f.recognise(head)) return f;
    }
    if (const LorFormat* f = format_by_path(lor_formats(), path)) return *f;
    if (!head.empty() && is_text(head)) return lor_format_named("csv");
    throw InputError::in_file(
        path, "unknown LOR file format from the name '" + lower_extension(path) + "' (expected " +
                  format_extensions(lor_formats()) + ", or a format given by name)");
}

std::string lor_format_choices() {
    return "auto, " + format_names(lor_formats());
}

}  // namespace peptkit::core
