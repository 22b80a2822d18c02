// HDF5 and CSV writers and readers: round trips and layouts, atomic outputs, bad files.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/object.hpp"  // the attributes of datasets and files
#include "peptkit/core/location_reader.hpp"
#include "peptkit/core/location_writer.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/core/lor_writer.hpp"
#include "temp_dir.hpp"

using peptkit::core::LorBlock;
using peptkit::testing::TempDir;

namespace {

LorBlock random_lors(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-400.0, 400.0);
    LorBlock b;
    double t = 1000.0;
    for (std::size_t i = 0; i < n; ++i) {
        t += std::uniform_real_distribution<double>(0.0, 0.05)(rng);
        b.push_back(t, u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
    }
    return b;
}

void write_lors(const std::string& path, const LorBlock& b, std::size_t pieces = 3) {
    auto w = peptkit::core::open_lor_writer(path);
    std::size_t step = (b.size() + pieces - 1) / pieces;
    for (std::size_t s = 0; s < b.size(); s += step)
        w->write(b.view().sub(s, std::min(step, b.size() - s)));
    w->commit();
}

void expect_same(const LorBlock& a, const LorBlock& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.row(i), b.row(i)) << "row " << i;
}

}  // namespace

TEST(LorRoundTrip, CsvToHdf5AndBackIsExact) {
    TempDir dir;
    LorBlock orig = random_lors(20000, 1);
    write_lors(dir.file("a.csv"), orig);
    LorBlock from_csv = peptkit::core::read_all_lors(dir.file("a.csv"));
    expect_same(orig, from_csv);  // shortest round-trip text: exact
    write_lors(dir.file("b.h5"), from_csv, 7);
    LorBlock from_h5 = peptkit::core::read_all_lors(dir.file("b.h5"));
    expect_same(orig, from_h5);
    write_lors(dir.file("c.csv"), from_h5);
    expect_same(orig, peptkit::core::read_all_lors(dir.file("c.csv")));
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.csv", "b.h5", "c.csv"}));
}

TEST(LorRoundTrip, Hdf5LayoutHasColumnsAndUnits) {
    TempDir dir;
    write_lors(dir.file("a.h5"), random_lors(100, 2));
    auto f = peptkit::core::h5::File::open(dir.file("a.h5"));
    auto d = peptkit::core::h5::Dataset::open(f, "/lors");
    EXPECT_EQ(d.shape(), (std::vector<hsize_t>{100, 7}));
    EXPECT_EQ(d.string_attribute("columns"), "t,x1,y1,z1,x2,y2,z2");
    EXPECT_EQ(d.string_attribute("units"), "ms,mm,mm,mm,mm,mm,mm");
}

