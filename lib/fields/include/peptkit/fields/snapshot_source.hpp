// All-particle snapshots, frame by frame (memory: one frame), for the Eulerian fields of a
// simulated bed (snapshot_sums.hpp): positions (mm, drum frame after the transform),
// diameters (mm), species indices and, when the source has them, velocities (mm/ms).
//
// Sources:
// - a sim-tracer H5MD file: /particles/all/position/{value (F, N, 3) mm, time (F) ms},
//   /particles/all/species and /particles/all/diameter (N), species named by
//   /parameters/species_name; /particles/all/velocity/value (F, N, 3) mm/ms when present;
// - LIGGGHTS dumps (liggghts_dump.hpp), one file or several (LIGGGHTS's `dump ... post/dump*`
//   writes one file per frame): read in the order of their first steps, frames in increasing
//   steps across the files. Type k (1, 2, ...) is species k - 1, named by type_names or
//   "type k"; without type_names the species are the types 1 .. the largest type in the first
//   frame that has particles (a larger type later is an InputError: give type_names).
//   Diameters are needed (diameter or radius column); velocities are read when present.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "peptkit/fields/frame_transform.hpp"
#include "peptkit/fields/particle_frame.hpp"

namespace peptkit::fields {

struct SnapshotSourceOptions {
    FrameTransform transform;
    std::optional<double> dump_timestep_s;  // LIGGGHTS: s per step (unless ITEM: TIME)
    std::vector<std::string> type_names;    // LIGGGHTS: the names of types 1, 2, ...
};

class SnapshotSource {
  public:
    virtual ~SnapshotSource() = default;
    // The next frame into `frame`; false after the last one.
    virtual bool next(ParticleFrame& frame) = 0;
    virtual const std::vector<std::string>& species_names() const = 0;
    // Frames read so far, and in all (0 when unknown before the end: dumps).
    virtual std::size_t frames_read() const = 0;
    virtual std::size_t frames_total() const = 0;
    // The source's file(s), for messages.
    virtual const std::string& name() const = 0;
};

// An H5MD file (.h5, .hdf5) or one or more LIGGGHTS dumps (all of them dumps). Throws
// InputError for unknown or unreadable files, missing datasets, a source without frames or a
// mix of kinds; ParameterError for bad options.
std::unique_ptr<SnapshotSource> open_snapshot_source(const std::vector<std::string>& paths,
                                                     const SnapshotSourceOptions& options = {});

}  // namespace peptkit::fields
