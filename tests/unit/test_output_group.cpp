// Several outputs that appear together or not at all: nothing under a final name before the
// commit, everything after it; a group given up (an error, a signal) leaves the outputs of an
// earlier run as they were; a folder in the way is found before any file moves; messages name
// the final paths; the staging folders of killed runs are removed by the next group.
#include "peptkit/core/output_group.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "peptkit/core/error.hpp"
#include "peptkit/core/write_text_file.hpp"
#include "temp_dir.hpp"

namespace {

using peptkit::OutputGroup;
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
    peptkit::write_text_file(a, "fields\n");
    peptkit::write_text_file(b, "xdmf\n");
    peptkit::write_text_file(g.stage_folder(dir.file("png")) + "/map.png", "png\n");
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
        peptkit::write_text_file(g.stage(dir.file("f.h5")), "new fields\n");
        peptkit::write_text_file(g.stage(dir.file("f.xdmf")), "new xdmf\n");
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
    peptkit::write_text_file(g.stage(dir.file("f.h5")), "new fields\n");
    peptkit::write_text_file(g.stage(dir.file("f.xdmf")), "new xdmf\n");
    try {
        g.commit();
        FAIL() << "no error";
    } catch (const peptkit::OutputError& e) {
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
        g.write([&] { throw peptkit::OutputError(staged + ": cannot write (File too large)"); });
        FAIL() << "no error";
    } catch (const peptkit::OutputError& e) {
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
    } catch (const peptkit::OutputError& e) {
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
        peptkit::write_text_file(g.stage_folder(dir.file("a/b")) + "/x.png", "png\n");
    }
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"kept"}));
    {
        OutputGroup g;
        g.make_folder(dir.file("a/b"));
        peptkit::write_text_file(g.stage_folder(dir.file("a/b")) + "/x.png", "png\n");
        g.commit();
    }
    EXPECT_EQ(read(dir.file("a/b/x.png")), "png\n");
    dir.write("file", "");
    OutputGroup g;
    EXPECT_THROW(g.make_folder(dir.file("file")), peptkit::OutputError);
}

TEST(OutputGroup, TheStagingFoldersOfKilledRunsAreRemoved) {
    TempDir dir;
    const std::string dead = ".peptkit-stage-" + std::to_string(dead_pid()) + "-1";
    const std::string alive = ".peptkit-stage-" + std::to_string(::getppid()) + "-1";
    fs::create_directory(dir.file(dead));
    dir.write(dead + "/f.h5", "left by a killed run");
    fs::create_directory(dir.file(alive));
    OutputGroup g;
    g.stage(dir.file("f.h5"));
    const auto left = dir.entries();
    EXPECT_EQ(std::count(left.begin(), left.end(), dead), 0);
    EXPECT_EQ(std::count(left.begin(), left.end(), alive), 1);
    g.discard();
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{alive}));
}

}  // namespace
