// The cutpoint of two lines: the midpoint of their points of closest approach (the PEPT-ML
// definition of cutpoints.hpp), and the columns of lines it reads.
//
// Line i is P_i + s U_i, with P = the LOR's first endpoint and U = end2 - end1 (mm). For lines
// i and j (P, U and Q, R): a = U.U, b = U.R, c = R.R, d = U.(Q - P), e = (Q - P).R,
// D = b^2 - a c. D exactly 0 (parallel, or a line of zero length): no cutpoint. Otherwise
// s0 = (b e - c d) / D, t0 = (a e - b d) / D, A = P + s0 U, C = Q + t0 R; a cutpoint when
// |A - C|^2 < max_distance^2 and (A + C) / 2 lies strictly inside the cutoff box; its time is
// (t_i + t_j) / 2 (ms).
//
// Every search (pair by pair, or through the cell grid) calls this one function, so the
// cutpoints found are bit for bit the same whichever finds them. close_lines() screens a block
// of lines j against one line i with the same expressions in a loop that vectorises: IEEE
// arithmetic gives each lane the scalar result (no FMA contraction, no reassociation), so it
// flags exactly the pairs that pass the distance test, which are then passed to
// line_pair_cutpoint().
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "peptkit/core/lor_block.hpp"
#include "peptkit/locate/cutpoints.hpp"

namespace peptkit::locate {

// One line: a point P and the direction U.
struct SampleLine {
    double px, py, pz, ux, uy, uz;
};

// The lines of a sample in columns: time, first endpoint P, direction U = end2 - end1.
struct LineColumns {
    std::vector<double> t, px, py, pz, ux, uy, uz;

    std::size_t size() const { return px.size(); }
    SampleLine line(std::size_t i) const { return {px[i], py[i], pz[i], ux[i], uy[i], uz[i]}; }

    void assign(const core::LorView& sample) {
        const std::size_t n = sample.size;
        for (auto* c : {&t, &px, &py, &pz, &ux, &uy, &uz}) c->resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            t[i] = sample.t[i];
            px[i] = sample.x1[i];
            py[i] = sample.y1[i];
            pz[i] = sample.z1[i];
            ux[i] = sample.x2[i] - sample.x1[i];
            uy[i] = sample.y2[i] - sample.y1[i];
            uz[i] = sample.z2[i] - sample.z1[i];
        }
    }
};

struct PairCutpoint {
    double t, x, y, z;
};

// The cutpoint of lines i and j if they give one inside `box` (see above), else false.
// `max_distance2` = max_distance^2.
inline bool line_pair_cutpoint(const LineColumns& lines, std::size_t i, std::size_t j,
                               double max_distance2, const CutoffBox& box, PairCutpoint& out) {
    const double ux = lines.ux[i], uy = lines.uy[i], uz = lines.uz[i];
    const double rx = lines.ux[j], ry = lines.uy[j], rz = lines.uz[j];
    const double wx = lines.px[j] - lines.px[i];
    const double wy = lines.py[j] - lines.py[i];
    const double wz = lines.pz[j] - lines.pz[i];
    const double a = ux * ux + uy * uy + uz * uz;
    const double b = ux * rx + uy * ry + uz * rz;
    const double c = rx * rx + ry * ry + rz * rz;
    const double d = ux * wx + uy * wy + uz * wz;
    const double e = wx * rx + wy * ry + wz * rz;
    const double denom = b * b - a * c;
    if (denom == 0.0) return false;
    const double s0 = (b * e - c * d) / denom;
    const double t0 = (a * e - b * d) / denom;
    const double ax = lines.px[i] + s0 * ux, ay = lines.py[i] + s0 * uy, az = lines.pz[i] + s0 * uz;
    const double cx = lines.px[j] + t0 * rx, cy = lines.py[j] + t0 * ry, cz = lines.pz[j] + t0 * rz;
    const double dx = ax - cx, dy = ay - cy, dz = az - cz;
    if (!(dx * dx + dy * dy + dz * dz < max_distance2)) return false;
    const double mx = (ax + cx) / 2, my = (ay + cy) / 2, mz = (az + cz) / 2;
    if (!box.contains(mx, my, mz)) return false;
    out = {(lines.t[i] + lines.t[j]) / 2, mx, my, mz};
    return true;
}

// flags[j - begin] = 1 if the lines `first` (as line i) and block's j (as line j), j in
// [begin, end), have D != 0 and |A - C|^2 < max_distance2, else 0; returns how many are 1.
// Reads block's P and U only.
std::size_t close_lines(const SampleLine& first, const LineColumns& block, std::size_t begin,
                        std::size_t end, double max_distance2, std::uint8_t* flags);

}  // namespace peptkit::locate
