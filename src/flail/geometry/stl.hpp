#pragma once
// STL input and output (binary and ASCII), as CAD programs export machine parts.
//
// Format (the 3D Systems "StereoLithography Interface Specification", 1989; the de-facto
// rules every exporter follows):
//   binary: 80-byte header, uint32 facet count, then per facet 12 little-endian float32
//           (normal, vertex 1, 2, 3) and a uint16 attribute: 84 + 50 n bytes in all;
//   ASCII:  solid NAME / facet normal nx ny nz / outer loop / vertex x y z (x3) / endloop /
//           endfacet ... endsolid NAME.
// The facet normal stored in the file is ignored: the orientation comes from the vertex order
// (right-hand rule), which is what the specification defines as authoritative.
//
// Detection: a binary file may begin with "solid" (several exporters write it in the header),
// so the file is binary when its size is exactly 84 + 50 n for the n in its header, or when
// it does not begin with "solid", or when its bytes after the header are not printable text;
// otherwise it is ASCII.
//
// Refusals (InputError, exit code 2), each message naming the file and, where there is one,
// the facet (counted from 0) and for ASCII the line: unreadable file, binary file shorter
// than its header's facet count says, ASCII facet with a missing or non-numeric value or a
// missing keyword, NaN or infinite coordinates, coordinates beyond 1000 km (after scaling),
// zero-area facets, no facets at all.
#include <filesystem>
#include <string_view>

#include "flail/geometry/mesh.hpp"

namespace flail::geometry {

struct StlReadOptions {
  // Metres per file unit: 1 for files in m, 0.001 for mm, 0.0254 for inches. Applied to every
  // coordinate on read (in double precision after the float32 of a binary file).
  double unit_scale = 1.0;
  // Vertices closer than this after scaling are welded into one (m). STL stores each facet's
  // corners separately; welding recovers the shared vertices that edge adjacency needs.
  // Exporters write a shared corner with identical digits, so the tolerance only has to
  // absorb rounding; 1e-9 m is far below any particle or CAD feature size.
  double weld_tolerance = 1e-9;
  MaterialIndex material = 0;
};

enum class StlFormat { binary, ascii };

// Reads, scales, checks and welds. The mesh is named after the file's stem. The facet order
// of the file is kept, so triangle t is facet t of the file.
TriangleMesh read_stl(const std::filesystem::path& file, const StlReadOptions& options = {});
// The same on bytes already in memory; `file` names them in messages and names the mesh.
TriangleMesh parse_stl(std::string_view data, const std::filesystem::path& file, const StlReadOptions& options = {});

// Writes the mesh's triangles, coordinates divided by unit_scale (metres per file unit, as for
// reading). Binary stores float32 (exact for float-representable coordinates); ASCII prints
// the shortest decimal that reads back as the same double, so an ASCII round trip is exact.
// Throws InputError if the file cannot be written.
void write_stl(const TriangleMesh& mesh, const std::filesystem::path& file, StlFormat format = StlFormat::binary, double unit_scale = 1.0);

}  // namespace flail::geometry
