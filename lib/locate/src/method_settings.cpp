#include "peptkit/locate/method_settings.hpp"

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"

namespace peptkit::locate {

Settings birmingham_settings(const BirminghamOptions& o) {
    return {{"method", "Birmingham (Parker et al. 1993)"},
            {"sample size", std::to_string(o.sample_size)},
            {"overlap", std::to_string(o.overlap)},
            {"fopt", core::format_g(o.fopt, 17)}};
}

namespace {

std::string pass_text(const ClusterPassOptions& p) {
    std::string v = "true fraction " + core::format_g(p.true_fraction, 17);
    if (p.min_cluster_size) v += ", min cluster size " + std::to_string(*p.min_cluster_size);
    if (p.min_samples) v += ", min samples " + std::to_string(*p.min_samples);
    return v;
}

std::string separation_text(const PeptMlOptions& o) {
    switch (o.separation) {
        case Separation::velocity:
            return "velocity: cut distance " + core::format_g(o.linking.cut_distance, 17) +
                   " mm, fit time " + core::format_g(o.linking.fit_time, 17) + " ms, min track " +
                   std::to_string(o.linking.min_trajectory_size) + ", max time interval " +
                   core::format_g(o.linking.max_time_interval, 17) + " ms";
        case Separation::segregate:
            return "segregate: window " + std::to_string(o.segregate.window) + ", cut distance " +
                   core::format_g(o.segregate.cut_distance, 17) + " mm, min track " +
                   std::to_string(o.segregate.min_trajectory_size) + ", max time interval " +
                   core::format_g(o.segregate.max_time_interval, 17) + " ms";
        case Separation::none:
            break;
    }
    return "none";
}

}  // namespace

Settings pept_ml_settings(const PeptMlOptions& given) {
    const PeptMlOptions o = given.resolved();
    Settings s{{"method", "PEPT-ML (Nicusan & Windows-Yule 2020)"},
               {"max tracers", std::to_string(o.max_tracers)},
               {"sample size", std::to_string(o.sample_size)},
               {"overlap", std::to_string(o.overlap)},
               {"max distance", core::format_g(o.cutpoints.max_distance, 17) + " mm"}};
    if (o.cutpoints.cutoffs) {
        const CutoffBox& b = *o.cutpoints.cutoffs;
        std::string v;
        for (int a = 0; a < 3; ++a) {
            v += (a ? ", " : "") + core::format_g(b.min[a], 17) + " to " +
                 core::format_g(b.max[a], 17);
        }
        s.emplace_back("cutoffs", v + " mm");
    }
    s.emplace_back("first pass", pass_text(o.first));
    if (o.second.enabled) {
        s.emplace_back("second pass", pass_text(o.second.cluster));
        s.emplace_back("second pass window", std::to_string(o.second.window) + ", overlap " +
                                                 std::to_string(o.second.overlap));
    } else {
        s.emplace_back("second pass", "off");
    }
    s.emplace_back("separation", separation_text(o));
    return s;
}

const std::vector<std::string>& separation_names() {
    static const std::vector<std::string> names{"velocity", "segregate", "none"};
    return names;
}

Separation separation_named(const std::string& name) {
    if (name == "velocity") return Separation::velocity;
    if (name == "segregate") return Separation::segregate;
    if (name == "none") return Separation::none;
    throw core::ParameterError("unknown separation '" + name + "' (velocity, segregate or none)");
}

void set_separation_limits(PeptMlOptions& o, const SeparationLimits& limits) {
    o.linking.cut_distance = o.segregate.cut_distance = limits.cut_distance;
    o.linking.min_trajectory_size = o.segregate.min_trajectory_size = limits.min_track;
    o.linking.max_time_interval = o.segregate.max_time_interval = limits.max_time_interval;
}

}  // namespace peptkit::locate