TEST(LorRoundTrip, UncommittedWriterLeavesNothing) {
    TempDir dir;
    {
        auto w = peptkit::core::open_lor_writer(dir.file("a.h5"));
        w->write(random_lors(10, 3).view());
        auto c = peptkit::core::open_lor_writer(dir.file("b.csv"));
        c->write(random_lors(10, 3).view());
        // destroyed without commit(): an interrupted run
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(Hdf5Reader, BadFiles) {
    TempDir dir;
    auto expect_error = [&](const std::string& path, const std::string& part) {
        try {
            peptkit::core::read_all_lors(path);
            ADD_FAILURE() << "no error for " << path;
        } catch (const peptkit::core::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    expect_error(dir.write("text.h5", "not hdf5 at all"), "text.h5: not a readable HDF5 file");
    {
        auto f = peptkit::core::h5::File::create(dir.file("nolors.h5"));
        peptkit::core::h5::Dataset::write(f, "/other", {3}, std::vector<double>{1, 2, 3});
    }
    expect_error(dir.file("nolors.h5"), "no dataset '/lors'");
    {
        auto f = peptkit::core::h5::File::create(dir.file("shape.h5"));
        std::vector<double> v(12, 1.0);
        peptkit::core::h5::Dataset::write(f, "/lors", {2, 6}, v);
    }
    expect_error(dir.file("shape.h5"), "/lors must have shape (N, 7), found (2 x 6)");
    {
        auto f = peptkit::core::h5::File::create(dir.file("nan.h5"));
        std::vector<double> v(14, 1.0);
        v[7 + 3] = std::nan("");
        peptkit::core::h5::Dataset::write(f, "/lors", {2, 7}, v);
    }
    expect_error(dir.file("nan.h5"), "/lors row 1: NaN or infinite value");
    {
        auto f = peptkit::core::h5::File::create(dir.file("back.h5"));
        std::vector<double> v(14, 1.0);
        v[0] = 5.0;
        peptkit::core::h5::Dataset::write(f, "/lors", {2, 7}, v);
    }
    expect_error(dir.file("back.h5"), "/lors row 1: time goes backwards");
}

TEST(Locations, CsvAndHdf5RoundTrip) {
    TempDir dir;
    peptkit::core::LocationBlock first, second;
    for (int i = 0; i < 1000; ++i) {
        (i < 400 ? first : second)
            .push_back(i * 0.37, std::sin(i) * 50, std::cos(i) * 50, i * 1e-3, 0.5 + i % 7);
    }
    peptkit::core::LocationBlock locs = first;
    locs.append(second);
    for (const char* name : {"l.csv", "l.h5"}) {
        auto w = peptkit::core::open_location_writer(dir.file(name));
        w->write(first);
        w->write(second);
        w->commit();
        // Read whole, and in chunks of 7.
        auto back = peptkit::core::read_all_locations(dir.file(name));
        auto reader = peptkit::core::open_location_reader(dir.file(name));
        peptkit::core::LocationBlock chunked;
        while (reader->read(chunked, 7) > 0) {
        }
        for (const auto* b : {&back, &chunked}) {
            ASSERT_EQ(b->size(), locs.size()) << name;
            EXPECT_EQ(b->t, locs.t);
            EXPECT_EQ(b->x, locs.x);
            EXPECT_EQ(b->y, locs.y);
            EXPECT_EQ(b->z, locs.z);
            EXPECT_EQ(b->error, locs.error);
        }
    }
    auto f = peptkit::core::h5::File::open(dir.file("l.h5"));
    auto d = peptkit::core::h5::Dataset::open(f, "/locations");
    EXPECT_EQ(d.string_attribute("columns"), "t,x,y,z,error");
    EXPECT_EQ(d.string_attribute("units"), "ms,mm,mm,mm,mm");
    EXPECT_THROW(peptkit::core::open_location_writer(dir.file("l.xyz")),
                 peptkit::core::ParameterError);
}

TEST(Locations, LabelsAndClusterSizesRoundTrip) {
    TempDir dir;
    peptkit::core::LocationBlock locs;
    for (int i = 0; i < 300; ++i) {
        // Large labels and sizes too (a label of 100000 must not come back from "1e+05").
        locs.push_back(i * 0.5, i, -i, 2.0 * i, 0.1 * (i % 5), i == 299 ? 100000 : i % 7 - 1,
                       1000 * i);
    }
    const peptkit::core::LocationColumns both{true, true};
    for (const char* name : {"l.csv", "l.h5"}) {
        auto w = peptkit::core::open_location_writer(dir.file(name), {}, both);
        w->write(locs);
        w->commit();
        auto reader = peptkit::core::open_location_reader(dir.file(name));
        const auto back = peptkit::core::read_all_locations(*reader);
        EXPECT_TRUE(reader->has_labels()) << name;
        ASSERT_EQ(back.size(), locs.size()) << name;
        EXPECT_EQ(back.t, locs.t);
        EXPECT_EQ(back.error, locs.error);
        EXPECT_EQ(back.label, locs.label) << name;
        EXPECT_EQ(back.cluster_size, locs.cluster_size) << name;
    }
    // Written as exact decimals: the last line ends ",100000,299000".
    {
        std::ifstream in(dir.file("l.csv"));
        std::string line, last;
        while (std::getline(in, line)) last = line;
        EXPECT_EQ(last.substr(last.size() - 14), ",100000,299000") << last;
    }
    // Written as exact decimals: the last line ends ",100000,299000".
    {
        std::ifstream in(dir.file("l.csv"));
        std::string line, last;
        while (std::getline(in, line)) last = line;
        EXPECT_EQ(last.substr(last.size() - 14), ",100000,299000") << last;
    }
    auto f = peptkit::core::h5::File::open(dir.file("l.h5"));
    auto d = peptkit::core::h5::Dataset::open(f, "/locations");
    EXPECT_EQ(d.string_attribute("columns"), "t,x,y,z,error,label,cluster_size");
    EXPECT_EQ(d.shape()[1], 7u);
    // Files without the columns read as label 0, and say they have none.
    auto plain = peptkit::core::open_location_reader(dir.write("p.csv", "t,x,y,z\n1,2,3,4\n"));
    const auto p = peptkit::core::read_all_locations(*plain);
    EXPECT_FALSE(plain->has_labels());
    ASSERT_EQ(p.label.size(), 1u);
    EXPECT_EQ(p.label[0], 0);
    // A label must be a whole number from -1 up, named with its line.
    for (const char* bad : {"1.5", "-2", "3e10"}) {
        try {
            peptkit::core::read_all_locations(dir.write(
                "bad.csv", std::string("t,x,y,z,label\n1,2,3,4,0\n2,2,3,4,") + bad + "\n"));
            FAIL() << bad;
        } catch (const peptkit::core::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("bad.csv:3: label must be a whole number"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(Locations, ReaderNamesBadLines) {
    TempDir dir;
    try {
        peptkit::core::read_all_locations(dir.write("bad.csv", "t,x,y,z\n1,2,3,4\n2,2,q,4\n"));
        FAIL();
    } catch (const peptkit::core::InputError& e) {
        EXPECT_STREQ(e.what(), (dir.file("bad.csv") + ":3: column 3: 'q' is not a number").c_str());
    }
    EXPECT_THROW(peptkit::core::read_all_locations(dir.write("nohead.csv", "1,2,3,4\n")),
                 peptkit::core::InputError);
    auto l = peptkit::core::read_all_locations(dir.write("order.csv", "z,y,x,t\n1,2,3,4\n"));
    ASSERT_EQ(l.size(), 1u);
    EXPECT_EQ(l.t[0], 4.0);
    EXPECT_EQ(l.x[0], 3.0);
    EXPECT_EQ(l.z[0], 1.0);
    EXPECT_EQ(l.error[0], 0.0);  // no error column: 0
}

TEST(Hdf5Reader, PiecesAcrossChunksAndInPlaceReadsGiveTheSameLors) {
    TempDir dir;
    const LorBlock orig = random_lors(30000, 5);  // the writer's chunks hold 8192 rows
    write_lors(dir.file("a.h5"), orig, 4);
    for (std::size_t piece : {1u, 999u, 8192u, 8193u, 30000u}) {
        auto reader = peptkit::core::open_lor_reader(dir.file("a.h5"));
        LorBlock got;
        while (reader->read(got, piece) > 0) {
        }
        expect_same(orig, got);
    }
    // read_into: into columns that exist already, as the streaming driver does.
    auto reader = peptkit::core::open_lor_reader(dir.file("a.h5"));
    peptkit::core::LorBuffer buffer(7000);
    LorBlock got;
    for (std::size_t n; (n = reader->read_into(buffer.span(0, 7000))) > 0;) {
        const auto cols = buffer.span(0, n).columns();
        for (std::size_t i = 0; i < n; ++i) {
            got.push_back(cols[0][i], cols[1][i], cols[2][i], cols[3][i], cols[4][i], cols[5][i],
                          cols[6][i]);
        }
    }
    expect_same(orig, got);
}

TEST(Hdf5Reader, ABadRowIsNamedWherePiecesMeet) {
    TempDir dir;
    LorBlock lors = random_lors(20000, 6);
    lors.y2[12345] = std::nan("");
    lors.t[17000] = 0.0;  // after the NaN: that is found first
    write_lors(dir.file("bad.h5"), lors);
    try {
        peptkit::core::read_all_lors(dir.file("bad.h5"));
        ADD_FAILURE() << "no error";
    } catch (const peptkit::core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/lors row 12345: NaN or infinite value"),
                  std::string::npos)
            << e.what();
    }
    lors.y2[12345] = 1.0;
    write_lors(dir.file("back.h5"), lors);
    try {
        peptkit::core::read_all_lors(dir.file("back.h5"));
        ADD_FAILURE() << "no error";
    } catch (const peptkit::core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/lors row 17000: time goes backwards"),
                  std::string::npos)
            << e.what();
    }
}

TEST(Hdf5Reader, AFileBeingWrittenIsReadBackWhateverItsSizeOnTheDisk) {
    // A run reads back its own output, still open for writing, to write a checkpoint: the rows
    // appended are in HDF5's chunk cache, not yet on the disk, so the file is smaller than its
    // datasets declare. That is not a truncated file (which a file opened to be read is
    // checked for). 38 frames of 6,218 particles, as the run that found it.
    peptkit::testing::TempDir dir;
    auto f = peptkit::core::h5::File::create(dir.file("growing.h5"));
    auto d = peptkit::core::h5::Dataset::create_rows<double>(f, "/particles/all/position/value",
                                                             {6218, 3}, 4);
    std::vector<double> frame(6218 * 3);
    for (int k = 0; k < 38; ++k) {
        for (std::size_t i = 0; i < frame.size(); ++i) frame[i] = k + 1e-6 * double(i);
        d.append(frame);
    }
    const auto back = peptkit::core::h5::Dataset::open(f, "/particles/all/position/value");
    const std::vector<double> all = back.read_all<double>();
    ASSERT_EQ(all.size(), 38u * 6218 * 3);
    EXPECT_EQ(all[37 * 6218 * 3 + 5], 37 + 5e-6);
}
