// Tracer paths handed on in pieces, so that a recording of any length is binned with bounded
// memory: the readers of tracer inputs (tracer_input_formats.hpp) give their paths to a sink,
// which asks for long paths to be cut into pieces of a fixed number of segments, or takes them
// whole.
//
// A piece holds the samples of its own segments and, on each side where its path goes on,
// `context` samples of the neighbouring pieces: the velocity fit's windows (velocity_fit.hpp)
// of its own samples then lie inside it, so that each of them gets the velocity it gets in the
// whole path, bit for bit (with context >= window - 1: a window reaches h = (window - 1) / 2
// samples to each side, and the last piece of a path, holding at least `context` + 1 samples,
// is never shorter than the window). Pieces of a path come in order; segment s0 of the whole
// path starts a piece only when s0 is a multiple of `segments` (so the binning's blocks of
// segments, bin_paths.hpp, fall where they fall in the whole path, and its sums are the same).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "peptkit/fields/tracer_path.hpp"

namespace peptkit::fields {

struct PathPiece {
    TracerPath path;  // the piece's samples (and its context's)
    // Its own segments, [begin, end) of path (segment i joins samples i and i + 1); the samples
    // before begin and after end are context only. A whole path: begin 0, end size() - 1.
    std::size_t begin = 0, end = 0;
    std::size_t first_sample = 0;  // the whole path's index of path's sample 0
    bool path_start = true;        // the piece starts its path (no context before it)
    bool path_end = true;          // the piece ends its path (no context after it)

    bool whole() const { return path_start && path_end; }
};

// How long paths are cut: pieces of `segments` segments with `context` samples on each side;
// segments 0 means whole paths only.
struct PieceSize {
    std::size_t segments = 0;
    std::size_t context = 0;
};

// Where paths go: a sink takes pieces, of its pieces() or whole.
class PathSink {
  public:
    virtual ~PathSink() = default;
    virtual PieceSize pieces() const { return {}; }
    virtual void take(PathPiece&& piece) = 0;
};

// Whole paths appended to a vector (a sink that takes no pieces).
class CollectPaths final : public PathSink {
  public:
    explicit CollectPaths(std::vector<TracerPath>& out) : out_(out) {}
    void take(PathPiece&& piece) override { out_.push_back(std::move(piece.path)); }

  private:
    std::vector<TracerPath>& out_;
};

// A whole path as a piece.
inline PathPiece whole_piece(TracerPath&& path) {
    PathPiece p;
    p.end = path.empty() ? 0 : path.size() - 1;
    p.path = std::move(path);
    return p;
}

}  // namespace peptkit::fields
