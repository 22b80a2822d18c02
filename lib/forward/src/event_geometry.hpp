// EventGeometry: what the event loop needs from a scanner geometry, as a C++20 concept.
//
// The event loop (event_loop.hpp) is written once, as the template EngineFor<G>, and compiled
// once for each geometry G in event_loop.cpp; the direction samplers (direction_sampler.hpp)
// are templated the same way. Everything they ask of G is listed here, so that a geometry
// missing a function, or with one of another signature, is refused where it is instantiated
// with the name of the requirement it fails, not deep inside the loop. For a photon leaving
// point a (mm, scanner frame) in unit direction d (geometry.hpp documents each function):
//   crystal()                        the detectors' crystal (thickness, mu, recorded depth);
//   enter(a, d, entry)               where it crosses a front face, which detector, the crystal
//                                    path behind the face (PhotonEntry); false if it misses;
//   path_to_depth(entry, d, depth)   the path from the entry to `depth` behind the face (mm);
//   record(entry, d, l, b1, b2, out) the recorded position of an interaction at path l past
//                                    the entry, blurred by (b1, b2) mm across the face; false
//                                    if off the active area;
//   band(box, margin)                a DirectionBand of |cos theta| holding every direction in
//                                    which a photon from the box can be recorded;
//   max_path(band)                   an upper bound of the crystal path in the band (mm);
//   may_record(p, d, lateral)        a cheap necessary condition of recording;
//   scatter_path_bound(q, db, m)     a bound of the crystal path of a scattered partner (mm,
//                                    infinite if none is known);
//   distance_to_surface(a, d)        the free path to the detectors' inner surface (mm);
//   face_cos(entry, d)               cos of the angle to the face's normal at the entry (the
//                                    slant path through the covers);
//   random_endpoint(head, rng)       a uniform point of an active area at the recorded depth,
//                                    from a stream of core/random.hpp (the fallback of the
//                                    randoms' singles endpoints);
//   heads()                          the number of detectors counted apart (2: flat heads, the
//                                    random endpoints on 0 and 1; 1: a ring, both on 0);
//   G::valid_pair(head1, head2)      whether the coincidence logic pairs two detectors.
// The loop keeps a copy of the geometry (copy-constructible), and the class is final: every one
// of these calls, crystal() included (also a virtual of Geometry), is then resolved at compile
// time and inlined, so the loop compiles to straight-line code for each geometry.
//
// A new geometry is a final class deriving from Geometry that satisfies this concept, listed
// with the others in event_loop.cpp (its explicit instantiation and its make_engine(), a
// one-line function), and one entry in the scanner table (scanner_table.cpp: name,
// description, the options that apply, how to build the geometry and its calibration
// reference). A sampler faster than the band sampler, which serves every geometry, may be
// added by specialising SamplerFor (direction_sampler.hpp). The same pattern, a concept
// stating the interface and a loop written once over the types satisfying it, is the one the
// DEM's contact laws and walls are to follow.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <type_traits>

#include "peptkit/core/random.hpp"
#include "peptkit/forward/detection.hpp"
#include "peptkit/forward/emission.hpp"
#include "peptkit/forward/geometry.hpp"

namespace peptkit::forward {

template <class G>
concept EventGeometry = std::is_final_v<G> && std::copy_constructible<G> &&
    requires(const G& g, const Eigen::Vector3d& a, const Eigen::Vector3d& d, PhotonEntry& entry,
             const PhotonEntry& e, const Box3& box, const DirectionBand& band, double x, int head,
             core::Rng& rng, Eigen::Vector3d& out) {
    { g.crystal() } -> std::same_as<const Crystal&>;
    { g.enter(a, d, entry) } -> std::same_as<bool>;
    { g.path_to_depth(e, d, x) } -> std::same_as<double>;
    { g.record(e, d, x, x, x, out) } -> std::same_as<bool>;
    { g.band(box, x) } -> std::same_as<DirectionBand>;
    { g.max_path(band) } -> std::same_as<double>;
    { g.may_record(a, d, x) } -> std::same_as<bool>;
    { g.scatter_path_bound(a, d, x) } -> std::same_as<double>;
    { g.distance_to_surface(a, d) } -> std::same_as<double>;
    { g.face_cos(e, d) } -> std::same_as<double>;
    { g.random_endpoint(head, rng) } -> std::same_as<Eigen::Vector3d>;
    { g.heads() } -> std::same_as<int>;
    { G::valid_pair(head, head) } -> std::same_as<bool>;
};

static_assert(EventGeometry<ParallelPlates>);
static_assert(EventGeometry<Cylinder>);

}  // namespace peptkit::forward
