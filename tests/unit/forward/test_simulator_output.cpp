// Output of the scanner model: LOR files pept-locate reads, the truth beside them, atomic
// writing and streaming.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/lor_reader.hpp"
#include "peptkit/core/provenance.hpp"
#include "peptkit/forward/simulator.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::forward;

TrackSamples circle(double duration_ms, double step = 1.0) {
    TrackSamples s;
    for (double t = 0.0; t <= duration_ms; t += step) {
        const double ph = 2 * M_PI * t / 1000.0;
        s.push_back(t, 40.0 * std::cos(ph), 40.0 * std::sin(ph), 0.0);
    }
    return s;
}

const Scanner& forte() {
    static const Scanner s = Scanner::adac_forte(600.0, Physics{});
    return s;
}

// Simulates the 300 ms circle with the default options into `out` (format by its name).
auto simulate_circle_to(const std::string& out, const std::string& provenance) {
    auto reader = make_memory_track_reader(circle(300.0), "circle");
    auto w = open_forward_writer(out, provenance);
    const auto sum = simulate_stream(forte(), *reader, SimulationOptions{}, *w);
    w->commit();
    return sum;
}

TEST(ForwardIo, CsvLorsAndTruthReadBack) {
    peptkit::testing::TempDir dir;
    const std::string out = dir.file("syn.csv");
    const auto sum = simulate_circle_to(out, "line one\nline two");
    EXPECT_EQ(dir.entries(),
              (std::vector<std::string>{"syn.csv", "syn.provenance.txt", "syn.truth.csv"}));

    // The LORs, through pept-locate's own reader.
    LorBlock lors = read_all_lors(out);
    ASSERT_EQ(lors.size(), sum.lors);
    LorBlock mem;
    TruthBlock truth;
    simulate_track(forte(), circle(300.0), SimulationOptions{}, mem, truth);
    EXPECT_EQ(lors.t, mem.t);  // shortest round-trip text: exactly the same numbers
    EXPECT_EQ(lors.y2, mem.y2);

    // The provenance beside them, with the truth's codes.
    std::ifstream prov(peptkit::core::provenance_path_for(out));
    std::string line, all;
    while (std::getline(prov, line)) all += line + "\n";
    EXPECT_EQ(all.rfind("line one\nline two\ntruth kind: 0 true, 1 scattered, 2 random", 0), 0u)
        << all;

    // The truth file: a header, then one row per LOR (a plain table, no comment lines).
    std::ifstream in(truth_path_for(out));
    std::getline(in, line);
    EXPECT_EQ(line,
              "t,kind,tracer,annihilation_x,annihilation_y,annihilation_z,tracer_x,tracer_y,"
              "tracer_z");
    std::size_t rows = 0, randoms = 0;
    while (std::getline(in, line)) {
        ASSERT_FALSE(line.empty() || line[0] == '#') << line;
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> cells;
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        ASSERT_EQ(cells.size(), 9u) << line;
        EXPECT_EQ(std::stod(cells[0]), lors.t[rows]);
        const int kind = std::stoi(cells[1]);
        EXPECT_EQ(kind, truth.kind[rows]);
        if (kind == 2) {
            ++randoms;
            EXPECT_EQ(cells[2], "-1");
            EXPECT_EQ(cells[3], "nan");
        } else {
            EXPECT_EQ(std::stod(cells[6]), truth.px[rows]);
        }
        ++rows;
    }
    EXPECT_EQ(rows, lors.size());
    EXPECT_EQ(randoms, sum.by_kind[2]);
}

