// Tracer paths in pieces (path_piece.hpp): the splitter's pieces against its whole paths, the
// velocity fit of a piece's own samples against the whole path's, the binning of pieces against
// the whole paths' (bit for bit, any thread count), and run_fields streaming a locations file
// against the same run holding every path whole (bit for bit; a labelled file to rounding).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "error_of.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/location_writer.hpp"
#include "peptkit/core/output_group.hpp"
#include "peptkit/fields/bin_paths.hpp"
#include "peptkit/fields/field_inputs.hpp"
#include "peptkit/fields/fields_run.hpp"
#include "peptkit/fields/path_filters.hpp"
#include "peptkit/fields/path_piece.hpp"
#include "peptkit/fields/velocity_fit.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::fields;
using peptkit::testing::error_of;

// Whether two arrays hold the same bits (NaN included).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// A tracer wandering round a drum, located every ~1 ms (exponential spacings), with gaps of
// 40 ms now and then (one in 10,000) and large errors at random; labelled 0 and 1 alternately
// when `labelled` (two tracers' locations interleaved).
LocationBlock wandering(std::size_t n, unsigned seed, bool labelled = false) {
    std::mt19937 rng(seed);
    std::exponential_distribution<double> step(1.0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    LocationBlock b;
    double t = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        t += u(rng) < 1e-4 ? 40.0 : step(rng);
        const double a = 2.0 * std::numbers::pi * t / 900.0;
        const double r = 30.0 + 10.0 * std::sin(t / 300.0);
        const double e = u(rng) < 0.02 ? 5.0 : 0.5 + 0.5 * u(rng);
        if (labelled) {
            b.push_back(t, r * std::cos(a), r * std::sin(a), 5.0 + 3.0 * std::sin(t / 170.0), e,
                        static_cast<std::int32_t>(i % 2), 30);
        } else {
            b.push_back(t, r * std::cos(a) + 0.2 * u(rng), r * std::sin(a),
                        5.0 + 3.0 * std::sin(t / 170.0), e);
        }
    }
    return b;
}

// Keeps every piece a splitter gives.
class KeepPieces final : public PathSink {
  public:
    explicit KeepPieces(PieceSize size) : size_(size) {}
    PieceSize pieces() const override { return size_; }
    void take(PathPiece&& piece) override { got.push_back(std::move(piece)); }
    std::vector<PathPiece> got;

  private:
    PieceSize size_;
};

// The locations of `all` fed to a splitter in blocks of random sizes.
template <class Out>
void feed(PathSplitter& s, const LocationBlock& all, Out& out, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> size(1, 900);
    for (std::size_t i = 0; i < all.size();) {
        const std::size_t n = std::min(size(rng), all.size() - i);
        LocationBlock part;
        for (std::size_t j = i; j < i + n; ++j) part.push_back(all.at(j));
        s.add(part, out);
        i += n;
    }
    s.finish(out);
}

PathFilterOptions filters() {
    PathFilterOptions f;
    f.max_error = 2.0;
    f.max_gap = 20.0;
    f.min_points = 5;
    return f;
}

TEST(FieldsPathPieces, TheSplittersPiecesAreItsWholePathsCutAtMultiplesOfThePieceLength) {
    const LocationBlock all = wandering(20000, 3);
    std::vector<TracerPath> whole;
    PathSplitter ws(filters(), 1);
    feed(ws, all, whole, 9);
    ASSERT_GE(whole.size(), 2u);
    for (const PieceSize size : {PieceSize{64, 6}, PieceSize{256, 0}, PieceSize{4096, 13}}) {
        KeepPieces sink(size);
        PathSplitter ps(filters(), 1);
        feed(ps, all, sink, 10);
        // Every path's pieces, in order: their own samples tile it, their context is its samples.
        std::size_t path = 0, next = 0;  // the path and the next segment expected
        for (const PathPiece& p : sink.got) {
            if (p.path_start) {
                ASSERT_EQ(next, 0u) << "a path started before the last one ended";
            }
            ASSERT_LT(path, whole.size());
            const TracerPath& w = whole[path];
            EXPECT_EQ(p.first_sample + p.begin, next);
            EXPECT_EQ((p.first_sample + p.begin) % size.segments, 0u);
            EXPECT_EQ(p.path_start, p.first_sample + p.begin == 0);
            EXPECT_EQ(p.path.species, 1u);
            // The context reaches `context` samples to each side where the path goes on.
            EXPECT_EQ(p.begin, std::min(size.context, p.first_sample + p.begin));
            if (!p.path_end) {
                EXPECT_EQ(p.end - p.begin, size.segments);
                EXPECT_EQ(p.path.size(), p.end + 1 + size.context);
            } else {
                EXPECT_EQ(p.path.size(), p.end + 1);
                EXPECT_EQ(p.first_sample + p.end, w.size() - 1);
            }
            for (std::size_t i = 0; i < p.path.size(); ++i) {
                ASSERT_LT(p.first_sample + i, w.size());
                ASSERT_EQ(p.path.t[i], w.t[p.first_sample + i]);
                ASSERT_EQ(p.path.x[i], w.x[p.first_sample + i]);
                ASSERT_EQ(p.path.z[i], w.z[p.first_sample + i]);
            }
            next = p.path_end ? 0 : p.first_sample + p.end;
            if (p.path_end) ++path;
        }
        EXPECT_EQ(path, whole.size());
        EXPECT_EQ(ps.report().kept, ws.report().kept);
        EXPECT_EQ(ps.report().paths, ws.report().paths);
        EXPECT_EQ(ps.report().dropped_short, ws.report().dropped_short);
        EXPECT_GT(sink.got.size(), whole.size());  // some paths were cut
    }
}

