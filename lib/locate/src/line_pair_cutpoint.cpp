#include "line_pair_cutpoint.hpp"

#include "vector_kernel.hpp"

namespace peptkit::locate {

// The loop is built for AVX2 and the portable default (vector_kernel.hpp).

PEPTKIT_KERNEL std::size_t close_lines(const SampleLine& first, const LineColumns& block,
                                       std::size_t begin, std::size_t end, double max_distance2,
                                       std::uint8_t* flags) {
    const double* px = block.px.data();
    const double* py = block.py.data();
    const double* pz = block.pz.data();
    const double* vx = block.ux.data();
    const double* vy = block.uy.data();
    const double* vz = block.uz.data();
    const double qx = first.px, qy = first.py, qz = first.pz;
    const double ux = first.ux, uy = first.uy, uz = first.uz;
    const double a = ux * ux + uy * uy + uz * uz;
#pragma omp simd
    for (std::size_t j = begin; j < end; ++j) {
        const double rx = vx[j], ry = vy[j], rz = vz[j];
        const double wx = px[j] - qx, wy = py[j] - qy, wz = pz[j] - qz;
        const double b = ux * rx + uy * ry + uz * rz;
        const double c = rx * rx + ry * ry + rz * rz;
        const double d = ux * wx + uy * wy + uz * wz;
        const double e = wx * rx + wy * ry + wz * rz;
        const double denom = b * b - a * c;
        const bool skew = denom != 0.0;
        const double safe = skew ? denom : 1.0;  // D = 0: flagged 0 whatever the quotients
        const double s0 = (b * e - c * d) / safe;
        const double t0 = (a * e - b * d) / safe;
        const double dx = (qx + s0 * ux) - (px[j] + t0 * rx);
        const double dy = (qy + s0 * uy) - (py[j] + t0 * ry);
        const double dz = (qz + s0 * uz) - (pz[j] + t0 * rz);
        const bool close = dx * dx + dy * dy + dz * dz < max_distance2;
        flags[j - begin] = static_cast<std::uint8_t>(skew & close);  // no branch: vectorises
    }
    std::size_t flagged = 0;
    for (std::size_t j = 0; j < end - begin; ++j) flagged += flags[j];
    return flagged;
}

}  // namespace peptkit::locate
