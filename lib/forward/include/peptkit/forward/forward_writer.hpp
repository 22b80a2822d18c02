// Writing synthetic LOR files with their truth, atomically.
//
// The LORs are a LOR file pept-locate reads (docs/formats.md, "LOR files": CSV
// t,x1,y1,z1,x2,y2,z2 or HDF5 /lors (N, 7) with `columns` and `units`); the truth goes beside
// them, one row per LOR in the same order (truth.hpp; docs/formats.md, "Synthetic LOR files and
// their truth"):
// - CSV output LORS.csv (or .txt): the LORs through open_lor_writer, and LORS.truth.csv with the
//   header t,kind,tracer,annihilation_x,annihilation_y,annihilation_z,tracer_x,tracer_y,tracer_z,
//   then '#' provenance lines, then one row per LOR (kind 0 true, 1 scattered, 2 random; tracer
//   -1 and NaN points for randoms);
// - HDF5 output LORS.h5: /lors as above plus the group /truth in the same file: kind (N) int8,
//   tracer (N) int32, annihilation (N, 3) and tracer_position (N, 3) float64 mm; attributes
//   kind_codes and provenance.
// Both files are written under temporary names and renamed by commit() (truth first, then the
// LORs), so an interrupted run leaves neither.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "peptkit/core/lor_block.hpp"
#include "peptkit/forward/truth.hpp"

namespace peptkit::forward {

class ForwardWriter {
  public:
    virtual ~ForwardWriter() = default;
    // `truth` has one row per LOR of `lors`.
    virtual void write(const core::LorView& lors, const TruthBlock& truth) = 0;
    virtual void commit() = 0;
};

// By the LOR file's extension (.csv/.txt or .h5/.hdf5); `provenance` is free text (lines).
// Throws ParameterError for other names, OutputError if the files cannot be created.
std::unique_ptr<ForwardWriter> open_forward_writer(const std::string& lor_path,
                                                   const std::string& provenance);

// The writers of the table in forward_writer.cpp.
std::unique_ptr<ForwardWriter> open_csv_forward_writer(const std::string& lor_path,
                                                       const std::string& provenance);
std::unique_ptr<ForwardWriter> open_hdf5_forward_writer(const std::string& lor_path,
                                                        const std::string& provenance);

// "0 true, 1 scattered, 2 random": the codes of the truth's kind column.
inline constexpr const char* truth_kind_codes = "0 true, 1 scattered, 2 random";

// The files a synthetic LOR file of this name is written as: the LOR file, and beside a CSV one
// the truth file and the provenance file (provenance.hpp). Throws ParameterError for a name of no
// synthetic format.
std::vector<std::string> forward_output_paths(const std::string& lor_path);

// LORS.csv -> LORS.truth.csv (the CSV truth file's name).
std::string truth_path_for(const std::string& lor_path);

// Keeps everything in memory (tests and in-process studies).
class MemoryForwardWriter final : public ForwardWriter {
  public:
    core::LorBlock lors;
    TruthBlock truth;
    void write(const core::LorView& l, const TruthBlock& t) override;
    void commit() override {}
};

}  // namespace peptkit::forward
