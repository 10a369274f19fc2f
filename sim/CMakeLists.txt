# The DEM engine. No CGAL and no GL header may be included here; it uses geometry's
# CGAL-free query API for tools.
add_library(soilbin_sim STATIC
  advance.cpp
  bed_builder.cpp
  bonds.cpp
  checkpoint.cpp
  dashpot_block.cpp
  dashpot_solve_avx2.cpp
  pair_force.cpp
  pair_force_avx2.cpp
  contact_list.cpp
  measure.cpp
  neighbor_grid.cpp
  renumber.cpp
  snapshot.cpp
  timestep.cpp
  tool_force.cpp
  walls.cpp
  world.cpp
)
soilbin_export_folder(soilbin_sim PUBLIC sim)
target_link_libraries(soilbin_sim PUBLIC soilbin_core soilbin_geometry)
