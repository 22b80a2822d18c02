// Outputs that appear only when complete: the temporary name (a random token, locked while the
// run lives), commit and discard; the temporary files of killed runs removed by the next writer
// of the same output, and only those it can prove are no live run's; an output path that is a
// device, a FIFO or a folder refused, never replaced.
#include "peptkit/core/atomic_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "peptkit/core/error.hpp"
#include "peptkit/core/staging_lock.hpp"
#include "temp_dir.hpp"

namespace {

using peptkit::testing::TempDir;
namespace fs = std::filesystem;

// The PID of a process that has ended (a child that exited and was reaped).
pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

// The lock a live run holds on its temporary file, as another process (another PID namespace,
// another host) would hold it: flock() locks belong to an open file, so a descriptor of our own
// conflicts with the one the code under test opens.
class HeldLock {
  public:
    explicit HeldLock(const std::string& path) : fd_(::open(path.c_str(), O_RDWR)) {
        EXPECT_GE(fd_, 0);
        EXPECT_EQ(::flock(fd_, LOCK_EX | LOCK_NB), 0);
    }
    ~HeldLock() { ::close(fd_); }

  private:
    int fd_;
};

bool count_is(const std::vector<std::string>& names, const std::string& name, long n) {
    return std::count(names.begin(), names.end(), name) == n;
}

TEST(AtomicFile, CommitRenamesAndDiscardRemoves) {
    TempDir dir;
    {
        peptkit::core::AtomicFile f(dir.file("a.csv"));
        const std::string prefix = dir.file("a.csv") + ".part-";
        ASSERT_EQ(f.temp_path().compare(0, prefix.size(), prefix), 0);
        EXPECT_TRUE(peptkit::core::is_unique_token(f.temp_path().substr(prefix.size())));
        EXPECT_TRUE(fs::is_regular_file(f.temp_path()));  // made (and locked) at once
        dir.write(fs::path(f.temp_path()).filename().string(), "done\n");
        f.commit();
    }
    { peptkit::core::AtomicFile g(dir.file("b.csv")); }  // destroyed without commit
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.csv"}));
}

TEST(AtomicFile, TwoWritersOfOneOutputNeverShareATemporaryName) {
    TempDir dir;
    peptkit::core::AtomicFile a(dir.file("o.h5")), b(dir.file("o.h5"));
    EXPECT_NE(a.temp_path(), b.temp_path());
    // The second writer's cleanup left the first one's file: it is locked.
    EXPECT_TRUE(fs::exists(a.temp_path()));
}

TEST(AtomicFile, OnlyUnlockedTemporaryFilesOfThisOutputAreRemoved) {
    TempDir dir;
    const std::string killed = "out.h5.part-0123456789abcdef";   // no lock: its run is gone
    const std::string running = "out.h5.part-fedcba9876543210";  // locked by a live run
    // An earlier version's name, of a PID this process cannot see: a run in another PID
    // namespace or on another host may be writing it. It was removed; nothing proves it stale.
    const std::string pid_named = "out.h5.part-" + std::to_string(dead_pid());
    dir.write(killed, "left by a killed run");
    dir.write(running, "a run still going");
    dir.write(pid_named, "a run in a container");
    dir.write("out.h5.part-notatoken", "not ours");
    dir.write("other.h5.part-00112233445566aa", "another output's");
    {
        HeldLock live(dir.file(running));
        HeldLock elsewhere(dir.file(pid_named));
        peptkit::core::AtomicFile f(dir.file("out.h5"));
        const auto left = dir.entries();
        EXPECT_TRUE(count_is(left, killed, 0));
        EXPECT_TRUE(count_is(left, running, 1));
        EXPECT_TRUE(count_is(left, pid_named, 1));
        EXPECT_TRUE(count_is(left, "out.h5.part-notatoken", 1));
        EXPECT_TRUE(count_is(left, "other.h5.part-00112233445566aa", 1));
    }
    // Unlocked now, the PID-named file is still not ours to remove: it has no token.
    { peptkit::core::AtomicFile f(dir.file("out.h5")); }
    const auto left = dir.entries();
    EXPECT_TRUE(count_is(left, running, 0));
    EXPECT_TRUE(count_is(left, pid_named, 1));
}

TEST(AtomicFile, AnOutputThatIsNotARegularFileIsRefusedAndKept) {
    TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("fifo.csv").c_str(), 0600), 0);
    fs::create_symlink("/dev/null", dir.file("null.csv"));
    fs::create_directory(dir.file("folder.csv"));
    for (const char* name : {"fifo.csv", "null.csv", "folder.csv"}) {
        try {
            peptkit::core::AtomicFile f(dir.file(name));
            ADD_FAILURE() << name << " accepted";
        } catch (const peptkit::core::OutputError& e) {
            EXPECT_NE(std::string(e.what()).find(dir.file(name) + ": "), std::string::npos);
            const std::string m = e.what();
            EXPECT_TRUE(m.find("not a regular file") != std::string::npos ||
                        m.find("in the way of the output") != std::string::npos)
                << m;
        }
    }
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir.file("fifo.csv"))));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir.file("null.csv"))));
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    EXPECT_TRUE(fs::is_directory(dir.file("folder.csv")));
    EXPECT_EQ(dir.entries().size(), 3u);  // no temporary file left
}

TEST(AtomicFile, AFifoMadeWhileTheOutputIsWrittenIsNotReplaced) {
    TempDir dir;
    peptkit::core::AtomicFile f(dir.file("late.csv"));
    ASSERT_EQ(::mkfifo(dir.file("late.csv").c_str(), 0600), 0);
    EXPECT_THROW(f.commit(), peptkit::core::OutputError);
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir.file("late.csv"))));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"late.csv"}));
}

}  // namespace
