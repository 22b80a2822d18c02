// Names a run writes meanwhile (an output's temporary file, a staging folder) and the proof that
// a run still owns one.
//
// Such a name carries a random token (16 hex digits), so that two runs never pick the same one
// whatever their process IDs: a PID says nothing about a run in another PID namespace (a
// container) or on another host sharing the folder. The run that made the file or folder holds
// an flock() on it for as long as it owns it; the kernel drops the lock when the run ends, however
// it ends (SIGKILL too), and file systems shared between hosts (NFS) pass it to the server, so
// every run sees it. Cleaning up after killed runs (remove_unlocked) therefore removes only what
// carries our prefix, a token, and no lock: what it can prove no live run owns. A name of another
// form (an earlier version's NAME.part-PID, a user's file) is never touched.
#pragma once

#include <string>

namespace peptkit::core {

// 16 random hex digits (from the kernel's random source).
std::string unique_token();
// Whether `text` is such a token.
bool is_unique_token(const std::string& text);

class StagingLock {
  public:
    StagingLock() = default;
    ~StagingLock();
    StagingLock(StagingLock&& other) noexcept;
    StagingLock& operator=(StagingLock&& other) noexcept;
    StagingLock(const StagingLock&) = delete;
    StagingLock& operator=(const StagingLock&) = delete;

    // Creates the empty file (or the folder) `path`, which must not exist, and locks it. Throws
    // OutputError naming `display` (what the user asked to write) if it cannot be made. A file
    // removed by a cleaner between its creation and its lock is seen and reported the same way
    // (the caller picks a new token).
    static StagingLock create_file(const std::string& path, const std::string& display);
    static StagingLock create_folder(const std::string& path, const std::string& display);

    // Gives the lock up (the file or folder stays; the owner removes or renames it first).
    void release();
    bool held() const { return fd_ >= 0; }

  private:
    static StagingLock locked(int fd, const std::string& path, const std::string& display);
    int fd_ = -1;
};

// Removes from the folder `dir` every file or folder named PREFIX + TOKEN + SUFFIX (a token as
// unique_token() makes them) that no process holds a lock on: left by runs that were killed. A
// name of another form, a symbolic link or one still locked stays.
void remove_unlocked(const std::string& dir, const std::string& prefix,
                     const std::string& suffix = {});

}  // namespace peptkit::core
