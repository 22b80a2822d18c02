#include "peptkit/forward/emission.hpp"

#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::forward {

void Acollinearity::validate() const {
    if (!(fwhm_deg >= 0.0 && fwhm_deg <= 10.0)) {
        throw core::ParameterError("acollinearity FWHM must be in [0, 10] degrees, got " +
                                   core::format_g(fwhm_deg));
    }
}

}  // namespace peptkit::forward
