// One H5MD time series (h5md_series.hpp) through an HDF5 file: records appended in SI come back
// from the file as value (T, row shape...) scaled into the file's unit with its `unit`
// attribute, time (T) in ms and step (T), row by row as written; records_so_far() gives the
// stored records and append_stored() carries them into another file unchanged, past a chunk's
// end; a record of the wrong size or stored records of another shape are refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/sim/h5md_series.hpp"
#include "temp_dir.hpp"

using peptkit::core::h5::Dataset;
using peptkit::core::h5::File;
using peptkit::sim::H5mdSeries;

namespace {

// Record k of two particles' positions (m): particle p at (k + p, -k, 0.001 p).
std::vector<double> record(int k) {
    std::vector<double> v;
    for (int p = 0; p < 2; ++p) v.insert(v.end(), {k + p + 0.25, -1.0 * k, 0.001 * p});
    return v;
}

constexpr int records = 11;  // more than one chunk of 4

}  // namespace

TEST(H5mdSeries, RecordsRoundTripThroughTheFileInItsUnits) {
    peptkit::testing::TempDir dir;
    const std::string path = dir.file("series.h5");
    {
        File f = File::create(path);
        f.create_group("/observables");
        H5mdSeries s(f, "/observables/position", {2, 3}, "mm", 1e3, 4);
        EXPECT_EQ(s.row_size(), 6u);
        for (int k = 0; k < records; ++k) s.append(100 * k, 2.5e-3 * k, record(k));
        EXPECT_EQ(s.records(), static_cast<hsize_t>(records));
        s.close();
        f.close();
    }
    const File f = File::open(path);
    const Dataset value = Dataset::open(f, "/observables/position/value");
    EXPECT_EQ(value.shape(), (std::vector<hsize_t>{records, 2, 3}));
    EXPECT_EQ(value.string_attribute("unit"), "mm");
    const std::vector<double> values = value.read_all<double>();
    ASSERT_EQ(values.size(), static_cast<std::size_t>(records * 6));
    for (int k = 0; k < records; ++k) {
        const std::vector<double> r = record(k);
        for (std::size_t i = 0; i < 6; ++i) {
            EXPECT_DOUBLE_EQ(values[static_cast<std::size_t>(k) * 6 + i], 1e3 * r[i]) << k << i;
        }
    }
    const Dataset time = Dataset::open(f, "/observables/position/time");
    EXPECT_EQ(time.string_attribute("unit"), "ms");
    const std::vector<double> t = time.read_all<double>();
    const std::vector<std::int64_t> steps =
        Dataset::open(f, "/observables/position/step").read_all<std::int64_t>();
    ASSERT_EQ(t.size(), static_cast<std::size_t>(records));
    ASSERT_EQ(steps.size(), static_cast<std::size_t>(records));
    for (int k = 0; k < records; ++k) {
        EXPECT_DOUBLE_EQ(t[static_cast<std::size_t>(k)], 2.5 * k);
        EXPECT_EQ(steps[static_cast<std::size_t>(k)], 100 * k);
    }
}

TEST(H5mdSeries, StoredRecordsCarryIntoAnotherFileUnchanged) {
    peptkit::testing::TempDir dir;
    H5mdSeries::Records stored;
    {
        File f = File::create(dir.file("first.h5"));
        f.create_group("/obs");
        H5mdSeries s(f, "/obs/energy", {}, "J", 1.0, 4);
        for (int k = 0; k < 6; ++k) s.append(k, 1e-3 * k, std::vector<double>{0.5 * k});
        stored = s.records_so_far();
        s.close();
        f.close();
    }
    ASSERT_EQ(stored.steps.size(), 6u);
    EXPECT_EQ(stored.values[5], 2.5);
    EXPECT_DOUBLE_EQ(stored.times_ms[5], 5.0);
    const std::string second = dir.file("second.h5");
    {
        File f = File::create(second);
        f.create_group("/obs");
        H5mdSeries s(f, "/obs/energy", {}, "J", 1.0, 4);
        s.append_stored(stored);
        s.append(6, 6e-3, std::vector<double>{3.0});
        EXPECT_EQ(s.records(), 7u);
        s.close();
        f.close();
    }
    const File f = File::open(second);
    EXPECT_EQ(Dataset::open(f, "/obs/energy/value").read_all<double>(),
              (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0}));
    EXPECT_EQ(Dataset::open(f, "/obs/energy/step").read_all<std::int64_t>(),
              (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6}));
}

TEST(H5mdSeries, RecordsOfTheWrongSizeAreRefused) {
    peptkit::testing::TempDir dir;
    File f = File::create(dir.file("bad.h5"));
    f.create_group("/obs");
    H5mdSeries s(f, "/obs/position", {3}, "mm", 1e3);
    EXPECT_THROW(s.append(0, 0.0, std::vector<double>{1.0, 2.0}), peptkit::core::ParameterError);
    H5mdSeries::Records other;
    other.values = {1.0, 2.0};  // not a whole record of 3
    other.times_ms = {0.0};
    other.steps = {0};
    EXPECT_THROW(s.append_stored(other), peptkit::core::ParameterError);
    EXPECT_EQ(s.records(), 0u);
    s.close();
    f.close();
}
