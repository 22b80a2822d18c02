// How the drum turns, and the frames it implies (scenario key drum.rotation, docs/scenarios.md;
// docs/dem.md, "Rotation: gravity or walls").
//
// The drum turns about +z at omega (rad/s) from time 0, the end of settling: its angle is
// theta(t) = omega max(t, 0), counter-clockwise seen from +z; gravity points along -y in the
// lab. Two ways to simulate it:
//  - gravity: the simulation runs in the drum's frame, where the walls are still and gravity
//    turns, g_drum = R(-theta) g_lab (the Letter's method). The frame turns, so a particle in it
//    also feels the centrifugal and the Coriolis accelerations,
//        a_frame = -Omega x (Omega x x_d) - 2 Omega x v_d = omega^2 (x, y, 0) + 2 omega (v_y, -v_x,
//        0),
//    which the Letter's method leaves out: the centrifugal part is omega^2 R = 1.5 % of g at the
//    Letter's 59.5 mm and pi/2 rad/s, but the Coriolis part is 2 omega v, 10 to 30 % of g in a
//    flowing layer at 0.3 to 1 m/s. Without them (the default, drum.fictitious_forces = false)
//    gravity mode is the Letter's model, not a turning drum; with them it is the same dynamics as
//    walls mode, seen from the drum. For comparing with a real turning drum (a PEPT recording),
//    use walls mode or the fictitious forces. A particle at x_d with velocity v_d is seen in
//    the lab at R(theta) x_d moving at R(theta) (v_d + omega z x x_d).
//  - walls: the simulation runs in the lab, gravity is fixed and the walls turn: a contact is
//    found in the drum's frame (the centre turned back by R(-theta)) and the wall at the
//    contact point q moves at omega z x q. Exact: no force is neglected.
// Either way tracks and snapshots are written in the lab frame (what a camera sees), and the
// kinetic energy and centre of mass are those of the motion relative to the drum.
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <cmath>

#include "peptkit/sim/drum_spec.hpp"
#include "peptkit/sim/particles.hpp"

namespace peptkit::sim {

// A rotation about z by an angle, applied to vectors.
struct ZRotation {
    double c = 1.0, s = 0.0;
    static ZRotation by(double angle) { return {std::cos(angle), std::sin(angle)}; }
    ZRotation inverse() const { return {c, -s}; }
    Vec3 operator()(const Vec3& v) const {
        return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
    }
};

class DrumMotion {
  public:
    DrumMotion(const DrumSpec& drum)
        : omega_(drum.omega), gravity_(drum.gravity), mode_(drum.rotation) {}

    RotationMode mode() const { return mode_; }
    double omega() const { return omega_; }
    double angle(double t) const { return t > 0.0 ? omega_ * t : 0.0; }
    // The drum's angular velocity at time t (zero while settling).
    double omega_at(double t) const { return t > 0.0 ? omega_ : 0.0; }
    // Gravity in the frame the simulation runs in.
    Vec3 gravity(double t) const {
        const Vec3 g_lab(0.0, -gravity_, 0.0);
        return mode_ == RotationMode::gravity ? ZRotation::by(-angle(t))(g_lab) : g_lab;
    }
    // From the simulation's frame to the drum's (walls) and back.
    ZRotation to_drum(double t) const {
        return mode_ == RotationMode::walls ? ZRotation::by(-angle(t)) : ZRotation{};
    }
    // From the simulation's frame to the lab.
    ZRotation to_lab(double t) const {
        return mode_ == RotationMode::gravity ? ZRotation::by(angle(t)) : ZRotation{};
    }
    // Velocity of the walls at a point of the simulation frame: omega z x q in walls mode.
    Vec3 wall_velocity(double t, const Vec3& q) const {
        if (mode_ != RotationMode::walls) return Vec3::Zero();
        const double w = omega_at(t);
        return {-w * q.y(), w * q.x(), 0.0};
    }
    // The walls' angular velocity in the simulation frame.
    Vec3 wall_spin(double t) const {
        return mode_ == RotationMode::walls ? Vec3(0.0, 0.0, omega_at(t)) : Vec3::Zero();
    }
    // Whether the simulation's frame turns at time t (gravity mode while the drum turns).
    bool frame_turns(double t) const {
        return mode_ == RotationMode::gravity && omega_at(t) != 0.0;
    }
    // The centrifugal and Coriolis accelerations in a turning frame (zero when it does not),
    // m/s^2, at position x (m) and velocity v (m/s) of the simulation frame.
    Vec3 frame_acceleration(double t, const Vec3& x, const Vec3& v) const {
        if (!frame_turns(t)) return Vec3::Zero();
        const double w = omega_at(t);
        return {w * (w * x.x() + 2.0 * v.y()), w * (w * x.y() - 2.0 * v.x()), 0.0};
    }
    // A particle's velocity in the lab, given its position and velocity in the simulation frame.
    Vec3 lab_velocity(double t, const Vec3& x, const Vec3& v) const {
        if (mode_ == RotationMode::walls) return v;
        const double w = omega_at(t);
        return to_lab(t)(Vec3(v.x() - w * x.y(), v.y() + w * x.x(), v.z()));
    }
    // Velocity and spin relative to the drum (kinetic energy of the Letter).
    Vec3 relative_velocity(double t, const Vec3& x, const Vec3& v) const {
        return v - wall_velocity(t, x);
    }
    Vec3 relative_spin(double t, const Vec3& w) const { return w - wall_spin(t); }
    // Position in the drum's frame (centre of mass per species).
    Vec3 drum_position(double t, const Vec3& x) const { return to_drum(t)(x); }

  private:
    double omega_, gravity_;
    RotationMode mode_;
};

}  // namespace peptkit::sim