// The whole paths and their pieces (PieceSize{segments, context}) of `all`.
std::vector<PathPiece> pieces_of(const LocationBlock& all, PieceSize size,
                                 std::vector<TracerPath>& whole) {
    PathSplitter ws(filters(), 0);
    feed(ws, all, whole, 4);
    KeepPieces sink(size);
    PathSplitter ps(filters(), 0);
    feed(ps, all, sink, 5);
    return std::move(sink.got);
}

TEST(FieldsPathPieces, APiecesOwnVelocitiesAreTheWholePathsBitForBit) {
    std::vector<TracerPath> whole;
    for (const std::size_t window : {3u, 7u, 15u}) {
        whole.clear();
        std::vector<PathPiece> pieces = pieces_of(wandering(12000, 5), {128, window - 1}, whole);
        VelocityFitOptions o;
        o.window = window;
        o.degree = 2;
        const VelocityFitReport want = fit_velocities(whole, o);
        std::vector<FitRange> ranges;
        for (PathPiece& p : pieces) {
            const std::size_t own_end = p.end + 1;
            ranges.push_back({&p.path, p.begin, own_end, p.path_end ? own_end : p.end});
        }
        const VelocityFitReport got = fit_velocities(ranges, o);
        EXPECT_EQ(got.points, want.points) << window;
        EXPECT_EQ(got.degenerate, want.degenerate);
        std::size_t path = 0, compared = 0;
        for (const PathPiece& p : pieces) {
            const TracerPath& w = whole[path];
            for (std::size_t i = p.begin; i <= p.end; ++i, ++compared) {
                ASSERT_EQ(p.path.vx[i], w.vx[p.first_sample + i]) << window << " " << i;
                ASSERT_EQ(p.path.vy[i], w.vy[p.first_sample + i]);
                ASSERT_EQ(p.path.vz[i], w.vz[p.first_sample + i]);
            }
            if (p.path_end) ++path;
        }
        EXPECT_GT(compared, 11000u);
    }
    // A range outside its path is refused.
    TracerPath short_path;
    short_path.t = {0, 1, 2};
    short_path.x = short_path.y = short_path.z = {0, 1, 2};
    const FitRange bad{&short_path, 1, 4, 4};
    EXPECT_THROW(fit_velocities(std::span<const FitRange>(&bad, 1), VelocityFitOptions{}),
                 ParameterError);
}

