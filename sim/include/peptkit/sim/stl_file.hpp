// STL files (the stereolithography format of 3D Systems, 1989): a triangle soup, read into a
// TriangleMesh (triangle_mesh.hpp, corners welded) and written from one. Coordinates in metres
// as the DEM's scenario files say; STL itself carries no unit.
//
// Binary: an 80-byte header (ignored), a little-endian uint32 triangle count n, then n records
// of 50 bytes: the normal and the three corners as 12 little-endian IEEE floats, and a uint16
// "attribute byte count" (ignored). ASCII:
//     solid NAME
//       facet normal NX NY NZ
//         outer loop
//           vertex X Y Z      (three times)
//         endloop
//       endfacet
//     endsolid NAME
// keywords in any case, any whitespace between tokens, several solids one after another. The
// stored normals are ignored: a triangle's normal is that of its corners' order (counter-
// clockwise seen from outside).
//
// Which one: a file of exactly 84 + 50 n bytes (n read at byte 80) is binary, even if its header
// begins with "solid" (many exporters write that); otherwise a file beginning with "solid"
// (after blanks) and holding no NUL byte is ASCII; otherwise it is a binary file of the wrong
// size (an error: cut short, or longer than its count says).
//
// Errors are InputError: "FILE: byte OFFSET: ..." for binary (the offset of the record or value
// at fault), "FILE:LINE: ..." for ASCII, for a truncated file, a bad token, a non-finite
// coordinate, a degenerate triangle, or no triangle at all.
#pragma once

#include <string>
#include <string_view>

#include "peptkit/sim/triangle_mesh.hpp"

namespace peptkit::sim {

enum class StlEncoding { binary, ascii };

// Reads an STL file (binary or ASCII, detected as above).
TriangleMesh read_stl(const std::string& path);
// The same from the file's bytes; `path` names it in messages and in the mesh's source().
TriangleMesh parse_stl(std::string_view bytes, const std::string& path);

// Writes the mesh atomically (a temporary name renamed when complete). Binary: single-precision
// coordinates as the format has them (a mesh in doubles reads back rounded to floats) and a
// header beginning "peptkit", not "solid". ASCII: coordinates in the shortest form that reads
// back to the same double. A provenance text, when given, goes into a file beside it
// (PATH.provenance.txt for PATH.stl: STL has no place for it; core's provenance.hpp), written and
// renamed with it. Throws OutputError if it cannot write, ParameterError for a coordinate beyond
// the float range (binary).
void write_stl(const std::string& path, const TriangleMesh& mesh,
               StlEncoding encoding = StlEncoding::binary, const std::string& provenance = {});

}  // namespace peptkit::sim
