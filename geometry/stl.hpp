#pragma once
// STL input and output, ASCII and binary (read by CGAL's reader inside geometry/).
#include <string>

#include "geometry/mesh.hpp"

namespace soilbin {

// Reads an STL file (ASCII or binary), merges coincident vertices, multiplies coordinates by
// `to_metres` (0.001 for a file in millimetres). Throws GeometryError naming the file when it
// cannot be opened or parsed, is empty, or holds non-finite coordinates.
TriangleMesh read_stl(const std::string& path, double to_metres = 1.0);

// Writes atomically (temporary file, then rename). Binary STL stores single-precision floats.
void write_stl(const std::string& path, const TriangleMesh& mesh, bool binary = true);

}  // namespace soilbin