TEST(FieldsPathPieces, BinningPiecesGivesTheWholePathsSumsBitForBit) {
    std::vector<TracerPath> whole;
    std::vector<PathPiece> pieces = pieces_of(wandering(12000, 8), {256, 6}, whole);
    fit_velocities(whole, VelocityFitOptions{});
    std::vector<FitRange> ranges;
    for (PathPiece& p : pieces) ranges.push_back({&p.path, p.begin, p.end + 1, p.end + 1});
    fit_velocities(ranges, VelocityFitOptions{});
    const Grid g = make_grid(Bounds{{-35, -35, 0}, {35, 35, 10}}, 3.0);
    for (const int threads : {1, 2, 3}) {
        const BinOptions o{threads, 64};
        CellSums want(g, WeightKind::tracer_time, {"tracer"}, {});
        bin_paths(want, whole, o);
        CellSums got(g, WeightKind::tracer_time, {"tracer"}, {});
        PathBinner binner(got, o);
        // One piece a call, then several a call.
        std::size_t path = 0;
        std::vector<PathSegments> batch;
        for (std::size_t k = 0; k < pieces.size(); ++k) {
            const PathPiece& p = pieces[k];
            batch.push_back({&p.path, p.begin, p.end, path, p.first_sample});
            if (p.path_end) ++path;
            if (k < 20 || batch.size() == 7) {
                binner.add(batch);
                batch.clear();
            }
        }
        binner.add(batch);
        const SpeciesSums &a = got.species[0], &b = want.species[0];
        EXPECT_TRUE(same_bits(a.weight, b.weight)) << threads;
        EXPECT_TRUE(same_bits(a.velocity_sum, b.velocity_sum)) << threads;
        EXPECT_TRUE(same_bits(a.speed_sum, b.speed_sum)) << threads;
        EXPECT_EQ(a.samples, b.samples);
        EXPECT_EQ(a.weight_total, b.weight_total) << threads;
        EXPECT_EQ(a.weight_outside, b.weight_outside);
        EXPECT_GT(b.weight_outside, 0.0);  // the wander leaves the grid now and then
    }
    // A bad sample in a later piece is named by its path and its sample in the whole path.
    PathPiece& p = pieces[5];
    p.path.x[p.begin + 3] = std::nan("");
    CellSums sums(g, WeightKind::tracer_time, {"tracer"}, {});
    PathBinner binner(sums, {});
    const PathSegments part{&p.path, p.begin, p.end, 2, p.first_sample};
    EXPECT_EQ(error_of([&] { binner.add(std::span<const PathSegments>(&part, 1)); }),
              "tracer path 2, sample " + std::to_string(p.first_sample + p.begin + 3) +
                  ": a position that is not finite");
    EXPECT_EQ(sums.species[0].weight_total, 0.0);
}

// A locations file of wandering(n, seed, labelled), labelled with its tracers' labels.
void write_wandering(const std::string& file, std::size_t n, unsigned seed, bool labelled = false) {
    auto w = labelled ? open_location_writer(file, {}, LocationColumns{true, true})
                      : open_location_writer(file);
    w->write(wandering(n, seed, labelled));
    w->commit();
}

// run_fields on `file` with pieces of `segments` (0: whole paths), with or without bounds,
// inputs held whole (without bounds) up to `hold` bytes; its progress lines into `said`.
FieldsFile fields_of(const peptkit::testing::TempDir& dir, const std::string& file,
                     std::size_t segments, bool bounds, int threads, bool per_label = false,
                     std::uintmax_t hold = 0, std::vector<std::string>* said = nullptr) {
    FieldsRunOptions o;
    o.inputs = {file};
    o.output = dir.file("fields.h5");
    o.cell = 2.5;
    if (bounds) o.bounds = Bounds{{-40, -40, 0}, {40, 40, 10}};
    o.tracer.filter = filters();
    o.tracer.fit.window = 9;
    o.tracer.fit.degree = 3;
    o.tracer.species_per_label = per_label;
    o.threads = threads;
    o.stream_segments = segments;
    o.hold_bytes = hold;
    OutputGroup outputs;  // never committed
    return run_fields(o, outputs,
                      [&](const std::string& line) {
                          if (said) said->push_back(line);
                      })
        .result;
}

void expect_same(const FieldSet& a, const FieldSet& b, double tolerance, const std::string& what) {
    EXPECT_EQ(a.grid, b.grid) << what;
    EXPECT_EQ(a.species_names, b.species_names) << what;
    if (tolerance == 0.0) {
        EXPECT_TRUE(same_bits(a.occupancy, b.occupancy)) << what;
        EXPECT_TRUE(same_bits(a.velocity, b.velocity)) << what;
        EXPECT_TRUE(same_bits(a.speed, b.speed)) << what;
        EXPECT_TRUE(same_bits(a.phi_small, b.phi_small)) << what;
        EXPECT_EQ(a.outside_fraction, b.outside_fraction) << what;
        return;
    }
    auto near = [&](const std::vector<double>& x, const std::vector<double>& y) {
        ASSERT_EQ(x.size(), y.size()) << what;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (std::isnan(x[i]) || std::isnan(y[i])) {
                ASSERT_EQ(std::isnan(x[i]), std::isnan(y[i])) << what << " " << i;
            } else {
                ASSERT_NEAR(x[i], y[i], tolerance * (1.0 + std::abs(y[i]))) << what << " " << i;
            }
        }
    };
    near(a.occupancy, b.occupancy);
    near(a.velocity, b.velocity);
    near(a.phi_small, b.phi_small);
}

