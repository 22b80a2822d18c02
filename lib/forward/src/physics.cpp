#include "peptkit/forward/physics.hpp"

#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

void Physics::validate() const {
    const double f = isotope.positron_fraction;
    if (!(f > 0.0 && f <= 1.0)) {
        throw core::ParameterError("isotope " + isotope.name +
                                   ": positrons per decay must be in (0, 1], got " +
                                   core::format_g(f));
    }
    positron_range.validate();
    acollinearity.validate();
    blur.validate();
    scatter.validate();
    medium.validate();
}

Physics Physics::geometry_only() {
    Physics p;
    p.positron_range.enabled = false;
    p.acollinearity.enabled = false;
    p.depth.enabled = false;
    p.blur.enabled = false;
    p.scatter.enabled = false;
    p.randoms.enabled = false;
    return p;
}

}  // namespace peptkit::forward
