#include "peptkit/sim_figures/validation_charts.hpp"

#include <utility>

#include "peptkit/sim/normal_contact_solution.hpp"

namespace peptkit::sim_figures {

namespace {

// Every `every`-th point of a series from `first`, scaled, as markers only.
plot::Series markers(std::string label, const std::vector<double>& t, const std::vector<double>& y,
                     std::size_t every, std::size_t first, double tx, double ty) {
    plot::Series s{std::move(label), {}, {}, false, true};
    for (std::size_t k = first; k < t.size(); k += every) {
        s.x.push_back(t[k] * tx);
        s.y.push_back(y[k] * ty);
    }
    return s;
}

plot::Series line(std::string label, std::vector<double> x, std::vector<double> y) {
    return plot::Series{std::move(label), std::move(x), std::move(y), true, false};
}

// A closed form drawn as a line through `points` times over [t0, t1].
template <class F>
plot::Series curve(std::string label, double t0, double t1, int points, double tx, F f) {
    std::vector<double> x, y;
    for (int k = 0; k <= points; ++k) {
        const double t = t0 + (t1 - t0) * k / points;
        x.push_back(t * tx);
        y.push_back(f(t));
    }
    return line(std::move(label), std::move(x), std::move(y));
}

}  // namespace

std::vector<NamedChart> validation_charts(const sim::DemValidation& v) {
    std::vector<NamedChart> out;
    const double us = 1e6, ms = 1e3;
    const sim::NormalContactSolution osc(v.bounce_contact_time, v.bounce_restitution,
                                         v.bounce_speed);
    const double t_end = v.overlap_box.t.empty() ? v.bounce_contact_time : v.overlap_box.t.back();
    {
        plot::Chart c;
        c.title = "Bounce at 1 m/s, e = 0.8, t_c = 100 us: overlap against the closed form";
        c.x.label = "time from the first touch (us)";
        c.y.label = "overlap delta (um)";
        c.y.min = 0.0;
        c.add(curve("closed form v0/w exp(-eta t) sin(w t)", 0.0, t_end, 240, us,
                    [&](double t) { return osc.overlap(t) * us; }));
        c.add(markers("box floor", v.overlap_box.t, v.overlap_box.simulated, 60, 0, us, us));
        c.add(markers("pentagon face (analytic drum)", v.overlap_pentagon.t,
                      v.overlap_pentagon.simulated, 60, 20, us, us));
        c.add(markers("pentagon face (mesh)", v.overlap_mesh.t, v.overlap_mesh.simulated, 60, 40,
                      us, us));
        out.push_back({"dem-bounce-overlap.png", std::move(c)});
    }
    {
        plot::Chart c;
        c.title = "Bounce at 1 m/s, e = 0.8: normal force, clipped at zero (leaves at t* < t_c)";
        c.x.label = "time from the first touch (us)";
        c.y.label = "normal force f_n (N)";
        c.y.min = 0.0;
        const double mass = v.sphere_mass;
        c.add(curve("closed form m max(0, K delta + G delta')", 0.0, t_end, 240, us,
                    [&](double t) { return mass * osc.force_per_mass(t); }));
        c.add(markers("box floor", v.force_box.t, v.force_box.simulated, 25, 0, us, 1.0));
        out.push_back({"dem-bounce-force.png", std::move(c)});
    }
    {
        plot::Chart c;
        c.title = "Rebound speed ratio against the restitution e (1 m/s, t_c = 100 us)";
        c.x.label = "restitution e";
        c.y.label = "rebound speed / impact speed";
        c.x.min = 0.0;
        c.x.max = 1.05;
        c.y.min = 0.0;
        c.y.max = 1.05;
        c.add(line("closed form -delta'(t*) / v0", v.closed_form_e, v.closed_form_ratio));
        c.add(line("e (the force left unclipped)", {0.0, 1.0}, {0.0, 1.0}));
        c.add(markers("box floor", v.restitution, v.ratio_box, 1, 0, 1.0, 1.0));
        c.add(markers("pentagon face (analytic drum)", v.restitution, v.ratio_pentagon, 1, 0, 1.0,
                      1.0));
        c.add(markers("pentagon face (mesh)", v.restitution, v.ratio_mesh, 1, 0, 1.0, 1.0));
        out.push_back({"dem-restitution.png", std::move(c)});
    }
    {
        plot::Chart c;
        c.title = "Sliding to rolling: v0 = 0.5 m/s, mu = 0.3; they meet at 5/7 v0";
        c.x.label = "time (ms)";
        c.y.label = "speed (m/s)";
        c.y.min = 0.0;
        const double t1 = v.rolling_v.t.empty() ? 0.1 : v.rolling_v.t.back();
        const double t_roll = v.rolling_time, v0 = v.rolling_v0;
        c.add(
            line("v0 - mu g t", {0.0, t_roll * ms, t1 * ms}, {v0, 5.0 / 7.0 * v0, 5.0 / 7.0 * v0}));
        c.add(
            line("5/2 mu g t", {0.0, t_roll * ms, t1 * ms}, {0.0, 5.0 / 7.0 * v0, 5.0 / 7.0 * v0}));
        c.add(markers("v, simulated", v.rolling_v.t, v.rolling_v.simulated, 12, 0, ms, 1.0));
        c.add(markers("w r, simulated", v.rolling_wr.t, v.rolling_wr.simulated, 12, 6, ms, 1.0));
        out.push_back({"dem-rolling.png", std::move(c)});
    }
    {
        plot::Chart c;
        c.title = "Elastic frictionless gas (200 spheres, e = 1, mu = 0, dt = t_c / 100)";
        c.x.label = "time (ms)";
        c.y.label = "(E - E0) / E0 (1e-6)";
        std::vector<double> t, y;
        for (std::size_t k = 0; k < v.energy.t.size(); ++k) {
            t.push_back(v.energy.t[k] * ms);
            y.push_back(v.energy.simulated[k] * 1e6);
        }
        c.add(plot::Series{"kinetic + spring energy, simulated", t, y, true, true});
        out.push_back({"dem-energy.png", std::move(c)});
    }
    {
        plot::Chart c;
        c.title = "Free fall from 0.5 m (dt = 10 us)";
        c.x.label = "time (s)";
        c.y.label = "height (m)";
        const double t1 = v.fall.t.empty() ? 0.3 : v.fall.t.back();
        c.add(curve("y0 - g t^2 / 2", 0.0, t1, 120, 1.0,
                    [&](double t) { return v.fall_height - 0.5 * v.gravity * t * t; }));
        c.add(markers("simulated", v.fall.t, v.fall.simulated, 1, 0, 1.0, 1.0));
        out.push_back({"dem-free-fall.png", std::move(c)});
    }
    {
        plot::Chart c;
        c.title = "Head-on collision of a 4 mm and a 2.5 mm bead, e = 0.8";
        c.x.label = "time (us)";
        c.y.label = "velocity along the line of centres (m/s)";
        c.add(line(
            "closed form, 4 mm bead",
            [&] {
                std::vector<double> t;
                for (double x : v.collision_first.t) t.push_back(x * us);
                return t;
            }(),
            v.collision_first.expected));
        c.add(line(
            "closed form, 2.5 mm bead",
            [&] {
                std::vector<double> t;
                for (double x : v.collision_second.t) t.push_back(x * us);
                return t;
            }(),
            v.collision_second.expected));
        c.add(markers("4 mm bead, simulated", v.collision_first.t, v.collision_first.simulated, 6,
                      0, us, 1.0));
        c.add(markers("2.5 mm bead, simulated", v.collision_second.t, v.collision_second.simulated,
                      6, 3, us, 1.0));
        out.push_back({"dem-collision.png", std::move(c)});
    }
    return out;
}

}  // namespace peptkit::sim_figures
