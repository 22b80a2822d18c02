#include "peptkit/sim/bed_filling.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "peptkit/core/error.hpp"
#include "peptkit/core/number_format.hpp"
#include "peptkit/core/random.hpp"
#include "peptkit/sim/streams.hpp"

namespace peptkit::sim {

namespace {

struct Lattice {
    double spacing = 0.0;
    std::vector<Vec3> sites;
};

Lattice lattice_sites(double spacing, const Vec3& lo, const Vec3& hi, double period,
                      const std::function<bool(const Vec3&, double)>& fits) {
    Lattice l;
    l.spacing = spacing;
    const Vec3 extent = hi - lo;
    int count[3];
    double step[3];
    for (int a = 0; a < 3; ++a) {
        count[a] = std::max(0, static_cast<int>(std::floor(extent[a] / spacing)));
        step[a] = spacing;
    }
    if (period > 0.0) {
        // A whole number of layers over the period, so the layers also fit across the seam.
        count[2] = std::max(0, static_cast<int>(std::floor(period / spacing)));
        step[2] = count[2] > 0 ? period / count[2] : spacing;
    }
    for (int a = 0; a < 3; ++a) {
        if (count[a] == 0) return l;
    }
    Vec3 origin;
    for (int a = 0; a < 3; ++a) origin[a] = lo[a] + 0.5 * (extent[a] - (count[a] - 1) * step[a]);
    if (period > 0.0) origin[2] = 0.5 * step[2];
    for (int k = 0; k < count[2]; ++k) {
        for (int j = 0; j < count[1]; ++j) {
            for (int i = 0; i < count[0]; ++i) {
                const Vec3 c = origin + Vec3(i * step[0], j * step[1], k * step[2]);
                if (fits(c, 0.5 * spacing)) l.sites.push_back(c);
            }
        }
    }
    return l;
}

}  // namespace

BedFilling fill_bed(const Scenario& s, const std::vector<std::int64_t>& counts,
                    const Vec3& bounds_min, const Vec3& bounds_max, double period,
                    const std::function<bool(const Vec3&, double)>& fits) {
    const auto& species = s.particles.species;
    if (counts.size() != species.size())
        throw core::ParameterError("fill_bed: one count per species");
    const std::int64_t total = std::accumulate(counts.begin(), counts.end(), std::int64_t{0});
    double d_max = 0.0;
    for (const SpeciesSpec& sp : species) d_max = std::max(d_max, sp.diameter * (1 + sp.spread));
    const double full_spacing = 1.02 * d_max;

    Lattice lattice = lattice_sites(full_spacing, bounds_min, bounds_max, period, fits);
    double spacing = full_spacing;
    while (static_cast<std::int64_t>(lattice.sites.size()) < total) {
        spacing *= 0.97;
        if (spacing < 0.5 * full_spacing) {
            throw core::ParameterError(
                s.source_path + ": the drum cannot hold " + std::to_string(total) + " particles (" +
                std::to_string(lattice.sites.size()) +
                " places at half their size): lower particles.fill or the counts");
        }
        lattice = lattice_sites(spacing, bounds_min, bounds_max, period, fits);
    }

    // Which sites: the first `total` of a seeded shuffle, back in lattice order.
    const std::uint64_t seed = s.run.seed;
    std::vector<std::size_t> order(lattice.sites.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    core::Rng site_rng(seed, Stream::sites, 0);
    for (std::size_t i = 0; i < static_cast<std::size_t>(total); ++i) {
        const std::size_t k = i + static_cast<std::size_t>(site_rng.uniform() *
                                                           static_cast<double>(order.size() - i));
        std::swap(order[i], order[std::min(k, order.size() - 1)]);
    }
    order.resize(static_cast<std::size_t>(total));
    std::sort(order.begin(), order.end());

    // Which species where: a seeded shuffle of the labels.
    std::vector<std::int32_t> label;
    for (std::size_t sp = 0; sp < counts.size(); ++sp) {
        label.insert(label.end(), static_cast<std::size_t>(counts[sp]),
                     static_cast<std::int32_t>(sp));
    }
    core::Rng species_rng(seed, Stream::species, 0);
    for (std::size_t i = label.size(); i > 1; --i) {
        const auto k = static_cast<std::size_t>(species_rng.uniform() * static_cast<double>(i));
        std::swap(label[i - 1], label[std::min(k, i - 1)]);
    }

    BedFilling bed;
    bed.start_scale = spacing / full_spacing;
    Particles& p = bed.particles;
    p.resize(static_cast<std::size_t>(total));
    bed.final_radius.resize(total);
    core::Rng diameter_rng(seed, Stream::diameter, 0);
    core::Rng jitter_rng(seed, Stream::jitter, 0);
    for (std::size_t i = 0; i < static_cast<std::size_t>(total); ++i) {
        const SpeciesSpec& sp = species[static_cast<std::size_t>(label[i])];
        const double d = sp.diameter * (1.0 + sp.spread * (2.0 * diameter_rng.uniform() - 1.0));
        p.set_sphere(i, 0.5 * d, s.particles.density);
        const auto k = static_cast<Eigen::Index>(i);
        bed.final_radius[k] = 0.5 * d;
        p.radius[k] = 0.5 * d * bed.start_scale;
        p.species[i] = label[i];
        const double slack = 0.5 * spacing - p.radius[k];
        Vec3 c = lattice.sites[order[i]];
        for (int a = 0; a < 3; ++a) c[a] += slack * (2.0 * jitter_rng.uniform() - 1.0) * 0.9;
        p.position.col(k) = c;
    }
    // The tracers: a seeded sample of each species' particles without replacement (a partial
    // shuffle), so that they start anywhere in the bed, not where the lattice begins (against
    // one end wall), then sorted.
    core::Rng tracer_rng(seed, Stream::tracers, 0);
    for (std::size_t sp = 0; sp < species.size(); ++sp) {
        std::vector<std::int64_t> members;
        for (std::size_t i = 0; i < label.size(); ++i)
            if (label[i] == static_cast<std::int32_t>(sp))
                members.push_back(static_cast<std::int64_t>(i));
        const std::size_t want =
            std::min(members.size(), static_cast<std::size_t>(std::max(0, species[sp].tracers)));
        for (std::size_t k = 0; k < want; ++k) {
            const std::size_t left = members.size() - k;
            const auto pick =
                k +
                std::min(static_cast<std::size_t>(tracer_rng.uniform() * static_cast<double>(left)),
                         left - 1);
            std::swap(members[k], members[pick]);
        }
        std::sort(members.begin(), members.begin() + static_cast<std::ptrdiff_t>(want));
        bed.tracers.insert(bed.tracers.end(), members.begin(),
                           members.begin() + static_cast<std::ptrdiff_t>(want));
    }
    return bed;
}

}  // namespace peptkit::sim
