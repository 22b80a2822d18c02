// The one rule of output safety: before any work, a run states every path it will write and every
// file it reads, and check() refuses the run if writing could destroy anything that is not its
// own.
//
// The paths written are all of them, not only the main output: an HDF5 output's .xdmf, a CSV
// output's OUT.provenance.txt, the truth file of LORs, each figure in a folder and its
// provenance file, a checkpoint. check() refuses (ParameterError for a choice of names,
// OutputError for what is on the disk):
// - a path written that exists and is not a regular file (a device such as /dev/full, a FIFO,
//   a socket, a folder; through a symbolic link too): an output is written to a temporary name
//   and renamed over the final one, which would replace the device or FIFO itself;
// - a path written that is an input (compared by device and inode once links are resolved:
//   another spelling, a symbolic or hard link; and the files an HDF5 input reaches through
//   external links or external storage, which are refused outright, hdf5/file.hpp);
// - two paths written that are one (-o X --lors X), found before hours of work, not after.
// The writers apply the first check once more themselves (atomic_file.hpp), so a program that
// forgot a path still cannot replace a device.
#pragma once

#include <string>
#include <vector>

namespace peptkit::core {

class OutputPlan {
  public:
    // A file the run reads; `what` names it in messages (a flag, "the scenario"; may be empty).
    void input(const std::string& path, const std::string& what = {});
    void inputs(const std::vector<std::string>& paths, const std::string& what = {});
    // A file the run will (or may) write.
    void output(const std::string& path, const std::string& what = {});
    void outputs(const std::vector<std::string>& paths, const std::string& what = {});
    // The files `names` inside the folder `dir` (figures): the folder need not exist yet.
    void outputs_in(const std::string& dir, const std::vector<std::string>& names,
                    const std::string& what = {});

    // Throws as described above; nothing is written or changed.
    void check() const;

    const std::vector<std::string>& output_paths() const { return output_paths_; }

  private:
    struct Named {
        std::string path;
        std::string what;
        std::string shown() const;  // "PATH (WHAT)"
    };
    std::vector<Named> inputs_, outputs_;
    std::vector<std::string> output_paths_;
};

// Throws OutputError if `path` exists and is not a regular file (following symbolic links):
// "PATH: is a FIFO (a named pipe), not a regular file: ...", "PATH: a folder of that name is in
// the way of the output". Nothing there, or a regular file, passes.
void refuse_special_output(const std::string& path);

}  // namespace peptkit::core
