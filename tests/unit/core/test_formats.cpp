// The format tables: formats found by name and by file name, and every entry usable.
#include <gtest/gtest.h>

#include <set>

#include "peptkit/core/error.hpp"
#include "peptkit/core/format_table.hpp"
#include "peptkit/core/location_formats.hpp"
#include "peptkit/core/lor_formats.hpp"
#include "peptkit/core/track_reader.hpp"
#include "temp_dir.hpp"

using peptkit::core::InputError;
using peptkit::core::ParameterError;

TEST(FormatTable, ExtensionPatterns) {
    EXPECT_EQ(peptkit::core::lower_extension("a/b.CSV"), ".csv");
    EXPECT_EQ(peptkit::core::lower_extension("dir.x/noext"), "");
    EXPECT_TRUE(peptkit::core::extension_matches(".csv .txt", ".txt"));
    EXPECT_FALSE(peptkit::core::extension_matches(".csv .txt", ".tx"));
    EXPECT_TRUE(peptkit::core::extension_matches(".daNN", ".da07"));
    EXPECT_FALSE(peptkit::core::extension_matches(".daNN", ".da7"));
    EXPECT_FALSE(peptkit::core::extension_matches(".daNN", ".dat1"));
    EXPECT_FALSE(peptkit::core::extension_matches("", ""));
    EXPECT_EQ(peptkit::core::join_alternatives({"a"}), "a");
    EXPECT_EQ(peptkit::core::join_alternatives({"a", "b", "c"}), "a, b or c");
    EXPECT_EQ(peptkit::core::split_words(" a  b "), (std::vector<std::string>{"a", "b"}));
}

TEST(LorFormats, FromNamesAndExtensions) {
    EXPECT_EQ(peptkit::core::lor_format_for("a/b.CSV").name, "csv");
    EXPECT_EQ(peptkit::core::lor_format_for("b.txt").name, "csv");
    EXPECT_EQ(peptkit::core::lor_format_for("b.h5").name, "hdf5");
    EXPECT_EQ(peptkit::core::lor_format_for("b.hdf5").name, "hdf5");
    EXPECT_EQ(peptkit::core::lor_format_for("run.da01").name, "adac");
    EXPECT_EQ(peptkit::core::lor_format_for("run.da12").name, "adac");
    EXPECT_THROW(peptkit::core::lor_format_for("run.dat"), InputError);
    EXPECT_THROW(peptkit::core::lor_format_for("noext"), InputError);
    // A format named explicitly wins over the extension.
    EXPECT_EQ(
        peptkit::core::lor_format_for("export.csv", {.format = "screens", .separation = {}}).name,
        "screens");
    EXPECT_EQ(peptkit::core::lor_format_named("screens").name, "screens");
    try {
        peptkit::core::lor_format_named("xml");
        ADD_FAILURE() << "no error";
    } catch (const ParameterError& e) {
        EXPECT_STREQ(e.what(),
                     "unknown LOR format 'xml' (expected auto, csv, screens, hdf5 or adac)");
    }
    try {
        peptkit::core::lor_format_for("run.xyz");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "run.xyz: unknown LOR file format from the name '.xyz' (expected .csv, .txt, "
                     ".h5, .hdf5 or .daNN, or a format given by name)");
    }
}

TEST(LorFormats, EveryEntryIsComplete) {
    std::set<std::string_view> names;
    for (const auto& f : peptkit::core::lor_formats()) {
        EXPECT_TRUE(names.insert(f.name).second) << "two formats named " << f.name;
        EXPECT_NE(f.open_reader, nullptr) << f.name;
        EXPECT_FALSE(f.description.empty()) << f.name;
        // A format chosen by its extension is found by it.
        for (const auto& ext : peptkit::core::split_words(f.extensions)) {
            std::string file = "x" + ext;
            for (auto& c : file) c = c == 'N' ? '3' : c;
            EXPECT_EQ(peptkit::core::lor_format_for(file).name, f.name) << file;
        }
    }
}

TEST(LorFormats, WritersByNameRoundTrip) {
    peptkit::testing::TempDir dir;
    peptkit::core::LorBlock b;
    b.push_back(1.5, 1, 2, 3, 4, 5, 6);
    b.push_back(2.5, -1, -2, -3, -4, -5, -6);
    for (const auto& f : peptkit::core::lor_formats()) {
        if (f.open_writer == nullptr) continue;
        const std::string path = dir.file("w" + peptkit::core::split_words(f.extensions).front());
        auto w = peptkit::core::open_lor_writer(path);
        w->write(b.view());
        w->commit();
        const auto back = peptkit::core::read_all_lors(path);
        ASSERT_EQ(back.size(), 2u) << f.name;
        EXPECT_EQ(back.row(1), b.row(1)) << f.name;
    }
    try {
        peptkit::core::open_lor_writer(dir.file("run.da01"));
        ADD_FAILURE() << "no error";
    } catch (const ParameterError& e) {
        EXPECT_NE(std::string(e.what()).find("must end in .csv, .txt, .h5 or .hdf5"),
                  std::string::npos)
            << e.what();
    }
}

TEST(LocationFormats, ReadersAndWritersByName) {
    peptkit::testing::TempDir dir;
    peptkit::core::LocationBlock l;
    l.push_back(1.0, 2.0, 3.0, 4.0, 0.5);
    l.push_back(2.0, -2.0, -3.0, -4.0, 0.25);
    for (const auto& f : peptkit::core::location_formats()) {
        const std::string path = dir.file("l" + peptkit::core::split_words(f.extensions).front());
        auto w = peptkit::core::open_location_writer(path);
        w->write(l);
        w->commit();
        const auto back = peptkit::core::read_all_locations(path);
        ASSERT_EQ(back.size(), 2u) << f.name;
        EXPECT_EQ(back.z[1], -4.0);
        EXPECT_EQ(back.error[1], 0.25);
        if (f.name == "csv") {
            // The same file is a one-tracer track.
            const auto track = peptkit::core::read_all_track(path);
            ASSERT_EQ(track.size(), 2u);
            EXPECT_EQ(track.y[1], -3.0);
        }
    }
    EXPECT_THROW(peptkit::core::open_location_writer(dir.file("l.xyz")), ParameterError);
    EXPECT_THROW(peptkit::core::open_location_reader(dir.file("l.xyz")), InputError);
}
