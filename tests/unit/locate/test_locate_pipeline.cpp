// The streaming driver: chunked reading gives exactly the locations of the whole block, in
// order, whatever the chunk size and thread count.
#include "peptkit/locate/locate_pipeline.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "memory_streams.hpp"
#include "peptkit/core/error.hpp"
#include "synthetic_lors.hpp"

using peptkit::core::LorBlock;

namespace {

// A reader over a block in memory, handing out at most `max_read` LORs per call.
using peptkit::testing::BlockReader;
using peptkit::testing::MemoryWriter;

LorBlock moving_source(std::size_t samples, std::size_t per_sample) {
    std::mt19937_64 rng(11);
    LorBlock lors;
    for (std::size_t k = 0; k < samples; ++k) {
        double a = 0.05 * static_cast<double>(k);
        peptkit::testing::add_source_lors(lors, {60 * std::cos(a), 60 * std::sin(a), 0.0},
                                          per_sample, 2.0, 0.2, rng,
                                          static_cast<double>(k) * per_sample * 0.02);
    }
    return lors;
}

}  // namespace

TEST(LocateStream, ChunkedEqualsWholeBlockForAnyChunkAndOverlap) {
    LorBlock lors = moving_source(60, 250);
    lors.erase_front(37);  // an odd total
    for (std::size_t overlap : {0u, 100u, 249u}) {
        peptkit::locate::BirminghamOptions opt{.sample_size = 250, .overlap = overlap, .fopt = 0.1};
        peptkit::core::LocationBlock whole;
        peptkit::locate::birmingham_locate_samples(lors.view(), opt, whole);
        ASSERT_EQ(whole.size(), peptkit::locate::birmingham_sample_count(lors.size(), opt));
        for (std::size_t chunk : {0u, 250u, 251u, 777u, 4096u, 1u << 20}) {  // 0: automatic
            for (bool ahead : {false, true}) {
                if (ahead && chunk != 251 && chunk != 4096) continue;  // (a few suffice)
                BlockReader reader(lors, 1000);
                MemoryWriter writer;
                auto sum =
                    peptkit::locate::locate_stream(reader, opt, writer, {}, nullptr, chunk, ahead);
                EXPECT_EQ(sum.lors_read, lors.size());
                EXPECT_EQ(sum.samples, whole.size());
                ASSERT_EQ(writer.all.size(), whole.size())
                    << "chunk " << chunk << " overlap " << overlap;
                for (std::size_t i = 0; i < whole.size(); ++i) {
                    ASSERT_EQ(writer.all.t[i], whole.t[i]);
                    ASSERT_EQ(writer.all.x[i], whole.x[i]);
                    ASSERT_EQ(writer.all.error[i], whole.error[i]);
                }
            }
        }
    }
}

TEST(LocateStream, TracksAMovingSourceInTimeOrder) {
    LorBlock lors = moving_source(80, 250);
    BlockReader reader(lors, 3000);
    MemoryWriter writer;
    peptkit::locate::BirminghamOptions opt{.sample_size = 250, .overlap = 0, .fopt = 0.2};
    peptkit::locate::locate_stream(reader, opt, writer, {}, nullptr, 1000);
    ASSERT_EQ(writer.all.size(), 80u);
    for (std::size_t k = 0; k < 80; ++k) {
        double a = 0.05 * static_cast<double>(k);
        EXPECT_NEAR(writer.all.x[k], 60 * std::cos(a), 2.0);
        EXPECT_NEAR(writer.all.y[k], 60 * std::sin(a), 2.0);
        if (k > 0) {
            EXPECT_GT(writer.all.t[k], writer.all.t[k - 1]);
        }
    }
}

