// Uses the installed peptkit::locate alone: six LORs through (1, 2, 3) mm along the axes and
// the diagonals of the planes, located by the Birmingham method.
#include <cmath>
#include <cstdio>

#include "peptkit/locate/birmingham.hpp"

int main() {
    const double p[3] = {1.0, 2.0, 3.0};
    const double d[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
    peptkit::core::LorBlock lors;
    for (int k = 0; k < 6; ++k) {
        lors.push_back(k, p[0] - 100 * d[k][0], p[1] - 100 * d[k][1], p[2] - 100 * d[k][2],
                       p[0] + 100 * d[k][0], p[1] + 100 * d[k][1], p[2] + 100 * d[k][2]);
    }
    const peptkit::core::Location l = peptkit::locate::birmingham_locate(lors.view(), 0.5);
    std::printf("location %.6f %.6f %.6f\n", l.x, l.y, l.z);
    return std::abs(l.x - p[0]) + std::abs(l.y - p[1]) + std::abs(l.z - p[2]) < 1e-9 ? 0 : 1;
}
