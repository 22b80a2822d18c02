// The inclination of a drum's flowing layer, from a map's x-y projection (the drum's axis along
// z, gravity along -y: the simulation's lab frame, or a recording's drum frame with y up): the
// dynamic angle of repose that the Letter's velocity fields show.
//
// The flowing layer is the cells whose speed is at least `fraction` of the map's fast speed
// (the 99th percentile of the finite speeds, so that a few noisy cells do not set it). Its mean
// velocity is the occupancy-weighted mean of those cells' velocities, V = sum O_c v_c / sum O_c;
// the layer flows along the free surface, so the surface's inclination from the horizontal is
// the angle of V below the x axis: angle = atan2(-V_y, |V_x|) in degrees (positive when the
// layer descends), and `descends_towards_plus_x` says which way it goes down. None when no cell
// has a finite speed, or the mean velocity is zero.
// (The Letter: S. González et al., "Shaping Segregation: Convexity vs. concavity", the paper
// whose drums peptkit reproduces; docs/reproduction.md.)
#pragma once

#include <cstddef>
#include <optional>

#include "peptkit/fields/field_set.hpp"

namespace peptkit::fields {

struct FlowingLayer {
    double angle_deg = 0.0;  // the free surface's inclination from the horizontal
    bool descends_towards_plus_x = true;
    double mean_speed = 0.0;  // |V|, mm/ms
    std::size_t cells = 0;    // in the layer
};

// `xy` must be a projection along z (grid.shape[2] == 1) with velocities; ParameterError
// otherwise, or for a fraction outside (0, 1).
std::optional<FlowingLayer> flowing_layer(const FieldSet& xy, double fraction = 0.5);

}  // namespace peptkit::fields
