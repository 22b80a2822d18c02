// End to end: a tracer on a circle -> the ADAC Forte model -> LORs -> the Birmingham method ->
// locations, compared with the track. The accuracy stated in docs/scanner-model.md.
#include <gtest/gtest.h>

#include <cmath>

#include "peptkit/forward/simulator.hpp"
#include "peptkit/locate/birmingham.hpp"
#include "peptkit/studies/accuracy.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::locate;
using namespace peptkit::forward;
using namespace peptkit::studies;

// Radius 40 mm, one revolution per second, in the plane through the FOV centre parallel to the
// heads; 10 MBq; pept-locate's defaults (200 LORs per sample, fopt 0.5).
TrackError circle_error(const Physics& physics, std::uint64_t seed) {
    const Scanner forte = Scanner::adac_forte(600.0, physics);
    const double speed = 2.0 * M_PI * 40.0 / 1000.0;  // mm/ms
    const TrackSamples track = circle_track(40.0, speed, 1000.0, 0.1);
    SimulationOptions o;
    o.activity_mbq = 10.0;
    o.seed = seed;
    LorBlock lors;
    TruthBlock truth;
    simulate_track(forte, track, o, lors, truth);
    peptkit::core::LocationBlock locations;
    birmingham_locate_samples(lors.view(), BirminghamOptions{}, locations);
    TrackSamples placed = track;
    o.placement.apply(placed.x.data(), placed.y.data(), placed.z.data(), placed.size(),
                      forte.geometry().fov_centre());
    return track_error(locations, placed);
}

TEST(ForwardEndToEnd, CircleAt10MBqIsLocatedToWithin1Point2MmRms) {
    const TrackError e = circle_error(Physics{}, 1);
    std::printf("circle, 10 MBq, default Forte: %zu locations, RMS %.3f mm, median %.3f mm\n",
                e.compared, e.rms, e.median);
    EXPECT_GT(e.compared, 180u);  // 46.6 k LOR/s without a medium (no object scatter)
    EXPECT_LT(e.rms, 1.2);        // measured 0.98 mm (docs/scanner-model.md)
    for (double b : e.bias) EXPECT_LT(std::abs(b), 0.3);
}

TEST(ForwardEndToEnd, TenfoldBlurIsMuchWorse) {
    Physics blurred;
    blurred.blur.fwhm *= 10.0;
    const TrackError e = circle_error(blurred, 1);
    std::printf("circle, 10 MBq, blur x10: %zu locations, RMS %.3f mm\n", e.compared, e.rms);
    EXPECT_GT(e.rms, 4.0);  // measured 7.2 mm
}

TEST(ForwardEndToEnd, AccuracyStudyGivesTheSameFigure) {
    const Scanner forte = Scanner::adac_forte(600.0);
    AccuracyOptions opt;
    opt.locate = BirminghamOptions{};
    const AccuracyResult r = run_accuracy_case(forte, {10.0, 2.0 * M_PI * 40.0 / 1000.0}, opt);
    EXPECT_GT(r.error.compared, 250u);
    EXPECT_LT(r.error.rms, 1.2);
    EXPECT_GT(r.lor_rate_per_s, 35000.0);  // 39.6 k/s: no medium, no object scatter
    EXPECT_NEAR(r.sample_ms, 200.0 / r.lor_rate_per_s * 1e3, 1e-9);
}

}  // namespace
