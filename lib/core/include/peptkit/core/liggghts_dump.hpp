// Reading LIGGGHTS (and LAMMPS) `dump custom` text files frame by frame, converted to peptkit's
// units at the reader: positions and diameters in mm, times in ms, velocities in mm/ms.
//
// A dump is a sequence of frames, each
//
//   ITEM: TIMESTEP
//   5000
//   ITEM: NUMBER OF ATOMS
//   4
//   ITEM: BOX BOUNDS ff ff ff          (orthogonal: "lo hi" per axis; a triclinic box, with
//   0 0.1                               "xy xz yz" in this line and a third number per axis,
//   0 0.1                               is read only with unscaled coordinates)
//   0 0.1
//   ITEM: ATOMS id type diameter x y z vx vy vz
//   1 1 0.003 0.01 0.02 0.0677375 0 0 -0.4905
//   ...                                 (NUMBER OF ATOMS rows, in any order)
//
// as `dump ID GROUP custom N FILE id type diameter x y z vx vy vz` writes it. The columns are
// found by name in the ATOMS line (any order, other columns ignored):
// - id (needed), type (needed; an integer >= 1);
// - diameter, or radius (diameter = 2 radius); needed unless the options say otherwise;
// - the position: x y z, or the unwrapped xu yu zu, or the scaled xs ys zs (x = xlo + xs (xhi -
//   xlo); orthogonal boxes only, a triclinic one is refused);
// - the velocity vx vy vz, optional (all three or none).
// An optional "ITEM: TIME" section (newer LAMMPS, `dump_modify time yes`) gives the time in s;
// an optional "ITEM: UNITS" (`dump_modify units yes`) must say "si". LAMMPS writes both before
// the frame's ITEM: TIMESTEP (UNITS in the first frame only); either place is read.
// NUMBER OF ATOMS is checked against the bytes left in the file (a row takes two bytes a
// column at least) and the memory budget before a frame is reserved (resource_limits.hpp).
//
// Units: the dump is taken to be in SI (`units si`, as LIGGGHTS runs almost always are): m,
// m/s, s. Positions and diameters are multiplied by 1000 (mm), velocities by 1 (m/s = mm/ms).
// Time: t = step * timestep (ms), the timestep given by the user in s, so t is the absolute
// simulation time of the run (not relative to the dump's first frame; several dumps of one run
// share one clock). With an ITEM: TIME section that time is used and no timestep is needed;
// without either, reading a frame throws InputError asking for the timestep.
//
// Checks: every value is a finite number, ids and types are integers, ids are unique within a
// frame, steps increase strictly from frame to frame, a frame has as many rows as it announces.
// Every problem is an InputError naming the file and the line.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace peptkit::core {

class TextLines;

// One frame of a dump, in mm, ms and mm/ms.
struct DumpFrame {
    std::int64_t step = 0;
    double t = 0.0;                            // ms
    std::array<double, 3> box_lo{}, box_hi{};  // mm
    std::vector<std::int64_t> id;
    std::vector<std::int32_t> type;
    std::vector<double> diameter;    // mm; empty when the dump has none (and none was needed)
    std::vector<double> x, y, z;     // mm
    std::vector<double> vx, vy, vz;  // mm/ms; empty when the dump has no velocities
    bool has_diameter = false;       // whether the dump has a diameter or radius column
    bool has_velocity = false;       // whether it has vx, vy, vz

    std::size_t size() const { return id.size(); }
    // The row of particle `particle_id`, or -1.
    std::ptrdiff_t find(std::int64_t particle_id) const;
    void clear();
};

struct LiggghtsDumpOptions {
    // Seconds per step (the input script's `timestep`). Needed unless the frames carry ITEM:
    // TIME; must be > 0 and finite.
    std::optional<double> timestep_s;
    // Whether a diameter (or radius) column is needed.
    bool need_diameter = true;
};

class LiggghtsDumpReader {
  public:
    // Opens `path`; throws InputError if it cannot be read, ParameterError for a bad timestep.
    explicit LiggghtsDumpReader(const std::string& path, const LiggghtsDumpOptions& options = {});
    // Reads from memory (tests, fuzzing); `name` is used in messages.
    LiggghtsDumpReader(std::string name, std::string_view contents,
                       const LiggghtsDumpOptions& options = {});
    ~LiggghtsDumpReader();
    LiggghtsDumpReader(const LiggghtsDumpReader&) = delete;
    LiggghtsDumpReader& operator=(const LiggghtsDumpReader&) = delete;

    // Reads the next frame into `frame` (cleared first); false at the end of the file. A file
    // without any frame throws InputError.
    bool next(DumpFrame& frame);
    // Frames read so far.
    std::size_t frames() const { return frames_; }
    // For progress reports: bytes consumed so far and in all.
    std::uint64_t done() const;
    std::uint64_t total() const;
    const std::string& name() const;

  private:
    void check_options() const;
    [[noreturn]] void fail(const std::string& what) const;
    [[noreturn]] void fail_at_end(const std::string& expected) const;
    std::string_view next_line(const char* expected);
    // The value after ITEM: TIME (s), and the check of ITEM: UNITS (si only).
    double read_time();
    void read_units();
    void read_atoms_header(std::string_view line);

    std::unique_ptr<TextLines> lines_;
    LiggghtsDumpOptions options_;
    std::size_t frames_ = 0;
    std::optional<std::int64_t> last_step_;
    // Columns of the ATOMS line (-1: absent).
    struct Columns {
        int id = -1, type = -1, diameter = -1, radius = -1;
        std::array<int, 3> position{-1, -1, -1};
        bool scaled = false;
        std::array<int, 3> velocity{-1, -1, -1};
        std::size_t count = 0;
    } columns_;
    std::vector<double> values_;
};

// Whether `path` is a dump: its extension is .liggghts, .dump or .lammpstrj, or it is a regular
// file of another name (not .csv, .h5, .hdf5; "dump.fall", "run.txt", ...) whose first line is
// "ITEM: TIMESTEP". False for unreadable files; pipes are not looked into.
bool is_liggghts_dump(const std::string& path);

}  // namespace peptkit::core
