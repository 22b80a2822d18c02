// Several track files as one multi-tracer track (combined_track_reader.hpp): the union of the
// sample times, linear interpolation (exact on linear tracks), the common span, tracer order,
// reading in pieces, and the errors.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "error_of.hpp"
#include "peptkit/core/combined_track_reader.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/core/hdf5/dataset.hpp"
#include "peptkit/core/hdf5/file.hpp"
#include "peptkit/core/track_reader.hpp"
#include "temp_dir.hpp"

namespace {

using namespace peptkit::core;

using peptkit::testing::error_of;

// A one-tracer track (x, y, z) = f(t) at the times given.
TrackSamples sampled(const std::vector<double>& times,
                     const std::function<std::array<double, 3>(double)>& f) {
    TrackSamples s;
    for (double t : times) {
        const auto p = f(t);
        s.push_back(t, p[0], p[1], p[2]);
    }
    return s;
}

std::vector<double> range(double first, double step, std::size_t n) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = first + step * static_cast<double>(i);
    return v;
}

// A reader handing out at most `most` samples per call, to cross the combined reader's block
// boundaries at every sample.
class TrickleReader final : public TrackReader {
  public:
    TrickleReader(std::unique_ptr<TrackReader> r, std::size_t most)
        : r_(std::move(r)), most_(most) {}
    std::size_t tracers() const override { return r_->tracers(); }
    std::size_t read(TrackSamples& out, std::size_t max_samples) override {
        return r_->read(out, std::min(max_samples, most_));
    }
    std::uint64_t done() const override { return r_->done(); }
    std::uint64_t total() const override { return r_->total(); }
    const std::string& name() const override { return r_->name(); }

  private:
    std::unique_ptr<TrackReader> r_;
    std::size_t most_;
};

std::unique_ptr<CombinedTrackReader> combine(std::vector<TrackSamples> tracks,
                                             std::size_t trickle = 0) {
    std::vector<std::unique_ptr<TrackReader>> parts;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
        std::string name = "t";  // t0.csv, t1.csv, ...
        name += std::to_string(i);
        name += ".csv";
        auto r = make_memory_track_reader(std::move(tracks[i]), name);
        if (trickle > 0) r = std::make_unique<TrickleReader>(std::move(r), trickle);
        parts.push_back(std::move(r));
    }
    return std::make_unique<CombinedTrackReader>(std::move(parts));
}

TrackSamples read_in(TrackReader& r, std::size_t piece) {
    TrackSamples s;
    s.tracers = r.tracers();
    while (r.read(s, piece) > 0) {
    }
    return s;
}

TEST(CombinedTrackReader, TheSameTimesPassUnchangedInFileOrder) {
    const auto times = range(0.0, 0.1, 50);
    TrackSamples a = sampled(times, [](double t) {
        return std::array<double, 3>{std::cos(t), std::sin(t), 0.3};
    });
    // A two-tracer part (as an H5MD file gives).
    TrackSamples b;
    b.tracers = 2;
    for (double t : times) {
        b.t.push_back(t);
        for (int k = 0; k < 2; ++k) {
            b.x.push_back(10.0 * k + std::exp(-t));
            b.y.push_back(-t * t);
            b.z.push_back(std::sqrt(t) + k);
        }
    }
    auto r = combine({a, b});
    ASSERT_EQ(r->tracers(), 3u);
    EXPECT_EQ(r->parts(), 2u);
    EXPECT_EQ(r->first_tracer(0), 0u);
    EXPECT_EQ(r->first_tracer(1), 1u);
    EXPECT_EQ(r->name(), "t0.csv + t1.csv");
    const TrackSamples s = read_all_track(*r);
    ASSERT_EQ(s.size(), times.size());
    EXPECT_EQ(s.t, times);
    for (std::size_t i = 0; i < times.size(); ++i) {
        EXPECT_EQ(s.x[3 * i], a.x[i]);
        EXPECT_EQ(s.y[3 * i], a.y[i]);
        for (std::size_t k = 0; k < 2; ++k) {
            EXPECT_EQ(s.x[3 * i + 1 + k], b.x[2 * i + k]);
            EXPECT_EQ(s.y[3 * i + 1 + k], b.y[2 * i + k]);
            EXPECT_EQ(s.z[3 * i + 1 + k], b.z[2 * i + k]);
        }
    }
    EXPECT_FALSE(r->trimmed());
    EXPECT_EQ(r->begin_ms(), 0.0);
    EXPECT_EQ(r->end_ms(), times.back());
    EXPECT_EQ(r->done(), 100u);  // 50 rows of each part
    EXPECT_EQ(r->total(), 100u);
}

