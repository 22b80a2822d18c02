// Synthetic LOR files and their truth (forward_writer.hpp, truth.hpp), written and read back:
// a CSV output is the LOR file pept-locate reads plus LORS.truth.csv (header, '#' provenance,
// one row per LOR in order, NaN points for randoms); an HDF5 one holds /lors and /truth with
// its kind codes; neither appears before commit(); the file names a synthetic output makes are
// the ones forward_output_paths() lists.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/forward/forward_writer.hpp"
#include "peptkit/forward/truth.hpp"
#include "temp_dir.hpp"

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;

namespace {

void three(LorBlock& lors, TruthBlock& truth) {
    lors.push_back(1.0, 10, 20, -10, 30, 40, 510);
    lors.push_back(2.5, 11, 21, -10, 31, 41, 510);
    lors.push_back(4.0, 12, 22, -10, 32, 42, 510);
    truth.push_back(LorKind::true_coincidence, 0, 1, 2, 3, 1.5, 2.5, 3.5);
    truth.push_back(LorKind::scattered, 1, 4, 5, 6, 4.5, 5.5, 6.5);
    truth.push_back(LorKind::random, -1, NAN, NAN, NAN, NAN, NAN, NAN);
}

std::vector<std::string> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

LorBlock read_back(const std::string& path) {
    auto reader = open_lor_reader(path, {});
    LorBlock b;
    while (reader->read(b, 1000) > 0) {
    }
    return b;
}

}  // namespace

TEST(ForwardWriter, ACsvOutputIsALorFileWithItsTruthBeside) {
    const peptkit::testing::TempDir dir;
    const std::string out = dir.file("lors.csv");
    LorBlock lors;
    TruthBlock truth;
    three(lors, truth);
    auto w = open_forward_writer(out, "made by a test\nsecond line");
    w->write(lors.view(), truth);
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(truth_path_for(out)));
    w->commit();
    const LorBlock back = read_back(out);
    ASSERT_EQ(back.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(back.row(i), lors.row(i));
    EXPECT_EQ(truth_path_for(out), dir.file("lors.truth.csv"));
    const auto t = lines(truth_path_for(out));
    ASSERT_GE(t.size(), 4u);
    EXPECT_EQ(t[0],
              "t,kind,tracer,annihilation_x,annihilation_y,annihilation_z,tracer_x,tracer_y,"
              "tracer_z");
    std::vector<std::string> rows;
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (!t[i].starts_with("#")) rows.push_back(t[i]);
    }
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0], "1,0,0,1,2,3,1.5,2.5,3.5");
    EXPECT_NE(rows[1].find(",1,1,4,5,6,4.5,5.5,6.5"), std::string::npos) << rows[1];
    EXPECT_NE(rows[2].find(",2,-1,"), std::string::npos) << rows[2];
    EXPECT_NE(rows[2].find("nan"), std::string::npos) << rows[2];
    for (const std::string& p : forward_output_paths(out)) {
        EXPECT_TRUE(std::filesystem::exists(p)) << p;
    }
}

TEST(ForwardWriter, AnHdf5OutputHoldsLorsAndTruthTogether) {
    const peptkit::testing::TempDir dir;
    const std::string out = dir.file("lors.h5");
    LorBlock lors;
    TruthBlock truth;
    three(lors, truth);
    auto w = open_forward_writer(out, "made by a test");
    w->write(lors.view(), truth);
    w->commit();
    EXPECT_EQ(forward_output_paths(out), std::vector<std::string>{out});
    const LorBlock back = read_back(out);
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back.row(2), lors.row(2));
    const h5::File f = h5::File::open(out);
    EXPECT_EQ(h5::Dataset::open(f, "/truth/tracer").read_all<std::int32_t>(),
              (std::vector<std::int32_t>{0, 1, -1}));
    EXPECT_EQ(h5::Dataset::open(f, "/truth/kind").read_all<std::int8_t>(),
              (std::vector<std::int8_t>{0, 1, 2}));
    const auto a = h5::Dataset::open(f, "/truth/annihilation").read_all<double>();
    ASSERT_EQ(a.size(), 9u);
    EXPECT_EQ(a[3], 4.0);
    EXPECT_TRUE(std::isnan(a[8]));
    EXPECT_EQ(f.open_group("/truth").string_attribute("kind_codes"), truth_kind_codes);
}

TEST(ForwardWriter, ANameOfNoSyntheticFormatIsRefused) {
    EXPECT_THROW(forward_output_paths("lors.adac"), ParameterError);
    const peptkit::testing::TempDir dir;
    EXPECT_THROW(open_forward_writer(dir.file("lors.da01"), ""), ParameterError);
    EXPECT_STREQ(lor_kind_name(LorKind::scattered), "scattered");
}