TEST(LocateStream, FewerLorsThanOneSampleGiveNoLocations) {
    LorBlock lors = moving_source(1, 100);
    BlockReader reader(lors, 1000);
    MemoryWriter writer;
    auto sum = peptkit::locate::locate_stream(
        reader, {.sample_size = 250, .overlap = 0, .fopt = 0.5}, writer);
    EXPECT_EQ(sum.lors_read, 100u);
    EXPECT_EQ(sum.samples, 0u);
    EXPECT_TRUE(writer.all.empty());
}

TEST(LocateStream, StopFlagInterruptsBeforeTheNextChunk) {
    LorBlock lors = moving_source(10, 250);
    peptkit::locate::BirminghamOptions opt{.sample_size = 250, .overlap = 0, .fopt = 0.2};
    {
        // Set before the start: nothing is located.
        BlockReader reader(lors, 1000);
        MemoryWriter writer;
        std::atomic<bool> stop{true};
        EXPECT_THROW(peptkit::locate::locate_stream(reader, opt, writer, {}, &stop),
                     peptkit::core::Interrupted);
        EXPECT_TRUE(writer.all.empty());
    }
    // Set after the first chunk of 1000 LORs: its 4 locations are written, then it stops.
    for (bool ahead : {false, true}) {
        BlockReader reader(lors, 1000);
        MemoryWriter writer;
        std::atomic<bool> stop{false};
        EXPECT_THROW(peptkit::locate::locate_stream(
                         reader, opt, writer,
                         [&](const peptkit::locate::LocateProgress&) { stop.store(true); }, &stop,
                         1000, ahead),
                     peptkit::core::Interrupted);
        EXPECT_EQ(writer.all.size(), 4u) << ahead;
    }
}

// A reader that fails on its n-th call, as a file cut off or corrupt mid-way does.
class FailingReader final : public peptkit::core::LorReader {
  public:
    FailingReader(const LorBlock& b, int fail_at) : inner_(b, 500), fail_at_(fail_at) {}
    std::size_t read(LorBlock& out, std::size_t max_lors) override {
        if (++calls_ == fail_at_)
            throw peptkit::core::InputError("lors.csv:1234: column 3: 'x' is not a number");
        return inner_.read(out, max_lors);
    }
    std::uint64_t bytes_done() const override { return inner_.bytes_done(); }
    std::uint64_t bytes_total() const override { return inner_.bytes_total(); }

  private:
    BlockReader inner_;
    int fail_at_;
    int calls_ = 0;
};

// The reader's error reaches the caller as it was thrown, with or without reading ahead (the
// read then runs on another thread), after the locations of the chunks before it; progress is
// reported from the reader's state after each chunk.
TEST(LocateStream, ReaderErrorsReachTheCallerFromTheReadAheadThread) {
    LorBlock lors = moving_source(40, 250);  // 10,000 LORs: 20 reads of 500
    for (bool ahead : {false, true}) {
        FailingReader reader(lors, 9);  // the 9th read: in the third chunk of 2000
        MemoryWriter writer;
        std::vector<peptkit::locate::LocateProgress> seen;
        peptkit::locate::BirminghamOptions opt{.sample_size = 250, .overlap = 0, .fopt = 0.2};
        try {
            peptkit::locate::locate_stream(
                reader, opt, writer,
                [&](const peptkit::locate::LocateProgress& p) { seen.push_back(p); }, nullptr, 2000,
                ahead);
            ADD_FAILURE() << "no error";
        } catch (const peptkit::core::InputError& e) {
            EXPECT_STREQ(e.what(), "lors.csv:1234: column 3: 'x' is not a number");
        }
        // The two chunks read before the failure were located (8 samples each) with their
        // progress; when reading ahead the error surfaces when the third chunk is needed.
        ASSERT_EQ(seen.size(), 2u) << ahead;
        EXPECT_EQ(seen[0].bytes_done, 2000u);
        EXPECT_EQ(seen[1].bytes_done, 4000u);
        EXPECT_EQ(seen[1].lors_read, 4000u);
        EXPECT_EQ(writer.all.size(), 16u);
    }
}