// Linear tracks sampled at different times: every combined sample lies exactly on the lines
// (times and slopes chosen so that the interpolation is exact in floating point).
TEST(CombinedTrackReader, InterpolationIsExactOnLinearTracks) {
    auto line_a = [](double t) { return std::array<double, 3>{2.0 * t + 1.0, -t, 0.5 * t}; };
    auto line_b = [](double t) { return std::array<double, 3>{3.0 * t, 4.0 - t, 8.0}; };
    const auto ta = range(0.0, 1.0, 11);  // 0..10
    const auto tb = range(0.5, 2.0, 5);   // 0.5..8.5
    for (std::size_t trickle : {0u, 1u, 2u}) {
        for (std::size_t piece : {1u, 3u, 1000u}) {
            auto r = combine({sampled(ta, line_a), sampled(tb, line_b)}, trickle);
            const TrackSamples s = read_in(*r, piece);
            // The union of the times within the common span [0.5, 8.5].
            std::set<double> u;
            for (double t : ta) {
                if (t >= 0.5 && t <= 8.5) u.insert(t);
            }
            u.insert(tb.begin(), tb.end());
            ASSERT_EQ(s.t, std::vector<double>(u.begin(), u.end()))
                << "trickle " << trickle << ", piece " << piece;
            for (std::size_t i = 0; i < s.size(); ++i) {
                const auto pa = line_a(s.t[i]);
                const auto pb = line_b(s.t[i]);
                EXPECT_EQ(s.x[2 * i], pa[0]) << s.t[i];
                EXPECT_EQ(s.y[2 * i], pa[1]) << s.t[i];
                EXPECT_EQ(s.z[2 * i], pa[2]) << s.t[i];
                EXPECT_EQ(s.x[2 * i + 1], pb[0]) << s.t[i];
                EXPECT_EQ(s.y[2 * i + 1], pb[1]) << s.t[i];
                EXPECT_EQ(s.z[2 * i + 1], pb[2]) << s.t[i];
            }
            EXPECT_TRUE(r->trimmed());
            EXPECT_EQ(r->begin_ms(), 0.5);
            EXPECT_EQ(r->end_ms(), 8.5);
        }
    }
}

