// CSV and parallel-screens LOR readers: layouts, real recordings, and every kind of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "peptkit/core/error.hpp"
#include "peptkit/core/lor_formats.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/core/text_lines.hpp"
#include "temp_dir.hpp"

using peptkit::core::InputError;
using peptkit::core::LorBlock;
using peptkit::core::LorReaderOptions;
using peptkit::testing::TempDir;

namespace {

LorBlock read_csv_text(const std::string& text, std::size_t chunk = 3) {
    auto r = peptkit::core::make_csv_lor_reader_from_memory("mem.csv", text);
    LorBlock all;
    while (r->read(all, chunk) > 0) {
    }
    return all;
}

// The message of the InputError that reading `text` as CSV throws ("" if none).
std::string csv_error(const std::string& text) {
    try {
        read_csv_text(text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string screens_error(const std::string& text) {
    try {
        auto r = peptkit::core::make_screens_lor_reader_from_memory("mem.txt", text);
        peptkit::core::read_all_lors(*r);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// The shared real recordings: the tests on them are skipped, saying so, when they are absent.
const std::string data = PEPTKIT_SHARED_DATA "/pept-example/";

}  // namespace

TEST(NumberFields, SplitsOnCommasAndWhiteSpace) {
    double v[4];
    auto p = peptkit::core::parse_number_fields("  1.5, -2\t3e2 ,+4  ", v);
    EXPECT_EQ(p.status, peptkit::core::FieldStatus::ok);
    EXPECT_EQ(p.count, 4u);
    EXPECT_EQ(v[0], 1.5);
    EXPECT_EQ(v[1], -2.0);
    EXPECT_EQ(v[2], 300.0);
    EXPECT_EQ(v[3], 4.0);
    // More fields than room: counted, not parsed.
    EXPECT_EQ(peptkit::core::parse_number_fields("1 2 3 4 5 6", v).count, 6u);
    EXPECT_EQ(peptkit::core::parse_number_fields("1,,2", v).status,
              peptkit::core::FieldStatus::empty_field);
    EXPECT_EQ(peptkit::core::parse_number_fields("1,2,", v).status,
              peptkit::core::FieldStatus::empty_field);
    EXPECT_EQ(peptkit::core::parse_number_fields("1,x", v).status,
              peptkit::core::FieldStatus::not_a_number);
    EXPECT_EQ(peptkit::core::parse_number_fields("1,2..", v).status,
              peptkit::core::FieldStatus::not_a_number);
    EXPECT_EQ(peptkit::core::parse_number_fields("nan 1", v).status,
              peptkit::core::FieldStatus::not_finite);
    EXPECT_EQ(peptkit::core::parse_number_fields("1 -inf", v).status,
              peptkit::core::FieldStatus::not_finite);
    EXPECT_EQ(peptkit::core::parse_number_fields("1e999", v).status,
              peptkit::core::FieldStatus::not_finite);
}

TEST(TextLines, SplitsLinesAcrossBlocksAndHandlesCrLf) {
    TempDir dir;
    std::string text;
    for (int i = 0; i < 1000; ++i) text += "line " + std::to_string(i) + (i % 2 ? "\r\n" : "\n");
    text += "last without newline";
    auto path = dir.write("lines.txt", text);
    peptkit::core::TextLines lines(path, 64);  // tiny blocks: lines straddle block edges
    std::string_view l;
    int count = 0;
    while (lines.next(l)) {
        if (count < 1000)
            EXPECT_EQ(l, "line " + std::to_string(count));
        else
            EXPECT_EQ(l, "last without newline");
        ++count;
        EXPECT_EQ(lines.line_number(), static_cast<std::uint64_t>(count));
    }
    EXPECT_EQ(count, 1001);
    EXPECT_EQ(lines.bytes_done(), text.size());
}

TEST(TextLines, RefusesEndlessLinesInsteadOfGrowingWithoutBound) {
    TempDir dir;
    auto path = dir.write("binary.csv", "1,2,3,4,5,6,7\n" + std::string(5 << 20, 'x'));
    peptkit::core::TextLines lines(path, 1 << 16);
    std::string_view l;
    ASSERT_TRUE(lines.next(l));
    try {
        lines.next(l);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  path + ":2: line longer than 4 MiB: not a text file of this format?");
    }
}

TEST(CsvReader, ReadsPeptColumnOrderWithHeaderCommentsAndSeparators) {
    LorBlock b = read_csv_text(
        "t,x1,y1,z1,x2,y2,z2\n"
        "# a comment\n"
        "0.5,1,2,3,4,5,6\n"
        "\n"
        "1.0 -1 -2 -3 -4 -5 -6\n"
        "1.0\t7, 8 ,9,10,11,12\r\n");
    ASSERT_EQ(b.size(), 3u);
    EXPECT_EQ(b.row(0), (peptkit::core::LorRow{0.5, 1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(b.row(1), (peptkit::core::LorRow{1.0, -1, -2, -3, -4, -5, -6}));
    EXPECT_EQ(b.row(2), (peptkit::core::LorRow{1.0, 7, 8, 9, 10, 11, 12}));
    EXPECT_EQ(read_csv_text("1,2,3,4,5,6,7\n").size(), 1u);  // header is optional
}

TEST(CsvReader, BadInputNamesFileLineAndProblem) {
    EXPECT_EQ(csv_error("1,2,3,4,5,6,7\n2,2,3,x,5,6,7\n"),
              "mem.csv:2: column 4: 'x' is not a number");
    EXPECT_EQ(csv_error("1,2,3,4,5,6,7,8\n"),
              "mem.csv:1: expected 7 columns (t,x1,y1,z1,x2,y2,z2), found 8");
    EXPECT_EQ(csv_error("1,2,3,4,5,6\n2,2,3,4,5,6,7\n"),
              "mem.csv:1: expected 7 columns (t,x1,y1,z1,x2,y2,z2), found 6");
    EXPECT_NE(csv_error("1,2,3,nan,5,6,7\n").find("mem.csv:1: column 4"), std::string::npos);
    EXPECT_NE(csv_error("1,2,3,4,5,inf,7\n").find("not a finite number"), std::string::npos);
    EXPECT_NE(
        csv_error("1,2,3,4,5,6,7\n0.5,2,3,4,5,6,7\n").find("mem.csv: line 2: time goes backwards"),
        std::string::npos);
    EXPECT_EQ(csv_error("t,x1\nt,x1,y1\n"),
              "mem.csv:1: the header line names the columns 't,x1', but a CSV LOR file's header "
              "names t,x1,y1,z1,x2,y2,z2 (in any order)");
    EXPECT_EQ(csv_error("1,2,3,4,5,6,7\nt,x1,y1\n"), "mem.csv:2: column 1: 't' is not a number");
    // Bytes that are not printable are shown escaped.
    EXPECT_EQ(csv_error(std::string("1,2,3,\x01\xff,5,6,7\n")),
              "mem.csv:1: column 4: '\\x01\\xFF' is not a number");
    EXPECT_EQ(csv_error("1,2,3,4,5,6,7\n1,2,,4,5,6,7\n"), "mem.csv:2: column 3: empty field");
}

// A header names the columns: the rows are read by those names, in any order and case; a header
// naming other columns is refused (a screens export read as CSV is recognised as such).
TEST(CsvReader, ColumnsByTheHeadersNames) {
    const LorBlock plain = read_csv_text("t,x1,y1,z1,x2,y2,z2\n1,2,3,4,5,6,7\n");
    const LorBlock permuted = read_csv_text("T, z2, Y2, x2, z1, y1, x1\n1,7,6,5,4,3,2\n");
    ASSERT_EQ(permuted.size(), 1u);
    EXPECT_EQ(permuted.row(0), plain.row(0));
    EXPECT_EQ(permuted.row(0), (peptkit::core::LorRow{1, 2, 3, 4, 5, 6, 7}));
    EXPECT_EQ(read_csv_text("# no header\n1,2,3,4,5,6,7\n").row(0), plain.row(0));
    EXPECT_NE(csv_error("t,x1,y1,z1,x2,y2,zz\n1,2,3,4,5,6,7\n")
                  .find("mem.csv:1: the header line names the columns 't,x1,y1,z1,x2,y2,zz'"),
              std::string::npos);
    EXPECT_NE(csv_error("t,x1,y1,z1,x2,y2,z2,e\n1,2,3,4,5,6,7,8\n").find("mem.csv:1: the header"),
              std::string::npos);
    EXPECT_NE(csv_error("Parallel screens export\nSeparation= 712\n1 2 3 4 5\n")
                  .find("this looks like a parallel-screens export (format 'screens')"),
              std::string::npos);
}

// A parallel-screens export read as CSV: its header is free text whose first line says nothing
// of screens, with "Separation=" further down. The CSV reader recognises it as the format table
// does (looks_like_screens_export) and says so, naming the header line and no program option;
// a bad header of anything else gets no such hint.
TEST(CsvReader, AScreensExportReadAsCsvIsNamed) {
    const std::string hint = ": this looks like a parallel-screens export (format 'screens')";
    const std::string export_text =
        "University of Birmingham Positron Imaging Centre\n"
        "\n"
        "This is a sample of an experiment. Each row represents [t, x1, y1, x2, y2]\n"
        "Separation=   712\n"
        "f(opt) :  0.050      Displacement parameters :    300,   400,  1500\n"
        "0.9 279.7 134.5 198.2 114.5\n"
        "1.2 280.0 133.0 197.0 115.0\n";
    const std::string m = csv_error(export_text);
    EXPECT_EQ(m.rfind("mem.csv:1: the header line names the columns 'university,of,birmingham", 0),
              0u)
        << m;
    EXPECT_EQ(m.substr(m.size() - hint.size()), hint) << m;
    EXPECT_EQ(m.find("--"), std::string::npos) << m;
    // After '#' comments and blank lines the header line is named by its own number.
    EXPECT_EQ(csv_error("# exported\n\n" + export_text).rfind("mem.csv:3: the header line", 0), 0u);
    // The format table recognises the same text.
    EXPECT_TRUE(peptkit::core::looks_like_screens_export(export_text));
    // Not a screens export: rows before any Separation=, or none at all.
    for (const std::string& other :
         {std::string("time,a,b,c,d,e,f\n1,2,3,4,5,6,7\nSeparation= 712\n"),
          std::string("Some export\nwith free text\n1 2 3 4 5\n"), std::string("t,x1,y1\n")}) {
        EXPECT_FALSE(peptkit::core::looks_like_screens_export(other)) << other;
        const std::string e = csv_error(other);
        EXPECT_NE(e.find("the header line names the columns"), std::string::npos) << e;
        EXPECT_EQ(e.find("parallel-screens"), std::string::npos) << e;
    }
}

// The real export, read with the CSV format named: refused, with the hint.
TEST(CsvReader, TheRealScreensExportReadAsCsvIsNamed) {
    const std::string path = data + "sample_2p_static.csv";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent: test skipped";
    LorReaderOptions opt;
    opt.format = "csv";
    std::string m;
    try {
        auto r = peptkit::core::open_lor_reader(path, opt);
        peptkit::core::read_all_lors(*r);
    } catch (const InputError& e) {
        m = e.what();
    }
    EXPECT_EQ(m.rfind(path + ":1: the header line names the columns", 0), 0u) << m;
    EXPECT_NE(m.find("this looks like a parallel-screens export (format 'screens')"),
              std::string::npos)
        << m;
}

// Coordinates beyond the bound (1e6 mm unless told otherwise) are refused with the value.
TEST(CsvReader, CoordinatesBeyondTheBound) {
    EXPECT_EQ(csv_error("1,2,3,4,5,6,7\n2,1e300,3,4,5,6,7\n"),
              "mem.csv: line 2: x1 = 1e+300 mm lies beyond 1e+06 mm, the bound for a coordinate "
              "(a corrupt value, or not millimetres?)");
    EXPECT_NE(csv_error("1,2,3,4,5,6,-2000000\n").find("z2 = -2e+06 mm lies beyond"),
              std::string::npos);
    // A time has no such bound; a looser bound admits larger coordinates.
    EXPECT_EQ(read_csv_text("1e15,2,3,4,5,6,7\n").t[0], 1e15);
    peptkit::core::LorReaderOptions loose;
    loose.max_coordinate = 1e7;
    auto r = peptkit::core::make_csv_lor_reader_from_memory("mem.csv", "1,2,3,4,5,6,5e6\n", loose);
    EXPECT_EQ(peptkit::core::read_all_lors(*r).z2[0], 5e6);
}

TEST(CsvReader, ShortLastRowIsATrailerWithAWarning) {
    auto r = peptkit::core::make_csv_lor_reader_from_memory("mem.csv", "1,2,3,4,5,6,7\n12\n\n");
    EXPECT_EQ(peptkit::core::read_all_lors(*r).size(), 1u);
    ASSERT_EQ(r->warnings().size(), 1u);
    EXPECT_NE(r->warnings()[0].find("mem.csv:2: last line is not a full row"), std::string::npos);
}

TEST(ScreensReader, ReadsHeaderSeparationAndRows) {
    const std::string text =
        "Some facility header\n"
        "f(opt) :  0.050\n"
        "Separation=   712\n"
        "\n"
        "  0.9\t279.7\t134.5\t198.2\t114.5\n"
        "  1.0\t155.2\t88.5\t129.8\t365.8\n";
    auto r = peptkit::core::make_screens_lor_reader_from_memory("mem.txt", text);
    LorBlock b = peptkit::core::read_all_lors(*r);
    ASSERT_EQ(b.size(), 2u);
    EXPECT_EQ(b.row(0), (peptkit::core::LorRow{0.9, 279.7, 134.5, 0.0, 198.2, 114.5, 712.0}));
    EXPECT_EQ(b.row(1), (peptkit::core::LorRow{1.0, 155.2, 88.5, 0.0, 129.8, 365.8, 712.0}));
    // --separation overrides the header.
    auto r2 =
        peptkit::core::make_screens_lor_reader_from_memory("mem.txt", text, {.separation = 600.0});
    EXPECT_EQ(peptkit::core::read_all_lors(*r2).z2[0], 600.0);
}

TEST(ScreensReader, BadInput) {
    EXPECT_NE(screens_error("0.9 1 2 3 4\n").find("no 'Separation=' header"), std::string::npos);
    EXPECT_EQ(screens_error("Separation= 700\n1 2 3 4 5\n2 2 3 4\n3 1 2 3 4\n"),
              "mem.txt:3: expected 5 columns (t x1 y1 x2 y2), found 4");
    EXPECT_EQ(screens_error("Separation= 700\n1 2 3 4 5\n2 2 3 4 5 6\n"),
              "mem.txt:3: expected 5 columns (t x1 y1 x2 y2), found 6");
    EXPECT_EQ(screens_error("Separation= 700\n1 2 3 4 5\n2 2 y 4 5\n"),
              "mem.txt:3: column 3: 'y' is not a number");
    EXPECT_NE(screens_error("Separation= 700\n2 2 3 4 5\n1 2 3 4 5\n").find("time goes backwards"),
              std::string::npos);
    EXPECT_NE(screens_error("Separation= abc\n1 2 3 4 5\n").find("mem.txt:1: 'Separation='"),
              std::string::npos);
    EXPECT_NE(screens_error("").find("empty"), std::string::npos);
}

TEST(ScreensReader, RealStaticRecording) {
    LorReaderOptions opt;
    opt.format = "screens";
    const std::string path = data + "sample_2p_static.csv";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent: test skipped";
    auto r = peptkit::core::open_lor_reader(path, opt);
    LorBlock b = peptkit::core::read_all_lors(*r);
    ASSERT_EQ(b.size(), 30026u);
    EXPECT_EQ(b.z2.front(), 712.0);
    EXPECT_EQ(b.z1.back(), 0.0);
    EXPECT_EQ(b.row(0), (peptkit::core::LorRow{0.9, 279.7, 134.5, 0.0, 198.2, 114.5, 712.0}));
    EXPECT_EQ(b.t.back(), 728.0);
    ASSERT_EQ(r->warnings().size(), 1u);  // the file ends with a lone "7"
    // Every hit lies on the screens' area.
    for (std::size_t i = 0; i < b.size(); ++i) {
        ASSERT_GE(b.x1[i], 0.0);
        ASSERT_LE(b.x1[i], 600.0);
        ASSERT_GE(b.y2[i], 0.0);
    }
}

TEST(ScreensReader, RealRotatingRecordingInChunks) {
    LorReaderOptions opt;
    opt.format = "screens";
    const std::string path = data + "sample_2p_42rpm.csv";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent: test skipped";
    auto r = peptkit::core::open_lor_reader(path, opt);
    LorBlock all;
    std::size_t calls = 0;
    while (r->read(all, 7777) > 0) ++calls;
    EXPECT_EQ(all.size(), 80000u);
    EXPECT_EQ(calls, 11u);
    EXPECT_EQ(all.t.back(), 1666.0);
    EXPECT_TRUE(r->warnings().empty());
}

TEST(LorFiles, MissingAndUnreadableFiles) {
    TempDir dir;
    try {
        peptkit::core::open_lor_reader(dir.file("absent.csv"));
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("absent.csv: cannot open"), std::string::npos);
    }
    EXPECT_THROW(peptkit::core::open_lor_reader(dir.file("")), InputError);  // a directory
}

// The joining rules of lor_formats.hpp: absolute times must follow each other; exports whose
// clock may start afresh continue from the previous file's end, which is reported; the same
// file twice is refused.
TEST(LorFiles, SeveralFilesJoinInTime) {
    TempDir dir;
    auto a = dir.write("a.csv", "1,0,0,0,1,1,1\n2,0,0,0,1,1,1\n");
    auto b = dir.write("b.csv", "2,0,0,0,1,1,1\n4,0,0,0,1,1,1\n");  // continues (ties allowed)
    auto c = dir.write("c.csv", "0,0,0,0,1,1,1\n1,0,0,0,1,1,1\n");  // starts before b ends
    {
        auto r = peptkit::core::open_lor_readers({a, b});
        EXPECT_EQ(peptkit::core::read_all_lors(*r).t, (std::vector<double>{1, 2, 2, 4}));
        EXPECT_TRUE(r->warnings().empty());
    }
    try {
        auto r = peptkit::core::open_lor_readers({a, b, c});
        peptkit::core::read_all_lors(*r);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  c + ": its first time, 0 ms, is before the last time of " + b +
                      ", 4 ms: files of absolute times joined in one stream must follow each "
                      "other in time");
    }
    // Parallel-screens exports: the second starts afresh and is shifted; a third that starts
    // after the (shifted) second ends keeps its times.
    auto s1 = dir.write("s1.txt", "Separation= 700\n1 0 0 1 1\n3 0 0 1 1\n");
    auto s2 = dir.write("s2.txt", "Separation= 700\n0 0 0 1 1\n2 0 0 1 1\n");
    auto s3 = dir.write("s3.txt", "Separation= 700\n9 0 0 1 1\n");
    LorReaderOptions screens;
    screens.format = "screens";
    auto r = peptkit::core::open_lor_readers({s1, s2, s3}, screens);
    EXPECT_EQ(peptkit::core::read_all_lors(*r).t, (std::vector<double>{1, 3, 3, 5, 9}));
    ASSERT_EQ(r->warnings().size(), 1u);
    EXPECT_EQ(r->warnings()[0], s2 + ": joined after " + s1 +
                                    ": its times continue from 3 ms (its clock starts "
                                    "afresh)");
    // The same file twice, under another name too.
    std::filesystem::create_symlink(a, dir.file("link.csv"));
    for (const auto& again : {a, dir.file("link.csv")}) {
        try {
            peptkit::core::open_lor_readers({a, b, again});
            ADD_FAILURE() << "no error";
        } catch (const peptkit::core::ParameterError& e) {
            EXPECT_NE(std::string(e.what()).find("is given twice (it is the same file as " + a),
                      std::string::npos)
                << e.what();
        }
    }
}
