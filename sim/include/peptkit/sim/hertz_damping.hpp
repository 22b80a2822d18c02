// The damping of the Hertz normal part that gives a chosen restitution (hertz_normal.hpp).
//
// The scaled collision x'' = -F(x, x'), F = x^(3/2) + kappa x^(1/4) x', x(0) = 0, x'(0) = 1,
// kappa = c sqrt(3/2), is integrated by the classical fourth-order Runge-Kutta scheme with a step
// of 1e-4 of the scaled time (the undamped collision lasts 3.2 of it), the end located by linear
// interpolation between steps: where x returns to 0, or, with the clip, where F falls to 0 with
// x' < 0 (the surfaces then part at constant speed: F stays negative as x falls). The
// restitution is -x' there. It falls monotonically with c from 1 at c = 0; c(e) is found by
// bisection to 1e-12 in e.
#pragma once

namespace peptkit::sim {

// The restitution of the scaled Hertz collision with damping c >= 0, clipped or not.
double hertz_restitution(double damping, bool clip);

// The damping c that gives restitution e in (0, 1]. Throws ParameterError if no c reaches e
// (with the clip the restitution cannot fall below a floor: the message gives it).
double hertz_damping_for(double restitution, bool clip);

// LIGGGHTS's damping for e, 2 sqrt(5/6) |ln e| / sqrt(ln^2 e + pi^2), for comparison.
double liggghts_hertz_damping(double restitution);

}  // namespace peptkit::sim
