// Detection: where in its crystal a photon interacts, and the position the scanner records.
//
// Crystal. Each detector is a slab (a flat head) or a shell (a ring) of scintillator of
// thickness T behind its front face, with linear attenuation coefficient mu at 511 keV:
// NaI(Tl) mu = 0.34 /cm (attenuation length 2.9 cm; NIST XCOM), the ADAC Forte's 16 mm heads;
// BGO mu = 0.95 /cm (1.05 cm), the crystals of the modular camera and of clinical rings.
//
// Depth of interaction (switchable, on by default). A photon entering the crystal travels a free
// path l ~ Exp(mu) (density mu exp(-mu l)) and interacts if l < L, L its path length through
// the crystal (T / cos(incidence) for a flat head): oblique photons are detected more often,
// with probability 1 - exp(-mu L), and interact deeper and further to the side (parallax). The
// scanner does not measure the depth: as the ADAC Forte reader does (docs/formats.md, "ADAC
// Forte list mode": z1 = -10 mm, z2 = separation + 10 mm), the recorded point is the
// interaction's position across the face placed at a fixed recorded depth behind the face, 10 mm
// by default (the mean depth of the photons that interact in 16 mm of NaI at normal incidence is
// 7.3 mm).
// Sampling: the free path is drawn truncated at a length L_max that bounds L for every direction
// of a chunk's band, l = -ln(1 - u (1 - exp(-mu L_max))) / mu, and the candidate rate carries
// the factor 1 - exp(-mu L_max): the same process as untruncated drawing, with fewer wasted
// draws (for 16 mm NaI most of the photons pass through).
// Off: every photon reaching a front face is recorded where its path crosses the recorded depth
// (no parallax, no depth-dependent efficiency).
//
// Blur (switchable, on by default). The recorded position across the face gets independent
// normal errors of standard deviation sigma = FWHM / (2 sqrt(2 ln 2)) along the two directions of
// the face (Anger-logic position resolution). Default FWHM 7.2 mm per hit (sigma 3.06 mm),
// chosen so that, with parallax, acollinearity and positron range, a point at the centre of the
// default Forte back-projects to 6 mm FWHM (5.9 mm measured), the camera's resolution (about
// 6 mm FWHM for the back-projected image of a point source: the University of Birmingham
// Positron Imaging Centre's description of its ADAC Forte camera, docs/scanner-model.md, "The
// terms"; checked in tests/unit/forward/test_simulation.cpp). The GATE model of the Forte
// (count_rates.hpp) blurs its hits by 5 mm FWHM, in 3D at the interaction point (the
// `spblurring` of its digitizer macros, models/Forte/SimpleOptimisation/mac/Digitizer_*.mac):
// with 5 mm per hit this model gives 4.7 mm overall (--blur-fwhm 5 to use it).
//
// Acceptance. Only positions recorded on an active area are kept (the window the camera's
// electronics apply), so the geometric efficiency varies with the position of the source as it
// really does; see geometry.hpp.
#pragma once

namespace peptkit::forward {

struct Crystal {
    double thickness = 16.0;       // mm
    double mu = 0.034;             // 1/mm, linear attenuation at 511 keV
    double recorded_depth = 10.0;  // mm behind the front face where positions are placed

    // Throws ParameterError: thickness > 0, mu > 0, 0 <= recorded_depth <= thickness.
    void validate() const;
    // Probability that a photon with path length L (mm) interacts: 1 - exp(-mu L).
    double interaction_probability(double path) const;
};

struct DepthOfInteraction {
    bool enabled = true;
};

struct DetectorBlur {
    bool enabled = true;
    double fwhm = 7.2;  // mm, per hit
    double sigma() const { return enabled ? fwhm * 0.42466090014400953 : 0.0; }
    // Throws ParameterError if negative or above 100 mm.
    void validate() const;
};

}  // namespace peptkit::forward
