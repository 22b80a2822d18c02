// Regression tests for the libFuzzer targets tests/fuzz/fuzz_{csv,screens,adac}.cpp.
//
// Each input goes through the same check as in the fuzz targets: the reader is read to the end
// twice (in chunks of one LOR, and with read_all_lors; ADAC also with a 3-word buffer), only an
// InputError may escape, both readings must agree, and every LOR must be finite and in time
// order. The seed corpora in tests/fuzz/corpus/ are replayed here with their known answers, so
// a seed that stops being valid is noticed; an input that ever crashes a fuzz target is added to
// `crashers` below with the reader it crashed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "peptkit/core/adac_reader.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_reader.hpp"

namespace {

using peptkit::core::LorBlock;
using peptkit::core::LorReader;

using peptkit::testing::Reading;
using MakeReader = std::function<std::unique_ptr<LorReader>()>;

// The fuzz targets' check: two readings agree, LORs finite and in time order.
Reading read_checked(const MakeReader& small, const MakeReader& large) {
    Reading a = peptkit::testing::read_everything(small, 1);
    Reading b = peptkit::testing::read_everything(large, 0);
    EXPECT_EQ(peptkit::testing::compare_readings(a, b), "");
    return a;
}

enum class Target { csv, screens, screens_100, adac };

Reading run_target(Target target, const std::string& bytes) {
    std::string_view text(bytes);
    std::span<const std::uint8_t> raw(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                      bytes.size());
    switch (target) {
        case Target::csv: {
            MakeReader make = [text] {
                return peptkit::core::make_csv_lor_reader_from_memory("fuzz.csv", text);
            };
            return read_checked(make, make);
        }
        case Target::screens:
        case Target::screens_100: {
            std::optional<double> separation;
            if (target == Target::screens_100) separation = 100.0;
            MakeReader make = [text, separation] {
                return peptkit::core::make_screens_lor_reader_from_memory(
                    "fuzz.txt", text, {.separation = separation});
            };
            return read_checked(make, make);
        }
        case Target::adac: {
            MakeReader small = [raw] {
                return peptkit::core::make_adac_lor_reader_from_memory("fuzz.da01", raw, 3);
            };
            MakeReader large = [raw] {
                return peptkit::core::make_adac_lor_reader_from_memory("fuzz.da01", raw);
            };
            return read_checked(small, large);
        }
    }
    return {};
}

std::string corpus_dir(const std::string& name) {
    return std::string(PEPTKIT_SOURCE_DIR) + "/tests/fuzz/corpus/" + name;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in) << path;
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// What a seed must give: a number of LORs (and warnings), or an error containing `error`.
struct SeedAnswer {
    Target target;
    std::string file;
    std::size_t lors;
    std::string error;  // empty: no error expected
    std::size_t warnings = 0;
};

TEST(FuzzRegressions, SeedsGiveTheirKnownAnswers) {
    const std::vector<SeedAnswer> answers = {
        {Target::csv, "csv/header_rows.csv", 3, ""},
        {Target::csv, "csv/comments_spaces.csv", 4, ""},
        {Target::csv, "csv/short_trailer.csv", 2, "", 1},
        {Target::csv, "csv/bad_rows.csv", 0, "fuzz.csv: line 2: time goes backwards"},
        {Target::screens, "screens/with_separation.txt", 3, "", 1},
        {Target::screens_100, "screens/with_separation.txt", 3, "", 1},
        {Target::screens, "screens/no_header.txt", 0, "fuzz.txt:1: parallel-screens data"},
        {Target::screens_100, "screens/no_header.txt", 3, ""},
        {Target::screens, "screens/bad_separation.txt", 0, "fuzz.txt:2: 'Separation='"},
        {Target::screens, "screens/crlf_short_row.txt", 0, "fuzz.txt:3: expected 5 columns"},
        {Target::adac, "adac/small.da01", 6, ""},
    };
    for (const auto& a : answers) {
        SCOPED_TRACE(a.file);
        Reading r = run_target(a.target, read_file(corpus_dir(a.file)));
        if (a.error.empty()) {
            EXPECT_EQ(r.error, "");
            EXPECT_EQ(r.lors.size(), a.lors);
            EXPECT_EQ(r.warnings.size(), a.warnings);
        } else {
            EXPECT_NE(r.error.find(a.error), std::string::npos) << r.error;
        }
    }
    // The separation: from the header, or the one given.
    Reading from_file =
        run_target(Target::screens, read_file(corpus_dir("screens/with_separation.txt")));
    Reading given =
        run_target(Target::screens_100, read_file(corpus_dir("screens/with_separation.txt")));
    ASSERT_EQ(from_file.lors.size(), 3u);
    ASSERT_EQ(given.lors.size(), 3u);
    EXPECT_EQ(from_file.lors.z2[0], 712.0);
    EXPECT_EQ(given.lors.z2[0], 100.0);
}

TEST(FuzzRegressions, EverySeedPassesTheFuzzCheck) {
    const std::vector<std::pair<std::string, std::vector<Target>>> dirs = {
        {"csv", {Target::csv}},
        {"screens", {Target::screens, Target::screens_100}},
        {"adac", {Target::adac}}};
    std::size_t seeds = 0;
    for (const auto& [dir, targets] : dirs) {
        for (const auto& entry : std::filesystem::directory_iterator(corpus_dir(dir))) {
            SCOPED_TRACE(entry.path().string());
            std::string bytes = read_file(entry.path().string());
            EXPECT_LT(bytes.size(), 10000u) << "seeds stay small";
            for (Target t : targets) run_target(t, bytes);
            ++seeds;
        }
    }
    EXPECT_GE(seeds, 9u);
}

// Inputs that once crashed a fuzz target (none so far: the runs of fuzz_csv, fuzz_screens and
// fuzz_adac were clean), and hand-made inputs at the edges the fuzzers probe.
struct Crasher {
    Target target;
    std::string bytes;
    std::string what;      // what the reader must answer: an error containing this, or "" for none
    std::size_t lors = 0;  // with no error: how many LORs
};

std::string adac_prefix(std::uint32_t separation) {
    std::string s(1008, ' ');
    for (int i = 0; i < 4; ++i) s[i] = static_cast<char>(separation >> (8 * i));
    s[4] = s[5] = s[6] = s[7] = 0;
    return s;
}

std::string le32(std::uint32_t w) {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[i] = static_cast<char>(w >> (8 * i));
    return s;
}

TEST(FuzzRegressions, EdgeInputs) {
    const std::string marker = le32(0xFACEFACEu);
    const std::vector<Crasher> inputs = {
        {Target::csv, "", ""},
        // A first line that is no header of LOR columns (here binary), shown escaped.
        {Target::csv, std::string("\0\0\0\n1,2,3,4,5,6,7", 17),
         "fuzz.csv:1: the header line names the columns '\\x00\\x00\\x00'"},
        {Target::csv, "1e400,0,0,0,0,0,0\n", "fuzz.csv:1:"},
        {Target::csv, "t\n" + std::string(70000, '9'), "fuzz.csv:1: the header line names"},
        {Target::screens, "", "fuzz.txt: empty"},
        {Target::screens_100, "Separation=\n", "fuzz.txt:1:"},
        {Target::screens_100, "\r\n\r\n-0 -0 -0 -0 -0\r\n", "", 1},
        {Target::adac, "", "fuzz.da01: byte 0:"},
        {Target::adac, adac_prefix(712), "fuzz.da01: byte 1008:"},
        {Target::adac, adac_prefix(0x80000000u) + marker, "fuzz.da01: byte 0: head separation"},
        // Markers only: each marker's clock word is the next marker.
        {Target::adac, adac_prefix(712) + marker + marker + marker + marker + marker + marker,
         "fuzz.da01: byte 1032: the file ends after 2 buffer(s)"},
        // Buffer clock times that wrap around 2^32 (as pept's int32 differences do).
        {Target::adac,
         adac_prefix(712) + marker + le32(0xFFFFFFF0u) + le32(0x00000280u) + marker +
             le32(0xFFFFFFFFu) + le32(0x64000280u) + marker + le32(0x0000000Eu) + marker,
         ""},
    };
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        SCOPED_TRACE("input " + std::to_string(i));
        Reading r = run_target(inputs[i].target, inputs[i].bytes);
        if (inputs[i].what.empty()) {
            EXPECT_EQ(r.error, "");
            EXPECT_EQ(r.lors.size(), inputs[i].lors);
        } else {
            EXPECT_NE(r.error.find(inputs[i].what), std::string::npos) << r.error;
        }
    }
}

}  // namespace
