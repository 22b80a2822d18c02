// Uses two installed peptkit targets: ten LORs through a known point, located by the
// Birmingham method, and the ADAC Forte's geometry from the scanner model.
#include <cmath>
#include <cstdio>

#include "peptkit/forward/scanner.hpp"
#include "peptkit/locate/birmingham.hpp"

int main() {
    peptkit::core::LorBlock lors;
    for (int i = 0; i < 10; ++i) {
        const double a = 0.3 * i;
        lors.push_back(i, 1.0 + 100 * std::cos(a), 2.0 + 100 * std::sin(a), 3.0 - 50,
                       1.0 - 100 * std::cos(a), 2.0 - 100 * std::sin(a), 3.0 + 50);
    }
    const peptkit::core::Location l = peptkit::locate::birmingham_locate(lors.view(), 0.5);
    const auto forte = peptkit::forward::make_geometry({});
    std::printf("location %.6f %.6f %.6f\nscanner %s\n", l.x, l.y, l.z, forte->kind().c_str());
    return std::abs(l.x - 1.0) + std::abs(l.y - 2.0) + std::abs(l.z - 3.0) < 1e-9 ? 0 : 1;
}