TEST(ForwardIo, Hdf5LorsWithTruthInTheSameFile) {
    peptkit::testing::TempDir dir;
    const std::string out = dir.file("syn.h5");
    const auto sum = simulate_circle_to(out, "provenance text");
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"syn.h5"}));
    LorBlock lors = read_all_lors(out);  // /lors, as pept-locate reads it
    ASSERT_EQ(lors.size(), sum.lors);

    auto f = h5::File::open(out);
    auto l = h5::Dataset::open(f, "/lors");
    EXPECT_EQ(l.string_attribute("columns"), "t,x1,y1,z1,x2,y2,z2");
    EXPECT_EQ(l.string_attribute("units"), "ms,mm,mm,mm,mm,mm,mm");
    const hsize_t n = sum.lors;
    EXPECT_EQ(h5::Dataset::open(f, "/truth/kind").shape(), (std::vector<hsize_t>{n}));
    EXPECT_EQ(h5::Dataset::open(f, "/truth/tracer").shape(), (std::vector<hsize_t>{n}));
    EXPECT_EQ(h5::Dataset::open(f, "/truth/annihilation").shape(), (std::vector<hsize_t>{n, 3}));
    auto pos = h5::Dataset::open(f, "/truth/tracer_position");
    EXPECT_EQ(pos.shape(), (std::vector<hsize_t>{n, 3}));
    EXPECT_EQ(pos.string_attribute("units"), "mm,mm,mm");
    EXPECT_EQ(f.open_group("/truth").string_attribute("provenance"), "provenance text");
    // The kinds as written.
    const auto kind = h5::Dataset::open(f, "/truth/kind").read_all<std::int8_t>();
    std::uint64_t counts[3] = {0, 0, 0};
    for (auto k : kind) ++counts[k];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(counts[k], sum.by_kind[k]);
}

TEST(ForwardIo, NothingIsLeftWithoutCommit) {
    peptkit::testing::TempDir dir;
    for (const char* name : {"a.csv", "b.h5"}) {
        SimulationOptions o;
        auto reader = make_memory_track_reader(circle(100.0), "circle");
        auto w = open_forward_writer(dir.file(name), "");
        simulate_stream(forte(), *reader, o, *w);
        // No commit: the writer goes out of scope.
    }
    EXPECT_TRUE(dir.entries().empty());
    EXPECT_THROW(open_forward_writer(dir.file("x.da01"), ""), ParameterError);
    EXPECT_THROW(open_forward_writer(dir.file("x.bin"), ""), ParameterError);
    EXPECT_EQ(truth_path_for("/a/b/run.csv"), "/a/b/run.truth.csv");
    EXPECT_EQ(truth_path_for("run.txt"), "run.truth.csv");
}

// A reader that reports how much of the track has been handed out.
class CountingReader final : public TrackReader {
  public:
    explicit CountingReader(TrackSamples s) : inner_(make_memory_track_reader(std::move(s), "t")) {}
    std::size_t tracers() const override { return 1; }
    std::size_t read(TrackSamples& out, std::size_t max) override {
        const std::size_t n = inner_->read(out, max);
        handed_ += n;
        return n;
    }
    std::uint64_t done() const override { return handed_; }
    std::uint64_t total() const override { return inner_->total(); }
    const std::string& name() const override { return inner_->name(); }
    std::uint64_t handed_ = 0;

  private:
    std::unique_ptr<TrackReader> inner_;
};

class FirstWriteSpy final : public ForwardWriter {
  public:
    explicit FirstWriteSpy(const CountingReader& r) : r_(r) {}
    void write(const LorView& l, const TruthBlock& t) override {
        if (writes_++ == 0) handed_at_first_write = r_.handed_;
        lors += l.size;
        EXPECT_EQ(t.size(), l.size);
    }
    void commit() override {}
    std::uint64_t handed_at_first_write = 0, lors = 0;

  private:
    const CountingReader& r_;
    int writes_ = 0;
};

TEST(ForwardIo, LongTracksAreStreamed) {
    // 60 s of track sampled every 0.1 ms (600,001 samples), read 4096 at a time: the first LORs
    // are written long before the track has been read, so memory does not grow with it.
    SimulationOptions o;
    o.read_samples = 4096;
    o.batch_chunks = 16;     // 160 ms per batch, whatever the number of threads
    o.duration_ms = 3000.0;  // keep the test short: only the first 3 s are simulated
    CountingReader reader(circle(60000.0, 0.1));
    FirstWriteSpy spy(reader);
    const auto sum = simulate_stream(forte(), reader, o, spy);
    EXPECT_GT(spy.lors, 100000u);
    EXPECT_EQ(spy.lors, sum.lors);
    EXPECT_LT(spy.handed_at_first_write, 20000u);
    EXPECT_LT(reader.handed_, 60000u);  // it stopped reading after the 3 s it needed
}

}  // namespace
