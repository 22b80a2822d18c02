// The table of track formats, and opening a track by its file's name.
#include "peptkit/core/track_reader.hpp"

#include <array>

#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/liggghts_dump.hpp"

namespace peptkit {

namespace {

struct TrackFormat {
    std::string_view name;
    std::string_view extensions;
    std::unique_ptr<TrackReader> (*open)(const std::string& path,
                                         const TrackReaderOptions& options);
};

constexpr std::array<TrackFormat, 2> formats{{
    {"csv", ".csv .txt", open_csv_track_reader},
    {"h5md", ".h5 .hdf5", open_h5md_track_reader},
}};

}  // namespace

std::unique_ptr<TrackReader> open_track_reader(const std::string& path,
                                               const TrackReaderOptions& options) {
    if (is_liggghts_dump(path)) return open_liggghts_track_reader(path, options);
    const TrackFormat* f = format_by_path(std::span<const TrackFormat>(formats), path);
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

}  // namespace peptkit
