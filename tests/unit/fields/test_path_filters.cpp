// Locations to tracer paths: error filter, splits at gaps, short paths, blocks (of any size,
// with or without the length hint, against the filters applied one location at a time),
// counts; and the rigid transform from the camera frame to the drum frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "peptkit/core/error.hpp"
#include "peptkit/fields/frame_transform.hpp"
#include "peptkit/fields/path_filters.hpp"
#include "peptkit/fields/velocity_fit.hpp"

namespace {

using namespace peptkit;
using namespace peptkit::core;
using namespace peptkit::fields;

LocationBlock block_of(const std::vector<double>& t, const std::vector<double>& error) {
    LocationBlock b;
    for (std::size_t i = 0; i < t.size(); ++i) b.push_back(t[i], 10 * t[i], -t[i], 1.0, error[i]);
    return b;
}

// The message of a ParameterError thrown by f ("no error" if none).
template <class F>
std::string parameter_error(F f) {
    try {
        f();
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "no error";
}

TEST(FieldsPathFilters, DropsLargeErrorsSplitsAtGapsDropsShortPaths) {
    // Gaps: 2 -> 10 and 11 -> 30 exceed 5 ms; the location at t = 12 has a large error and the
    // one at t = 30 stays alone (too short).
    const LocationBlock b = block_of({0, 1, 2, 10, 11, 12, 30}, {1, 1, 1, 1, 1, 9, 1});
    PathFilterOptions o;
    o.max_error = 2.0;
    o.max_gap = 5.0;
    PathFilterReport r;
    const auto paths = split_into_paths(b, 3, o, &r);
    ASSERT_EQ(paths.size(), 2u);
    EXPECT_EQ(paths[0].t, (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(paths[0].x, (std::vector<double>{0, 10, 20}));
    EXPECT_EQ(paths[1].t, (std::vector<double>{10, 11}));
    EXPECT_EQ(paths[0].species, 3u);
    EXPECT_EQ(paths[1].species, 3u);
    EXPECT_FALSE(paths[0].has_velocity());
    EXPECT_EQ(r.locations, 7u);
    EXPECT_EQ(r.dropped_error, 1u);
    EXPECT_EQ(r.splits, 2u);
    EXPECT_EQ(r.dropped_short, 1u);
    EXPECT_EQ(r.short_paths, 1u);
    EXPECT_EQ(r.paths, 2u);
    EXPECT_EQ(r.kept, 5u);
    EXPECT_EQ(r.kept + r.dropped_short + r.dropped_error, r.locations);
    // Without the filters: one path of everything.
    PathFilterReport all;
    const auto one = split_into_paths(b, 0, PathFilterOptions{}, &all);
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0].size(), 7u);
    EXPECT_EQ(all.splits + all.dropped_error + all.dropped_short, 0u);
}

TEST(FieldsPathFilters, ADroppedLocationLeavesAGapAndBlocksJoin) {
    // 0, 1, (2 dropped), 3, 4: the gap 1 -> 3 exceeds 1.5 ms once the location at 2 is gone.
    const LocationBlock b = block_of({0, 1, 2, 3, 4}, {0, 0, 5, 0, 0});
    PathFilterOptions o;
    o.max_error = 1.0;
    o.max_gap = 1.5;
    PathFilterReport r;
    const auto paths = split_into_paths(b, 0, o, &r);
    ASSERT_EQ(paths.size(), 2u);
    EXPECT_EQ(paths[1].t, (std::vector<double>{3, 4}));
    EXPECT_EQ(r.splits, 1u);
    // The same in blocks of one location: a path runs on from block to block.
    std::mt19937 rng(5);
    std::vector<double> t, e;
    double now = 0.0;
    for (int i = 0; i < 500; ++i) {
        now += std::exponential_distribution<double>(1.0)(rng);
        t.push_back(now);
        e.push_back(std::uniform_real_distribution<double>(0, 2)(rng));
    }
    const LocationBlock big = block_of(t, e);
    PathFilterReport whole_report;
    const auto whole = split_into_paths(big, 1, o, &whole_report);
    PathSplitter s(o, 1);
    std::vector<TracerPath> pieces;
    for (std::size_t i = 0; i < big.size(); ++i) {
        LocationBlock one;
        one.push_back(big.at(i));
        s.add(one, pieces);
    }
    s.finish(pieces);
    ASSERT_EQ(pieces.size(), whole.size());
    for (std::size_t k = 0; k < whole.size(); ++k) EXPECT_EQ(pieces[k].t, whole[k].t);
    EXPECT_EQ(s.report().splits, whole_report.splits);
    EXPECT_GT(whole_report.splits, 10u);
    EXPECT_GT(whole_report.dropped_error, 100u);
}

// The filters one location at a time, as path_filters.hpp states them: the reference.
std::vector<TracerPath> plain_split(const LocationBlock& b, const PathFilterOptions& o,
                                    PathFilterReport& r) {
    std::vector<TracerPath> out;
    TracerPath current;
    auto close = [&] {
        if (current.size() >= o.min_points) {
            r.kept += current.size();
            ++r.paths;
            out.push_back(current);
        } else if (!current.empty()) {
            r.dropped_short += current.size();
            ++r.short_paths;
        }
        current = TracerPath{};
    };
    for (std::size_t i = 0; i < b.size(); ++i) {
        ++r.locations;
        if (o.max_error && b.error[i] > *o.max_error) {
            ++r.dropped_error;
            continue;
        }
        if (o.max_gap && !current.empty() && b.t[i] - current.t.back() > *o.max_gap) {
            ++r.splits;
            close();
        }
        current.t.push_back(b.t[i]);
        current.x.push_back(b.x[i]);
        current.y.push_back(b.y[i]);
        current.z.push_back(b.z[i]);
    }
    close();
    return out;
}

TEST(FieldsPathFilters, BlocksOfAnySizeAndTheLengthHintGiveThePlainFiltersPaths) {
    std::mt19937 rng(12);
    std::vector<double> t, e;
    double now = 0.0;
    for (int i = 0; i < 3000; ++i) {
        now += std::exponential_distribution<double>(1.0)(rng);
        t.push_back(now);
        e.push_back(std::uniform_real_distribution<double>(0, 2)(rng));
    }
    const LocationBlock all = block_of(t, e);
    std::vector<PathFilterOptions> options(5);
    options[1].max_error = 1.5;
    options[2].max_gap = 2.5;
    options[3].max_error = 1.0;
    options[3].max_gap = 1.5;
    options[4] = options[3];
    options[4].min_points = 4;
    for (std::size_t k = 0; k < options.size(); ++k) {
        PathFilterReport want_report;
        const auto want = plain_split(all, options[k], want_report);
        // No hint, the right one, one too small and one far too large.
        for (std::size_t hint : {std::size_t{0}, all.size(), all.size() / 3, 100 * all.size()}) {
            PathSplitter s(options[k], 2);
            s.expect(hint);
            std::vector<TracerPath> got;
            std::uniform_int_distribution<std::size_t> size(1, 700);
            for (std::size_t i = 0; i < all.size();) {
                const std::size_t n = std::min(size(rng), all.size() - i);
                LocationBlock part;
                for (std::size_t j = i; j < i + n; ++j) part.push_back(all.at(j));
                s.add(part, got);
                i += n;
            }
            s.finish(got);
            ASSERT_EQ(got.size(), want.size()) << k << " " << hint;
            for (std::size_t q = 0; q < want.size(); ++q) {
                EXPECT_EQ(got[q].t, want[q].t) << k << " " << hint << " " << q;
                EXPECT_EQ(got[q].x, want[q].x);
                EXPECT_EQ(got[q].y, want[q].y);
                EXPECT_EQ(got[q].z, want[q].z);
                EXPECT_EQ(got[q].species, 2u);
                // A path keeps no more than twice the room it needs (a large hint is given
                // back when the path closes).
                EXPECT_LE(got[q].t.capacity(), std::max<std::size_t>(2 * got[q].size(), 1));
            }
            const PathFilterReport& r = s.report();
            EXPECT_EQ(r.locations, want_report.locations);
            EXPECT_EQ(r.dropped_error, want_report.dropped_error);
            EXPECT_EQ(r.splits, want_report.splits);
            EXPECT_EQ(r.dropped_short, want_report.dropped_short);
            EXPECT_EQ(r.short_paths, want_report.short_paths);
            EXPECT_EQ(r.paths, want_report.paths);
            EXPECT_EQ(r.kept, want_report.kept);
        }
        if (k == 3) {
            EXPECT_GT(want_report.splits, 100u);
            EXPECT_GT(want_report.dropped_error, 1000u);
        }
    }
}

TEST(FieldsPathFilters, SplitAtGapsKeepsVelocitiesAndOptionsAreChecked) {
    TracerPath p;
    p.species = 2;
    p.t = {0, 1, 2, 9, 10};
    p.x = p.y = p.z = {0, 1, 2, 3, 4};
    p.vx = p.vy = p.vz = {5, 6, 7, 8, 9};
    PathFilterOptions o;
    o.max_gap = 3.0;
    PathFilterReport r;
    const auto paths = split_at_gaps(p, o, &r);
    ASSERT_EQ(paths.size(), 2u);
    EXPECT_EQ(paths[1].vx, (std::vector<double>{8, 9}));
    EXPECT_EQ(paths[1].species, 2u);
    EXPECT_EQ(r.splits, 1u);
    for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        PathFilterOptions e;
        e.max_error = bad;
        EXPECT_THROW(e.validate(), ParameterError);
        PathFilterOptions g;
        g.max_gap = bad;
        EXPECT_THROW(split_at_gaps(p, g), ParameterError);
    }
    PathFilterOptions m;
    m.min_points = 1;
    EXPECT_THROW(PathSplitter(m, 0), ParameterError);
    // The parameters named as the library names them, the value as written (not "-0.050000").
    PathFilterOptions n;
    n.max_error = -0.05;
    EXPECT_EQ(parameter_error([&] { n.validate(); }),
              "max error: must be a positive number of mm, got -0.05");
    n.max_error.reset();
    n.max_gap = 0.0;
    EXPECT_EQ(parameter_error([&] { n.validate(); }),
              "max gap: must be a positive number of ms, got 0");
}

// R applied to e.
std::array<double, 3> rotate(const std::array<double, 9>& r, std::array<double, 3> e) {
    FrameTransform f;
    f.rotation = r;
    f.apply_vector(e[0], e[1], e[2]);
    return e;
}

void expect_vector(const std::array<double, 3>& a, const std::array<double, 3>& b,
                   double tol = 0.0) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << i;
}

