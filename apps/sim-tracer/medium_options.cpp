#include "medium_options.hpp"

#include "peptkit/app/parsed_by.hpp"
#include "peptkit/core/error.hpp"
#include "peptkit/forward/material.hpp"

namespace peptkit::sim_tracer {

void add_medium_options(CLI::App& app, MediumOptions& o) {
    app.add_option(
           "--medium", o.regions,
           "a region of the object around the tracer, in the track's frame (mm; placed as the "
           "track): cylinder:radius=R,length=L,material=M[,fill=F][,axis=x|y|z|AX:AY:AZ]"
           "[,centre=X:Y:Z] or box:size=WX:WY:WZ,material=M[,fill=F][,centre=X:Y:Z]; M one of " +
               forward::material_names() +
               "; repeat for several regions (a later one wins where they overlap). Photons are "
               "attenuated and Compton-scattered in it; without one there is no object scatter")
        ->allow_extra_args(false)
        ->type_name("SPEC")
        ->check(app::parsed_by([](const std::string& s) { return forward::parse_medium_region(s); },
                               "SPEC"));
    app.add_option("--covers", o.covers,
                   "covers of the detector faces, MATERIAL:THICKNESS_MM (e.g. aluminium:1): "
                   "they attenuate photons entering the crystals")
        ->type_name("MATERIAL:MM")
        ->check(app::parsed_by([](const std::string& s) { return forward::parse_head_covers(s); },
                               "MATERIAL:MM"));
}

forward::Medium medium(const MediumOptions& o, const forward::Placement& placement,
                       const Eigen::Vector3d& fov_centre) {
    forward::Medium m;
    for (const std::string& s : o.regions) m.regions.push_back(forward::parse_medium_region(s));
    if (o.covers) m.covers = forward::parse_head_covers(*o.covers);
    m.validate();
    return m.placed(placement, fov_centre);
}

}  // namespace peptkit::sim_tracer
