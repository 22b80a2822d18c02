// The driver of stages over samples (sample_driver.hpp) against a plain serial loop written here:
// the Birmingham method, PEPT-ML's first pass and its second pass give, at 1, 2, 3 and 4 threads,
// bit for bit the locations and the skipped samples of one workspace run over the samples in
// turn; the streamed PEPT-ML pipeline (its second pass a chunk at a time) gives those of the two
// passes run over the whole recording at once.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "memory_streams.hpp"
#include "peptkit/locate/birmingham.hpp"
#include "peptkit/locate/pept_ml.hpp"
#include "peptkit/locate/pept_ml_pipeline.hpp"
#include "peptkit/locate/sample_driver.hpp"
#include "peptkit/locate/sample_stage.hpp"
#include "synthetic_tracers.hpp"

using peptkit::core::LocationBlock;
using peptkit::core::LorBlock;
using peptkit::locate::SampleSplit;

namespace {

// What a stage gives over its samples, in turn, with one workspace: sample after sample while
// a whole one fits (the driver's count is not used).
template <class S>
LocationBlock serial(const S& stage, const typename S::Input& input, std::size_t& skipped) {
    typename S::Workspace workspace;
    const SampleSplit split = stage.split();
    LocationBlock out;
    skipped = 0;
    for (std::size_t begin = 0; begin + split.size <= input.size; begin += split.step) {
        typename S::Output found;
        stage.run(workspace, input.sub(begin, split.size), found);
        if (stage.append(found, out) == 0) ++skipped;
    }
    return out;
}

void expect_same(const LocationBlock& a, const LocationBlock& b, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    EXPECT_EQ(a.t, b.t) << what;
    EXPECT_EQ(a.x, b.x) << what;
    EXPECT_EQ(a.y, b.y) << what;
    EXPECT_EQ(a.z, b.z) << what;
    EXPECT_EQ(a.error, b.error) << what;
    EXPECT_EQ(a.label, b.label) << what;
    EXPECT_EQ(a.cluster_size, b.cluster_size) << what;
}

// Runs `stage` with the driver at 1 to 4 threads and checks it against the serial loop; returns
// the serial loop's locations.
template <class S>
LocationBlock expect_driver_equals_serial(const S& stage, const typename S::Input& input,
                                          std::size_t expected_samples) {
    std::size_t skipped = 0;
    const LocationBlock want = serial(stage, input, skipped);
    EXPECT_EQ(want.size() + skipped, expected_samples)
        << "the serial loop's samples (each gives at most one location here)";
    const int threads_before = omp_get_max_threads();
    for (int threads : {1, 2, 3, 4}) {
        omp_set_num_threads(threads);
        LocationBlock got;
        got.push_back(-1.0, 0, 0, 0, 0);  // the driver appends
        const std::size_t got_skipped = peptkit::locate::run_samples(stage, input, got);
        omp_set_num_threads(threads_before);
        EXPECT_EQ(got.t[0], -1.0);
        LocationBlock appended;
        for (std::size_t i = 1; i < got.size(); ++i) appended.push_back(got.at(i));
        EXPECT_EQ(got_skipped, skipped) << threads << " threads";
        expect_same(appended, want, std::to_string(threads) + " threads");
    }
    return want;
}

// One tracer at (300, 250, 356) and, from LOR 1500 to 2099, LORs all parallel (no point).
LorBlock lors_with_a_parallel_stretch() {
    const std::vector<peptkit::testing::TracerMotion> tr{peptkit::testing::still({300, 250, 356})};
    auto rec = peptkit::testing::record_tracers(tr, 4000, 0.02, 1.0, 0.2, 11);
    LorBlock lors;
    for (std::size_t i = 0; i < rec.lors.size(); ++i) {
        if (i >= 1500 && i < 2100) {
            const double s = static_cast<double>(i % 7);
            lors.push_back(rec.lors.t[i], 100 + s, 200, 0, 100 + s, 200, 712);
        } else {
            lors.push_back(rec.lors.row(i));
        }
    }
    return lors;
}

}  // namespace

// The library's stages are stages, and the two over LORs are what locate_stream takes.
static_assert(peptkit::locate::SampleStage<peptkit::locate::BirminghamStage>);
static_assert(peptkit::locate::SampleStage<peptkit::locate::PeptMlFirstPass>);
static_assert(peptkit::locate::SampleStage<peptkit::locate::PeptMlSecondPass>);
static_assert(!peptkit::locate::SampleStage<int>);

TEST(SampleDriver, CountsTheCompleteSamples) {
    EXPECT_EQ(peptkit::locate::sample_count(0, {100, 60}), 0u);
    EXPECT_EQ(peptkit::locate::sample_count(99, {100, 60}), 0u);
    EXPECT_EQ(peptkit::locate::sample_count(100, {100, 60}), 1u);
    EXPECT_EQ(peptkit::locate::sample_count(159, {100, 60}), 1u);
    EXPECT_EQ(peptkit::locate::sample_count(160, {100, 60}), 2u);
    EXPECT_EQ(peptkit::locate::sample_count(1000, {100, 60}), 16u);  // the last starts at 900
    EXPECT_EQ(peptkit::locate::sample_count(1000, {100, 100}), 10u);
    EXPECT_EQ(peptkit::locate::sample_count(5, {2, 1}), 4u);
}

