#pragma once
// A tool as the soil ahead of it meets it: its outline projected along the travel (x) onto the
// plane across it (y, z), below the soil's surface. Draft goes first with this area, so it is
// how tools of different shapes are compared per unit of what they push (docs/fidelity.md).
#include <vector>

#include "geometry/mesh.hpp"

namespace soilbin {

struct FrontalProfile {
  double cell = 0.0;     // side of the raster's square cells (m)
  double band = 0.0;     // height of a band of width_by_band (m)
  double area = 0.0;     // projected area below the surface (m2)
  double deepest = 0.0;  // depth of the tool's lowest point below the surface (m), 0 if above it
  // The widest row of the outline in each band, from the surface down (m): the occupied width,
  // so that two wings with a gap between them count as their own widths.
  std::vector<double> width_by_band;
};

// Rasterises the mesh's projection in square cells of side `cell`; a cell counts when its centre
// lies in a projected triangle and below `surface_z`. The area is exact to about a cell along
// the outline's length.
FrontalProfile frontal_profile(const TriangleMesh& mesh, double surface_z, double cell = 0.001,
                               double band = 0.05);

}  // namespace soilbin