TEST(FieldsFrameTransform, RotationsByAxisAndAngleInOrder) {
    // Quarter turns are exact.
    expect_vector(rotate(parse_rotation("x:90"), {0, 1, 0}), {0, 0, 1});
    expect_vector(rotate(parse_rotation("y:90"), {0, 0, 1}), {1, 0, 0});
    expect_vector(rotate(parse_rotation("z:90"), {1, 0, 0}), {0, 1, 0});
    expect_vector(rotate(parse_rotation("axis=x"), {1, 0, 0}), {0, 0, 1});
    expect_vector(rotate(parse_rotation("axis=y"), {0, 1, 0}), {0, 0, 1});
    EXPECT_EQ(parse_rotation("axis=x"), parse_rotation("y:-90"));
    EXPECT_EQ(parse_rotation("axis=z"), parse_rotation(""));
    EXPECT_EQ(parse_rotation("z:-270"), parse_rotation("z:90"));
    // In order: x:90 takes y to z, then z:90 leaves it; x stays, then goes to y.
    const auto r = parse_rotation(" x:90 , z:90 ");
    expect_vector(rotate(r, {0, 1, 0}), {0, 0, 1});
    expect_vector(rotate(r, {1, 0, 0}), {0, 1, 0});
    expect_vector(rotate(r, {0, 0, 1}), {1, 0, 0});
    // A general angle; the composition equals applying the items one after the other.
    const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    expect_vector(rotate(parse_rotation("z:30"), {1, 0, 0}), {c, s, 0}, 1e-15);
    const auto composed = parse_rotation("y:-37.5,x:12,z:200");
    const std::array<double, 3> v{0.3, -1.2, 2.5};
    const auto stepwise =
        rotate(parse_rotation("z:200"),
               rotate(parse_rotation("x:12"), rotate(parse_rotation("y:-37.5"), v)));
    expect_vector(rotate(composed, v), stepwise, 1e-14);
    // Orthonormal: lengths kept.
    const auto w = rotate(composed, v);
    EXPECT_NEAR(std::hypot(w[0], w[1], w[2]), std::hypot(v[0], v[1], v[2]), 1e-14);
}