TEST(FieldsPathPieces, RunFieldsStreamingALocationsFileGivesTheWholePathsFields) {
    peptkit::testing::TempDir dir;
    const std::string plain = dir.file("plain.h5"), labelled = dir.file("labelled.csv");
    {
        write_wandering(plain, 24000, 11);
        write_wandering(labelled, 24000, 12, true);
    }
    for (const bool bounds : {false, true}) {
        const FieldsFile want = fields_of(dir, plain, 0, bounds, 1);
        EXPECT_GT(want.fields.outside_fraction, bounds ? 0.0 : -1.0);
        for (const int threads : {1, 2}) {
            const FieldsFile got = fields_of(dir, plain, 4096, bounds, threads);
            const std::string what = std::string(bounds ? "bounds, " : "extent, ") +
                                     std::to_string(threads) + " threads";
            expect_same(got.fields, want.fields, 0.0, what);
            expect_same(got.projections.at("xy"), want.projections.at("xy"), 0.0, what);
        }
    }
    // A labelled file, a species per label: each species' pieces come in its paths' order, so
    // bit for bit, the species named as their labels appear.
    const FieldsFile each = fields_of(dir, labelled, 0, false, 2, true);
    EXPECT_EQ(each.fields.species_names, (std::vector<std::string>{"label 0", "label 1"}));
    expect_same(fields_of(dir, labelled, 4096, false, 2, true).fields, each.fields, 0.0, "each");
    // Both tracers one species: their pieces interleave, so one species' sums are added in
    // another order than path by path: the same to rounding.
    const FieldsFile one = fields_of(dir, labelled, 0, false, 2);
    EXPECT_EQ(one.fields.species_names, (std::vector<std::string>{"tracer"}));
    expect_same(fields_of(dir, labelled, 4096, false, 2).fields, one.fields, 1e-12, "one");
}

TEST(FieldsPathPieces, InputsUnderTheHoldSizeAreReadOnceAndHeldWhole) {
    peptkit::testing::TempDir dir;
    const std::string file = dir.file("plain.h5");
    write_wandering(file, 12000, 11);
    const auto bytes = std::filesystem::file_size(file);
    auto read_for_extent = [](const std::vector<std::string>& said) {
        return std::count_if(said.begin(), said.end(), [](const std::string& s) {
            return s.find("for the grid's extent") != std::string::npos;
        });
    };
    std::vector<std::string> streamed, held, bounded;
    const FieldsFile want = fields_of(dir, file, 4096, false, 2, false, bytes - 1, &streamed);
    EXPECT_EQ(read_for_extent(streamed), 1);  // one byte too many: read twice
    const FieldsFile got = fields_of(dir, file, 4096, false, 2, false, bytes, &held);
    EXPECT_EQ(read_for_extent(held), 0);  // at the limit: read once, held whole
    expect_same(got.fields, want.fields, 0.0, "held");
    expect_same(got.projections.at("xy"), want.projections.at("xy"), 0.0, "held");
    // With bounds the grid needs no first pass: streamed whatever the size.
    fields_of(dir, file, 4096, true, 2, false, bytes, &bounded);
    EXPECT_EQ(read_for_extent(bounded), 0);
    EXPECT_TRUE(std::any_of(bounded.begin(), bounded.end(), [](const std::string& s) {
        return s.find("as the inputs are read") != std::string::npos;
    }));
}

TEST(FieldsPathPieces, PieceSizesThatWouldChangeTheResultAreRefused) {
    peptkit::testing::TempDir dir;
    const std::string file = dir.file("few.csv");
    write_wandering(file, 500, 2);
    EXPECT_EQ(error_of([&] { fields_of(dir, file, 1000, true, 1); }),
              "stream segments: 1000 is not a multiple of 4096");
    // Pieces whose context is shorter than the velocity window less one.
    KeepPieces narrow({4096, 3});
    std::vector<std::string> names;
    EXPECT_NE(error_of([&] {
                  stream_tracer_paths(file, std::nullopt, names, {}, narrow);
              }).find("a context of at least the velocity window less one (6 samples), got 3"),
              std::string::npos);
}

}  // namespace
