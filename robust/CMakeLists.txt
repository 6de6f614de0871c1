# robust/: checks that decide validity (surface topology, tet and cell mesh
# checks, exact self-intersection), contained child processes.
add_library(hexgap_robust STATIC
  surface_topology.cpp
  surface_checks.cpp
  self_intersection.cpp
  versioned_intersections.cpp
  tet_mesh_checks.cpp
  cell_mesh_checks.cpp
  quality_checks.cpp
  contained_process.cpp
  mesh_store.cpp
  tet_store.cpp
  restart_loop.cpp
  hausdorff.cpp
)
target_link_libraries(hexgap_robust PUBLIC hexgap_kernel PRIVATE CGAL::CGAL TBB::tbb hexgap_warnings)

# Reference implementations (CGAL's own algorithms), the oracles of tests and
# benchmarks; the pipeline never links them.
add_library(hexgap_reference STATIC reference/cgal_self_intersections.cpp reference/cgal_hausdorff.cpp)
target_link_libraries(hexgap_reference PUBLIC hexgap_kernel PRIVATE CGAL::CGAL hexgap_warnings)