// Curved tracks at irregular times: each tracer's combined path is its own file's path, read
// back at every combined time by the track's own interpolation (track_position_at).
TEST(CombinedTrackReader, EachTracerKeepsItsOwnPath) {
    std::vector<double> ta, tb, tc;
    double t = 0.0;
    for (int i = 0; i < 300; ++i) ta.push_back(t += 0.7 + 0.3 * std::sin(i));
    t = 1.0;
    for (int i = 0; i < 200; ++i) tb.push_back(t += 1.1 + 0.5 * std::cos(3 * i));
    tc = range(2.0, 0.25, 700);
    auto circle = [](double r, double w) {
        return [r, w](double t) {
            return std::array<double, 3>{r * std::cos(w * t), r * std::sin(w * t), 0.01 * t};
        };
    };
    std::vector<TrackSamples> tracks{sampled(ta, circle(40, 0.05)), sampled(tb, circle(20, -0.1)),
                                     sampled(tc, circle(70, 0.02))};
    auto r = combine(tracks, 7);
    const TrackSamples s = read_in(*r, 64);
    const double begin = std::max({ta.front(), tb.front(), tc.front()});
    const double end = std::min({ta.back(), tb.back(), tc.back()});
    EXPECT_EQ(s.t.front(), begin);
    EXPECT_EQ(s.t.back(), end);
    std::size_t in_span = 0;
    for (const auto* v : {&ta, &tb, &tc}) {
        for (double x : *v) in_span += x >= begin && x <= end ? 1 : 0;
    }
    EXPECT_EQ(s.size(), in_span);  // no two files share a time here
    std::vector<std::size_t> hints(3, 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
        ASSERT_TRUE(i == 0 || s.t[i] > s.t[i - 1]);
        for (std::size_t k = 0; k < 3; ++k) {
            double x = 0, y = 0, z = 0;
            track_position_at(tracks[k], 0, s.t[i], hints[k], x, y, z);
            EXPECT_NEAR(s.x[3 * i + k], x, 1e-9);
            EXPECT_NEAR(s.y[3 * i + k], y, 1e-9);
            EXPECT_NEAR(s.z[3 * i + k], z, 1e-9);
        }
    }
    // The combined track moves as the files do between its samples too (the midpoints).
    std::size_t hs = 0;
    for (std::size_t i = 0; i + 1 < s.size(); i += 13) {
        const double tm = 0.5 * (s.t[i] + s.t[i + 1]);
        for (std::size_t k = 0; k < 3; ++k) {
            double x = 0, y = 0, z = 0, cx = 0, cy = 0, cz = 0;
            track_position_at(tracks[k], 0, tm, hints[k], x, y, z);
            track_position_at(s, k, tm, hs, cx, cy, cz);
            EXPECT_NEAR(cx, x, 1e-9);
            EXPECT_NEAR(cy, y, 1e-9);
        }
    }
}

TEST(CombinedTrackReader, AJumpAtOneTimeIsKept) {
    // Two samples at t = 1 (a jump from x = 0 to 5) in one file, the other interpolated there.
    TrackSamples a;
    a.push_back(0, 0, 0, 0);
    a.push_back(1, 0, 0, 0);
    a.push_back(1, 5, 0, 0);
    a.push_back(2, 5, 0, 0);
    TrackSamples b;
    b.push_back(0, 0, 0, 0);
    b.push_back(2, 4, 0, 0);
    auto r = combine({a, b});
    const TrackSamples s = read_all_track(*r);
    EXPECT_EQ(s.t, (std::vector<double>{0, 1, 1, 2}));
    EXPECT_EQ(s.x, (std::vector<double>{0, 0, 0, 2, 5, 2, 5, 4}));
}

