// What a run of a scenario records, as plain data: the intervals between tracer records,
// all-particle snapshots and observables (scenario key [output], docs/scenarios.md; the file's
// layout in docs/formats.md). Units: s, each interval at least one time step.
#pragma once

namespace peptkit::sim {

struct OutputSpec {
    double tracer_interval = 1e-3;      // s
    double snapshot_interval = 0.05;    // s, 0: none
    double observable_interval = 5e-3;  // s

    bool operator==(const OutputSpec&) const = default;
};

}  // namespace peptkit::sim