TEST(FieldsFrameTransform, BadTextIsAParameterErrorNamingTheItem) {
    // {text, the item named}: the library names no option, a program puts its own first.
    const std::vector<std::pair<std::string, std::string>> bad{
        {"q:90", "q:90"},     {"x90", "x90"},         {"x:abc", "x:abc"},
        {"axis=w", "axis=w"}, {"x:nan", "x:nan"},     {"y:90, x:", "x:"},
        {"x:90,", ""},        {"x:1e999", "x:1e999"}, {"z : 1, Q:2", "Q:2"}};
    for (const auto& entry : bad) {
        const std::string& text = entry.first;
        const std::string& item = entry.second;
        EXPECT_EQ(
            parameter_error([&] { parse_rotation(text); }).rfind("rotation '" + item + "': ", 0),
            0u)
            << text;
        EXPECT_EQ(parameter_error([&] {
                      parse_rotation(text, "--rotate");
                  }).rfind("--rotate: rotation '" + item + "': ", 0),
                  0u)
            << text;
    }
    EXPECT_EQ(parameter_error([] { parse_rotation("q:90"); }),
              "rotation 'q:90': unknown axis 'q' (x, y or z)");
    EXPECT_EQ(parse_origin("1, -2.5,3e1"), (std::array<double, 3>{1, -2.5, 30}));
    EXPECT_EQ(parse_origin(" +1,2 ,3"), (std::array<double, 3>{1, 2, 3}));
    for (const char* bad : {"1,2", "1,2,3,4", "a,b,c", "1,2,inf", ""}) {
        EXPECT_EQ(parameter_error([&] { parse_origin(bad); }).rfind("origin: ", 0), 0u) << bad;
        EXPECT_EQ(parameter_error([&] { parse_origin(bad, "--origin"); }).rfind("--origin: ", 0),
                  0u)
            << bad;
    }
    EXPECT_EQ(parameter_error([] { make_frame_transform("1,x,3", "", "--origin", "--rotate"); }),
              "--origin: 'x' is not a finite number (expected X,Y,Z in mm)");
    EXPECT_EQ(parameter_error([] {
                  make_frame_transform("", "x:", "--origin", "--rotate");
              }).rfind("--rotate: rotation 'x:': expected AXIS:DEGREES", 0),
              0u);
    EXPECT_TRUE(make_frame_transform("", "").is_identity());
    EXPECT_THROW(make_frame_transform("1,2", ""), ParameterError);
}