TEST(CombinedTrackReader, Errors) {
    // Spans that do not meet: the message names both files and the times.
    auto disjoint = combine({sampled(range(0, 1, 5),
                                     [](double) {
                                         return std::array<double, 3>{0, 0, 0};
                                     }),
                             sampled(range(10, 1, 5), [](double) {
                                 return std::array<double, 3>{0, 0, 0};
                             })});
    const std::string e = error_of([&] { read_all_track(*disjoint); });
    EXPECT_NE(e.find("t0.csv: the track ends at t = 4 ms, before t1.csv begins (t = 10 ms)"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("must share a span of time"), std::string::npos) << e;
    // The same the other way round.
    auto late_first = combine({sampled(range(10, 1, 5),
                                       [](double) {
                                           return std::array<double, 3>{0, 0, 0};
                                       }),
                               sampled(range(0, 1, 5), [](double) {
                                   return std::array<double, 3>{0, 0, 0};
                               })});
    EXPECT_NE(error_of([&] {
                  read_all_track(*late_first);
              }).find("t1.csv: the track ends at t = 4 ms, before t0.csv begins"),
              std::string::npos);
    // A file without samples.
    TrackSamples empty;
    auto with_empty = combine({sampled(range(0, 1, 5),
                                       [](double) {
                                           return std::array<double, 3>{0, 0, 0};
                                       }),
                               empty});
    EXPECT_NE(
        error_of([&] { read_all_track(*with_empty); }).find("t1.csv: the track has no samples"),
        std::string::npos);
    // A part's own error (a bad row) passes through with its file and line.
    std::vector<std::unique_ptr<TrackReader>> parts;
    parts.push_back(make_csv_track_reader_from_memory("good.csv", "t,x,y,z\n0,0,0,0\n5,1,1,1\n"));
    parts.push_back(
        make_csv_track_reader_from_memory("bad.csv", "t,x,y,z\n0,0,0,0\n1,1,1,1\n0.5,2,2,2\n"));
    CombinedTrackReader bad(std::move(parts));
    EXPECT_NE(error_of([&] { read_all_track(bad); }).find("bad.csv:4:"), std::string::npos)
        << error_of([&] { read_all_track(bad); });
    // No parts, a null part, an output of the wrong width.
    EXPECT_THROW(CombinedTrackReader(std::vector<std::unique_ptr<TrackReader>>{}), ParameterError);
    std::vector<std::unique_ptr<TrackReader>> null_part(1);
    EXPECT_THROW(CombinedTrackReader(std::move(null_part)), ParameterError);
    auto two = combine({sampled({0, 1},
                                [](double) {
                                    return std::array<double, 3>{0, 0, 0};
                                }),
                        sampled({0, 1}, [](double) {
                            return std::array<double, 3>{0, 0, 0};
                        })});
    TrackSamples narrow;  // one tracer
    EXPECT_THROW(two->read(narrow, 10), ParameterError);
    EXPECT_THROW((void)two->first_tracer(2), ParameterError);
}

// A CSV of one tracer and an H5MD of three, opened by name: tracers 0 and 1..3.
TEST(CombinedTrackReader, OpensFilesByNameInOrder) {
    peptkit::testing::TempDir dir;
    const std::string csv = dir.write("a.csv", "t,x,y,z\n0,1,2,3\n4,5,6,7\n8,9,10,11\n");
    const std::string h5 = dir.file("b.h5");
    {
        auto f = h5::File::create(h5);
        const std::size_t T = 5, P = 3;
        std::vector<double> pos(T * P * 3), time(T);
        for (std::size_t i = 0; i < T; ++i) {
            time[i] = 2.0 * static_cast<double>(i);  // 0, 2, 4, 6, 8
            for (std::size_t k = 0; k < P; ++k) {
                for (std::size_t c = 0; c < 3; ++c) {
                    pos[(i * P + k) * 3 + c] = 100.0 * static_cast<double>(k) + 10.0 * c + i;
                }
            }
        }
        f.create_group("/h5md");
        h5::Dataset::write(f, "/particles/tracers/position/value", {T, P, 3}, pos)
            .set_attribute("unit", "mm");
        h5::Dataset::write(f, "/particles/tracers/position/time", {T}, time)
            .set_attribute("unit", "ms");
    }
    auto r = open_combined_track_reader({csv, h5});
    ASSERT_EQ(r->tracers(), 4u);
    EXPECT_EQ(r->first_tracer(1), 1u);
    const TrackSamples s = read_all_track(*r);
    EXPECT_EQ(s.t, (std::vector<double>{0, 2, 4, 6, 8}));
    // The CSV tracer at t = 2 (between its samples at 0 and 4), then the H5MD tracers as read.
    EXPECT_EQ(s.x[4 * 1 + 0], 3.0);
    EXPECT_EQ(s.z[4 * 3 + 0], 9.0);
    EXPECT_EQ(s.x[4 * 1 + 1], 1.0);    // tracer 0 of the file, sample 1
    EXPECT_EQ(s.y[4 * 2 + 3], 212.0);  // tracer 2 of the file, sample 2
    EXPECT_FALSE(r->trimmed());

    const std::string dump = dir.write("p.liggghts", "ITEM: TIMESTEP\n0\n");
    const std::string e = error_of([&] { open_combined_track_reader({csv, dump}); });
    EXPECT_NE(e.find("p.liggghts: a LIGGGHTS dump needs its particle chosen"), std::string::npos)
        << e;
    EXPECT_NE(error_of([&] {
                  open_combined_track_reader({csv, dir.file("none.csv")});
              }).find("none.csv"),
              std::string::npos);
}

}  // namespace