TEST(SampleDriver, BirminghamEqualsASerialLoopAtAnyThreadCount) {
    const LorBlock lors = lors_with_a_parallel_stretch();
    for (const peptkit::locate::BirminghamOptions opt :
         {peptkit::locate::BirminghamOptions{.sample_size = 200, .overlap = 0, .fopt = 0.5},
          peptkit::locate::BirminghamOptions{.sample_size = 150, .overlap = 90, .fopt = 0.3},
          peptkit::locate::BirminghamOptions{.sample_size = 7, .overlap = 3, .fopt = 0.6}}) {
        const peptkit::locate::BirminghamStage stage{opt};
        const std::size_t count = peptkit::locate::sample_count(lors.size(), stage.split());
        const LocationBlock want = expect_driver_equals_serial(stage, lors.view(), count);
        // The samples inside the parallel stretch have no point and are skipped.
        EXPECT_LT(want.size(), count) << opt.sample_size;
        EXPECT_GT(want.size(), count / 2) << opt.sample_size;
        // birmingham_locate_samples is the driver over the stage.
        LocationBlock through;
        const std::size_t skipped =
            peptkit::locate::birmingham_locate_samples(lors.view(), opt, through);
        EXPECT_EQ(skipped, count - want.size());
        expect_same(through, want, "birmingham_locate_samples");
    }
}

TEST(HeavySampleDriver, PeptMlPassesEqualASerialLoopAtAnyThreadCount) {
    const std::vector<peptkit::testing::TracerMotion> tr{
        peptkit::testing::still({280, 250, 356}),
        peptkit::testing::moving({320, 250, 356}, {0, 0.02, 0})};
    const auto rec = peptkit::testing::record_tracers(tr, 5000, 0.02, 1.0, 0.2, 12);
    const int threads_before = omp_get_max_threads();
    peptkit::locate::PeptMlOptions options;
    options.max_tracers = 2;
    options.second.window = 20;  // windows 3 first-pass locations apart
    options.second.overlap = 17;
    const peptkit::locate::PeptMlOptions o = options.resolved();
    // The first pass: up to two locations a sample, so only the skipped samples are counted.
    const peptkit::locate::PeptMlFirstPass first_stage{&o};
    std::size_t first_skipped = 0;
    const LocationBlock first = serial(first_stage, rec.lors.view(), first_skipped);
    ASSERT_GT(first.size(), 40u);
    for (int threads : {1, 2, 3, 4}) {
        omp_set_num_threads(threads);
        LocationBlock got;
        EXPECT_EQ(peptkit::locate::run_samples(first_stage, rec.lors.view(), got), first_skipped);
        expect_same(got, first, "first pass, " + std::to_string(threads) + " threads");
    }
    // The second pass over windows of the first pass's locations.
    const peptkit::locate::PeptMlSecondPass second_stage{&o};
    std::size_t second_skipped = 0;
    const auto window = peptkit::locate::LocationWindow::of(first);
    const LocationBlock second = serial(second_stage, window, second_skipped);
    ASSERT_GT(second.size(), 30u);
    for (int threads : {1, 2, 3, 4}) {
        omp_set_num_threads(threads);
        LocationBlock got;
        EXPECT_EQ(peptkit::locate::run_samples(second_stage, window, got), second_skipped);
        expect_same(got, second, "second pass, " + std::to_string(threads) + " threads");
        expect_same(peptkit::locate::pept_ml_second_pass(first, o), second, "pept_ml_second_pass");
    }
    // The stream (the second pass a chunk of first-pass locations at a time) gives the two
    // passes over the whole recording, separated into tracks.
    LocationBlock tracks = second;
    peptkit::locate::separate_tracks(tracks, o);
    const std::size_t chunks[] = {400, 1234, std::size_t{1} << 20, 777};
    for (int threads : {1, 2, 3, 4}) {
        omp_set_num_threads(threads);
        const std::size_t chunk = chunks[threads - 1];
        peptkit::testing::BlockReader reader(rec.lors, 5000);
        peptkit::testing::MemoryWriter w;
        const auto sum =
            peptkit::locate::pept_ml_stream(reader, options, w, {}, {}, nullptr, chunk);
        const std::string what =
            "stream, chunk " + std::to_string(chunk) + ", " + std::to_string(threads) + " threads";
        EXPECT_EQ(sum.first_pass, first.size()) << what;
        EXPECT_EQ(sum.second_pass, second.size()) << what;
        EXPECT_EQ(sum.samples_empty, first_skipped) << what;
        expect_same(w.all, tracks, what);
    }
    omp_set_num_threads(threads_before);
}
