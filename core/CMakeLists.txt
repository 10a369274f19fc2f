# The leaf every library stands on, header-only: vectors and indices, constants, hashing,
# binary I/O, atomic file writes, the thread-count-independent reductions. It includes
# nothing of ours.
add_library(soilbin_core INTERFACE)
soilbin_export_folder(soilbin_core INTERFACE core)
target_link_libraries(soilbin_core INTERFACE Eigen3::Eigen OpenMP::OpenMP_CXX)
