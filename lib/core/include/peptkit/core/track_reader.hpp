// Reading tracer tracks in chunks (track.hpp: the samples; the sources are listed there).
//
// - CSV (.csv, .txt): read by the locations reader (location_reader.hpp: a header naming at
//   least t, x, y, z in any order; other columns, such as pept-locate's `error`, ignored), so a
//   locations file from pept-locate is a valid track. One tracer.
// - H5MD (.h5, .hdf5): /particles/tracers/position/value (T, P, 3) mm and
//   /particles/tracers/position/time (T) ms, as `sim-tracer run` writes them; every tracer, or
//   the one chosen.
// - LIGGGHTS / LAMMPS `dump custom` text (liggghts_dump.hpp: a .liggghts, .dump or .lammpstrj
//   name, or a regular file of another non-CSV, non-HDF5 name whose first line is
//   "ITEM: TIMESTEP"): the particle of the id chosen (TrackReaderOptions::particle_id), one
//   sample per frame, times from the steps and the timestep given (dump_timestep_s). One
//   tracer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "peptkit/core/track.hpp"

namespace peptkit::core {

class TrackReader {
  public:
    virtual ~TrackReader() = default;
    virtual std::size_t tracers() const = 0;
    // Appends at most `max_samples` samples to `out` (whose `tracers` must match); returns how
    // many, 0 at the end.
    virtual std::size_t read(TrackSamples& out, std::size_t max_samples) = 0;
    // For progress reports: bytes (or rows) consumed so far and in all (0 when unknown).
    virtual std::uint64_t done() const = 0;
    virtual std::uint64_t total() const = 0;
    // The file's name, for messages.
    virtual const std::string& name() const = 0;
};

struct TrackReaderOptions {
    // H5MD: read only these tracers, in this order (0-based indices along P; empty: all of
    // them); CSV tracks have only tracer 0.
    std::vector<std::size_t> tracers;
    // LIGGGHTS dump: the particle's id (needed), and the run's timestep in s (needed unless the
    // dump's frames carry ITEM: TIME).
    std::optional<std::int64_t> particle_id;
    std::optional<double> dump_timestep_s;
};

// A LIGGGHTS dump (is_liggghts_dump) -> the dump's particle; otherwise by extension (the table
// in track_reader.cpp): .csv/.txt -> CSV, .h5/.hdf5 -> H5MD. Throws
// InputError for other names, unreadable files and HDF5 files that are not H5MD tracks.
std::unique_ptr<TrackReader> open_track_reader(const std::string& path,
                                               const TrackReaderOptions& options = {});
std::unique_ptr<TrackReader> make_csv_track_reader_from_memory(std::string name,
                                                               std::string_view contents);
// A reader over samples already in memory (checked like a file's).
std::unique_ptr<TrackReader> make_memory_track_reader(TrackSamples samples, std::string name);

// Reads a whole track (tests, small files).
TrackSamples read_all_track(const std::string& path, const TrackReaderOptions& options = {});
TrackSamples read_all_track(TrackReader& reader);

// The readers of the table.
std::unique_ptr<TrackReader> open_csv_track_reader(const std::string& path,
                                                   const TrackReaderOptions& options);
std::unique_ptr<TrackReader> open_h5md_track_reader(const std::string& path,
                                                    const TrackReaderOptions& options);
std::unique_ptr<TrackReader> open_liggghts_track_reader(const std::string& path,
                                                        const TrackReaderOptions& options);
// The dump reader's particle over text in memory (tests); `name` is used in messages.
std::unique_ptr<TrackReader> make_liggghts_track_reader_from_memory(
    std::string name, std::string_view contents, const TrackReaderOptions& options);

}  // namespace peptkit::core
