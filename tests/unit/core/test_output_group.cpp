// Several outputs that appear together or not at all: nothing under a final name before the
// commit, everything after it; a group given up (an error, a signal) leaves the outputs of an
// earlier run as they were; a folder in the way is found before any file moves; messages name
// the final paths; the staging folders of killed runs are removed by the next group, and only
// those no live run holds a lock on; an earlier run's files that this one does not write again
// are removed at the commit.
#include "peptkit/core/output_group.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "peptkit/core/error.hpp"
#include "peptkit/core/write_text_file.hpp"
#include "temp_dir.hpp"

namespace {

using peptkit::core::OutputGroup;
using peptkit::testing::TempDir;
namespace fs = std::filesystem;

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream all;
    all << in.rdbuf();
    return all.str();
}

pid_t dead_pid() {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    int status = 0;
    ::waitpid(child, &status, 0);
    return child;
}

TEST(OutputGroup, NothingAppearsBeforeTheCommitAndEverythingAfter) {
    TempDir dir;
    fs::create_directory(dir.file("png"));
    OutputGroup g;
    const std::string a = g.stage(dir.file("f.h5"));
    const std::string b = g.stage(dir.file("f.xdmf"));
    EXPECT_EQ(fs::path(a).parent_path(), fs::path(b).parent_path());  // one staging folder
    EXPECT_NE(fs::path(a).parent_path(), fs::path(dir.file("")).parent_path());
    peptkit::core::write_text_file(a, "fields\n");
    peptkit::core::write_text_file(b, "xdmf\n");
    peptkit::core::write_text_file(g.stage_folder(dir.file("png")) + "/map.png", "png\n");
    EXPECT_FALSE(fs::exists(dir.file("f.h5")));
    EXPECT_FALSE(fs::exists(dir.file("f.xdmf")));
    EXPECT_FALSE(fs::exists(dir.file("png/map.png")));
    g.commit();
    EXPECT_EQ(read(dir.file("f.h5")), "fields\n");
    EXPECT_EQ(read(dir.file("f.xdmf")), "xdmf\n");
    EXPECT_EQ(read(dir.file("png/map.png")), "png\n");
    // The staging folders are gone.
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"f.h5", "f.xdmf", "png"}));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.file("png")), fs::directory_iterator()), 1);
}

TEST(OutputGroup, AGroupGivenUpLeavesTheEarlierOutputsAsTheyWere) {
    TempDir dir;
    dir.write("f.h5", "old fields\n");
    dir.write("f.xdmf", "old xdmf\n");
    {
        OutputGroup g;
        peptkit::core::write_text_file(g.stage(dir.file("f.h5")), "new fields\n");
        peptkit::core::write_text_file(g.stage(dir.file("f.xdmf")), "new xdmf\n");
    }  // destroyed without commit: an error or a signal came first
    EXPECT_EQ(read(dir.file("f.h5")), "old fields\n");
    EXPECT_EQ(read(dir.file("f.xdmf")), "old xdmf\n");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"f.h5", "f.xdmf"}));
}

TEST(OutputGroup, AFolderInTheWayIsFoundBeforeAnyFileMoves) {
    TempDir dir;
    dir.write("f.h5", "old fields\n");
    fs::create_directory(dir.file("f.xdmf"));
    OutputGroup g;
    peptkit::core::write_text_file(g.stage(dir.file("f.h5")), "new fields\n");
    peptkit::core::write_text_file(g.stage(dir.file("f.xdmf")), "new xdmf\n");
    try {
        g.commit();
        FAIL() << "no error";
    } catch (const peptkit::core::OutputError& e) {
        EXPECT_NE(std::string(e.what()).find(dir.file("f.xdmf") + ": a folder of that name"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(read(dir.file("f.h5")), "old fields\n");
    g.discard();
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"f.h5", "f.xdmf"}));
}

TEST(OutputGroup, MessagesNameTheFinalPaths) {
    TempDir dir;
    OutputGroup g;
    const std::string staged = g.stage(dir.file("f.xdmf"));
    try {
        g.write(
            [&] { throw peptkit::core::OutputError(staged + ": cannot write (File too large)"); });
        FAIL() << "no error";
    } catch (const peptkit::core::OutputError& e) {
        EXPECT_EQ(std::string(e.what()), dir.file("f.xdmf") + ": cannot write (File too large)");
    }
    // In the current folder too (a folder keeps the spelling it was first staged by), and
    // other errors pass unchanged.
    const fs::path was = fs::current_path();
    fs::current_path(dir.file(""));
    OutputGroup here_group;
    const std::string here = here_group.stage("f.h5");
    EXPECT_EQ(g.stage("f.h5"), fs::path(staged).replace_filename("f.h5").string());
    EXPECT_EQ(fs::path(here).parent_path().parent_path(), fs::path());
    EXPECT_EQ(here_group.final_text(here + ": x"), "f.h5: x");
    here_group.discard();  // (relative paths: in the folder they were staged from)
    fs::current_path(was);
    EXPECT_THROW(g.write([] { throw std::logic_error("other"); }), std::logic_error);
    EXPECT_EQ(g.write([] { return 7; }), 7);
}

