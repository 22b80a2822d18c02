// The formats of LOR files: one entry each, read by every place that chooses a reader or a
// writer (format_table.hpp). A new format is one entry here (in lor_formats.cpp) and one file
// with its reader (and writer, if it is written).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "peptkit/core/lor_reader.hpp"
#include "peptkit/core/lor_writer.hpp"

namespace peptkit::core {

// How the times of several files of one format join into one stream (open_lor_readers).
enum class TimeJoin {
    // Absolute times (CSV, HDF5 as peptkit and pept write them): each file must start at or
    // after the previous one's last time; an overlap is an error naming both files.
    absolute,
    // Each file's clock starts afresh (ADAC list mode, as the `pept` library joins it): every file
    // after the first continues from the previous one's last time.
    restarts,
    // Exports that may start afresh (parallel screens): a file that starts before the previous
    // one's last time continues from it; one that starts after it keeps its times.
    restarts_if_earlier,
};

struct LorFormat {
    std::string_view name;         // as --format takes it
    std::string_view extensions;   // chosen by these when --format is auto ("" : by name only)
    std::string_view description;  // one line, for --help and messages
    std::unique_ptr<LorReader> (*open_reader)(const std::string& path,
                                              const LorReaderOptions& options);
    std::unique_ptr<LorWriter> (*open_writer)(const std::string& path,
                                              const std::string& provenance);  // nullptr: none
    TimeJoin join = TimeJoin::absolute;
    // Whether the first bytes of a file (up to 64 KiB) show it is of this format, whatever its
    // name (nullptr: known by the name only).
    bool (*recognise)(std::string_view head) = nullptr;
};

std::span<const LorFormat> lor_formats();
// The format named `name`; throws ParameterError naming the formats there are.
const LorFormat& lor_format_named(std::string_view name);
// The format of a file: options.format, or if that is "auto", the first format that recognises
// the file's first bytes (an HDF5 signature, a parallel-screens header with Separation=), else
// the one its extension names, else CSV for a text file; throws InputError naming the file when
// nothing says what it is.
const LorFormat& lor_format_for(const std::string& path, const LorReaderOptions& options = {});
// "auto, csv, screens, hdf5 or adac": the values of --format.
std::string lor_format_choices();

// Whether the first bytes of a text (up to 64 KiB) are a parallel-screens export's: a line with
// "Separation=" before the first line that starts like a number (the rows), outside '#'
// comments. The screens format recognises files by it; the CSV reader names the format by it
// when a header is not a CSV one.
bool looks_like_screens_export(std::string_view head);

}  // namespace peptkit::core
