// Outputs that appear only when complete.
//
// A writer works on a temporary name beside the final one ("OUT.part-TOKEN", a random token:
// staging_lock.hpp) and renames it over the final name in commit(). If the program stops first
// (an error, Ctrl-C handled by the program, an exception), the destructor removes the temporary
// file, so no half-written output can be mistaken for a finished one. The temporary file is made
// by the constructor and locked (flock) until the commit or the discard. A run killed outright
// (SIGKILL, a power cut) cannot clean up: the next writer of the same output removes those
// OUT.part-TOKEN files that no process holds a lock on. A live run's file is locked wherever that
// run is (another PID namespace, another host on the same NFS folder), so it is never removed.
//
// An output path that exists and is not a regular file (a device, a FIFO, a folder, also through a
// symbolic link) is refused by the constructor and again by commit(): the rename would replace the
// device itself (output_plan.hpp).
#pragma once

#include <string>

#include "peptkit/core/staging_lock.hpp"

namespace peptkit::core {

class AtomicFile {
  public:
    // Makes the (empty) temporary file; throws OutputError naming final_path if it cannot, or if
    // final_path is not a regular file's name.
    explicit AtomicFile(std::string final_path);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // Where to write meanwhile.
    const std::string& temp_path() const { return temp_; }
    const std::string& final_path() const { return final_; }
    // Moves the temporary file to the final name; throws OutputError on failure.
    void commit();
    // Removes the temporary file (also done by the destructor unless committed).
    void discard();

  private:
    std::string final_;
    std::string temp_;
    StagingLock lock_;
    bool done_ = false;
};

}  // namespace peptkit::core