TEST(OutputGroup, AMissingFolderIsAnErrorNamingTheOutput) {
    TempDir dir;
    OutputGroup g;
    try {
        g.stage(dir.file("nothere/f.h5"));
        FAIL() << "no error";
    } catch (const peptkit::core::OutputError& e) {
        EXPECT_NE(std::string(e.what()).find(dir.file("nothere/f.h5") + ": cannot write into"),
                  std::string::npos)
            << e.what();
    }
}

TEST(OutputGroup, FoldersMadeForTheOutputsGoWhenTheyAreNotCommitted) {
    TempDir dir;
    fs::create_directory(dir.file("kept"));
    {
        OutputGroup g;
        g.make_folder(dir.file("a/b"));
        g.make_folder(dir.file("kept"));
        peptkit::core::write_text_file(g.stage_folder(dir.file("a/b")) + "/x.png", "png\n");
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"kept"}));
    {
        OutputGroup g;
        g.make_folder(dir.file("a/b"));
        peptkit::core::write_text_file(g.stage_folder(dir.file("a/b")) + "/x.png", "png\n");
        g.commit();
    }
    EXPECT_EQ(read(dir.file("a/b/x.png")), "png\n");
    dir.write("file", "");
    OutputGroup g;
    EXPECT_THROW(g.make_folder(dir.file("file")), peptkit::core::OutputError);
}

TEST(OutputGroup, OnlyUnlockedStagingFoldersAreRemoved) {
    TempDir dir;
    const std::string killed = ".peptkit-stage-0123456789abcdef";  // no lock: its run is gone
    const std::string running = ".peptkit-stage-fedcba9876543210";
    // An earlier version's name, of a PID this process cannot see (a run in a container): it
    // was removed with what it held; nothing proves it stale.
    const std::string pid_named = ".peptkit-stage-" + std::to_string(dead_pid()) + "-1";
    for (const std::string& d : {killed, running, pid_named}) {
        fs::create_directory(dir.file(d));
        dir.write(d + "/f.h5", "staged");
    }
    {
        // The lock a live run holds on its staging folder (from another process it is the same).
        const int fd = ::open(dir.file(running).c_str(), O_RDONLY | O_DIRECTORY);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
        OutputGroup g;
        g.stage(dir.file("f.h5"));
        const auto left = dir.entries();
        EXPECT_EQ(std::count(left.begin(), left.end(), killed), 0);
        EXPECT_EQ(std::count(left.begin(), left.end(), running), 1);
        EXPECT_EQ(std::count(left.begin(), left.end(), pid_named), 1);
        EXPECT_TRUE(fs::exists(dir.file(running + "/f.h5")));
        g.discard();
        ::close(fd);
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{pid_named, running}));
}

TEST(OutputGroup, AnEarlierRunsOwnedFilesNotWrittenAgainAreRemoved) {
    TempDir dir;
    dir.write("phi_small_xy.png", "an earlier run's, of two species");
    dir.write("occupancy_xy.png", "an earlier run's");
    dir.write("notes.txt", "the user's");
    fs::create_directory(dir.file("velocity_xy.png"));  // not a regular file: stays
    OutputGroup g;
    for (const char* f : {"phi_small_xy.png", "occupancy_xy.png", "velocity_xy.png"})
        g.own(dir.file(f));
    peptkit::core::write_text_file(g.stage(dir.file("occupancy_xy.png")), "this run's\n");
    EXPECT_EQ(read(dir.file("phi_small_xy.png")), "an earlier run's, of two species");
    g.commit();
    EXPECT_EQ(dir.entries(),
              (std::vector<std::string>{"notes.txt", "occupancy_xy.png", "velocity_xy.png"}));
    EXPECT_EQ(read(dir.file("occupancy_xy.png")), "this run's\n");
}

TEST(OutputGroup, AFifoInTheWayIsFoundBeforeAnyFileMoves) {
    TempDir dir;
    ASSERT_EQ(::mkfifo(dir.file("b.png").c_str(), 0600), 0);
    OutputGroup g;
    peptkit::core::write_text_file(g.stage(dir.file("a.png")), "a\n");
    peptkit::core::write_text_file(g.stage(dir.file("c.png")), "c\n");
    // b.png staged as a regular file, then the FIFO there is found at the commit.
    const std::string staged_b = g.stage(dir.file("b.png"));
    std::ofstream(staged_b) << "b\n";
    EXPECT_THROW(g.commit(), peptkit::core::OutputError);
    EXPECT_FALSE(fs::exists(dir.file("a.png")));
    EXPECT_TRUE(fs::is_fifo(fs::symlink_status(dir.file("b.png"))));
}

}  // namespace
