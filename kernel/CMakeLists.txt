# kernel/: numbers, exact predicates and plain mesh containers. No I/O, no algorithms.
# Built without -ffast-math: the predicates rely on IEEE semantics.
add_library(hexgap_kernel STATIC
  predicates.cpp
  contact.cpp
  distance.cpp
  param_predicates.cpp
  grid_map.cpp
  surface_distance.cpp
  hex_jacobian.cpp
  exact_point.cpp
  exact_volume.cpp
  cells.cpp
  tet_mesh.cpp
  surface.cpp
  cell_mesh.cpp
  quality.cpp
  progress.cpp
)
target_include_directories(hexgap_kernel PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(hexgap_kernel PUBLIC CGAL::CGAL PRIVATE hexgap_warnings)
target_compile_options(hexgap_kernel PRIVATE -fno-fast-math)
