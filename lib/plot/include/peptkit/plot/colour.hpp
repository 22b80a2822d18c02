// The one colour type of the figures: sRGB components in [0, 1], and CIE 1976 L*a*b* (D65) to
// mix and compare colours in.
//
// CIELAB from sRGB: IEC 61966-2-1 transfer function, the sRGB primaries to CIE XYZ, reference
// white D65 (0.95047, 1, 1.08883), CIE 1976 L*a*b* (CIE 15:2004).
#pragma once

namespace peptkit::plot {

// sRGB components in [0, 1].
struct Rgb {
    double r = 0.0, g = 0.0, b = 0.0;
};

// CIE 1976 L*a*b* (D65): L* in [0, 100].
struct Lab {
    double l = 0.0, a = 0.0, b = 0.0;
};

Lab to_cielab(const Rgb& c);
// Out-of-gamut colours are clipped to [0, 1] per component.
Rgb from_cielab(const Lab& c);

}  // namespace peptkit::plot
