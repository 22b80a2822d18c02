// The table of track formats, and opening a track by its file's name.
#include "peptkit/core/track_reader.hpp"

#include <array>

#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/liggghts_dump.hpp"

namespace peptkit::core {

namespace {

struct TrackFormat {
    std::string_view name;
    std::string_view extensions;
    std::unique_ptr<TrackReader> (*open)(const std::string& path,
                                         const TrackReaderOptions& options);
    // Whether the file is of this format whatever its name (nullptr: known by the name only).
    bool (*recognise)(const std::string& path) = nullptr;
};

// A dump is recognised first: by its extension, or by its first line under another name
// (is_liggghts_dump); the others by their extensions.
constexpr std::array<TrackFormat, 3> track_format_table{{
    {"liggghts", ".liggghts .dump .lammpstrj", open_liggghts_track_reader, is_liggghts_dump},
    {"csv", ".csv .txt", open_csv_track_reader, nullptr},
    {"h5md", ".h5 .hdf5", open_h5md_track_reader, nullptr},
}};

}  // namespace

std::unique_ptr<TrackReader> open_track_reader(const std::string& path,
                                               const TrackReaderOptions& options) {
    for (const TrackFormat& f : track_format_table) {
        if (f.recognise != nullptr && f.recognise(path)) return f.open(path, options);
    }
    const TrackFormat* f = format_by_path(std::span<const TrackFormat>(track_format_table), path);
    if (f == nullptr) {
        throw InputError::in_file(path,
                                  "unknown track format: expected a .csv/.txt (t,x,y,z), an "
                                  "H5MD .h5/.hdf5 file or a LIGGGHTS dump (.liggghts, .dump, "
                                  ".lammpstrj; first line 'ITEM: TIMESTEP')");
    }
    return f->open(path, options);
}

TrackSamples read_all_track(TrackReader& reader) {
    TrackSamples s;
    s.tracers = reader.tracers();
    while (reader.read(s, 1 << 16) > 0) {
    }
    return s;
}

TrackSamples read_all_track(const std::string& path, const TrackReaderOptions& options) {
    auto r = open_track_reader(path, options);
    return read_all_track(*r);
}

}  // namespace peptkit::core