TEST(FieldsFrameTransform, PositionsShiftedAndRotatedVelocitiesRotatedFitCommutes) {
    // A drum lying along the camera's y axis, centred at (100, 50, 200): in the drum frame its
    // axis is z and its centre the origin.
    const FrameTransform f = make_frame_transform("100,50,200", "axis=y");
    double x = 100, y = 80, z = 200;  // 30 mm along the drum's axis from its centre
    f.apply_position(x, y, z);
    EXPECT_NEAR(x, 0, 1e-15);
    EXPECT_NEAR(y, 0, 1e-15);
    EXPECT_NEAR(z, 30, 1e-15);
    // A path on a helix: fit then transform equals transform then fit.
    TracerPath p;
    for (int i = 0; i < 200; ++i) {
        const double t = 0.7 * i + 0.2 * std::sin(i);
        p.t.push_back(t);
        p.x.push_back(100 + 40 * std::cos(t / 30));
        p.y.push_back(50 + 0.1 * t);
        p.z.push_back(200 + 40 * std::sin(t / 30));
    }
    const FrameTransform g = make_frame_transform("100,50,200", "axis=y,z:25");
    TracerPath a = p, b = p;
    fit_velocities(a, VelocityFitOptions{});
    g.apply(a);
    g.apply(b);
    fit_velocities(b, VelocityFitOptions{});
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(a.x[i], b.x[i], 1e-12);
        EXPECT_NEAR(a.vx[i], b.vx[i], 1e-10);
        EXPECT_NEAR(a.vy[i], b.vy[i], 1e-10);
        EXPECT_NEAR(a.vz[i], b.vz[i], 1e-10);
        // The drum axis (camera y) is z: the axial speed 0.1 mm/ms, the radius 40 mm.
        EXPECT_NEAR(b.vz[i], 0.1, 1e-6);
        EXPECT_NEAR(std::hypot(b.x[i], b.y[i]), 40.0, 1e-12);
    }
}

}  // namespace
