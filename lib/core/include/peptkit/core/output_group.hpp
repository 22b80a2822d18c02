// Several outputs that appear together or not at all: pept-fields' OUT.h5, its .xdmf and its
// figures; a comparison, its .xdmf and its maps; sim-tracer validate's table and figures.
//
// Each output is written by its own writer (atomically, atomic_file.hpp) into a staging folder
// beside its final place: DIR/.peptkit-stage-TOKEN/NAME for DIR/NAME (a random token, locked
// while the group lives: staging_lock.hpp), one such folder per DIR, made when first asked for.
// commit() then moves every file of each staging folder into its DIR (renames within one file
// system: nothing is copied, no space is needed) and removes the folders. Until then nothing new
// appears under a final name and the files of an earlier run stay as they were, so an error, Ctrl-C
// or a signal before the commit (the destructor removes the staging folders with everything in
// them) leaves the outputs as they were before the run. A folder made for the outputs (make_folder)
// is removed again, if empty, when they are not committed. A run killed outright (SIGKILL, a power
// cut) leaves its staging folder: the next group staging into the same DIR removes those that no
// process holds a lock on (a live run's, in another PID namespace or on another host too, is locked
// and stays).
//
// A program whose outputs in a folder depend on the data (figures of a second species) names
// every file it may write there with own(): the commit removes those of an earlier run that
// this run did not write again, so the folder never mixes two runs' figures.
//
// Writers name in their messages the path they were given; write() runs a writer so that its
// error names the final path instead ("out/f.xdmf: ...", not "out/.peptkit-stage-TOKEN/f.xdmf").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "peptkit/core/staging_lock.hpp"

namespace peptkit::core {

class OutputGroup {
  public:
    OutputGroup();
    ~OutputGroup();
    OutputGroup(const OutputGroup&) = delete;
    OutputGroup& operator=(const OutputGroup&) = delete;

    // Where to write the output `final_path` meanwhile (its name in the staging folder of its
    // folder). Throws OutputError, naming final_path, if its folder does not exist or the
    // staging folder cannot be made.
    std::string stage(const std::string& final_path);
    // The staging folder of the outputs that go into the folder `final_dir`.
    std::string stage_folder(const std::string& final_dir);
    // Makes the folder `dir` (and its missing parents) for outputs; those made are removed again
    // (if empty) unless the group is committed. Throws OutputError naming it if it cannot be
    // made or is not a folder.
    void make_folder(const std::string& dir);
    // A file this group's program writes when the data calls for it: if this run does not, the
    // commit removes an earlier run's file of that name (a regular file only). The caller has
    // checked that it is not an input (output_plan.hpp).
    void own(const std::string& final_path);

    // Runs `write()`; an error it throws (OutputError, InputError, ParameterError) that names a
    // staged path is thrown again naming the final path.
    template <class Write>
    decltype(auto) write(Write&& write) {
        try {
            return std::forward<Write>(write)();
        } catch (...) {
            rethrow_with_final_paths();
        }
    }
    // `text` with every staged path in it replaced by the final one.
    std::string final_text(std::string text) const;

    // Moves every staged file into place, then removes the staging folders. Throws OutputError
    // if a file cannot be moved (a folder in the way is found before any file is moved); the
    // files already moved are then removed again.
    void commit();
    // Removes the staging folders with all in them (also done by the destructor unless
    // committed), and the folders made for the outputs if they are empty.
    void discard();

  private:
    struct Folder {
        std::string canonical;  // the final folder, resolved (one staging folder per folder)
        std::string final_dir;  // as first given ("" for the current folder)
        std::string staging;    // FINAL_DIR/.peptkit-stage-TOKEN
        StagingLock lock;       // held on the staging folder until it is removed
    };
    const Folder& folder_for(const std::string& final_dir, const std::string& for_what);
    [[noreturn]] void rethrow_with_final_paths() const;

    std::string name_;  // ".peptkit-stage-TOKEN"
    std::vector<Folder> folders_;
    std::vector<std::string> made_;   // folders made by make_folder, innermost last
    std::vector<std::string> owned_;  // own()
    bool done_ = false;
};

}  // namespace peptkit::core
