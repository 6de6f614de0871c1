# algorithms/: one folder per pipeline stage, and the pipeline.
add_library(hexgap_algorithms STATIC
  models/builtin_part.cpp
  boundary/restrict.cpp
  boundary/imprint.cpp
  boundary/paint_charts.cpp
  boundary/simplify.cpp
  boundary/hausdorff_screen.cpp
  hexes/extract_hexes.cpp
  hexes/boundary_contact.cpp
  hexes/push_to_boundary.cpp
  hexes/void_conflicts.cpp
  hexes/hex_shape.cpp
  hexes/shape_repair.cpp
  parameterization/axis_aligned.cpp
  solvers/conjugate_gradient.cpp
  solvers/lbfgs.cpp
  solvers/aggregation_multigrid.cpp
  frame_field/frame_basis.cpp
  frame_field/frame_field.cpp
  frame_field/frame_optimise.cpp
  parameterization/frame_aligned.cpp
  parameterization/untangle.cpp
  parameterization/param_measures.cpp
  parameterization/pgp.cpp
  parameterization/transitions.cpp
  void/void_boundary.cpp
  void/void_surface.cpp
  fill/tetgen_fill.cpp
  fill/pyramids.cpp
  fill/lattice_points.cpp
  fill/recombine.cpp
  fill/absorb_recombined.cpp
  fill/void_optimise.cpp
  fill/star_placement.cpp
  fill/void_leftovers.cpp
  fill/boundary_peel.cpp
  tetrahedralize/tetgen_contained.cpp
  tetrahedralize/bridge_split.cpp
  pipeline/mesh_options.cpp
  pipeline/events.cpp
  pipeline/stage_clock.cpp
  pipeline/output_measures.cpp
  pipeline/parameterization_sources.cpp
  pipeline/void_fill_rounds.cpp
  pipeline/hexes_and_fill.cpp
  pipeline/hex_dominant.cpp
  pipeline/auto_parameterization.cpp
  pipeline/mesh_pipeline.cpp
  pipeline/feature_alignment.cpp
)
target_link_libraries(hexgap_algorithms PUBLIC hexgap_robust hexgap_kernel PRIVATE hexgap_tetgen CGAL::CGAL Eigen3::Eigen TBB::tbb hexgap_warnings)
# Eigen's conjugate gradients multiply by the matrix on every core when
# OpenMP is on (only this file uses it; the rest of the library uses TBB).
# Optional: g++ has it (libgomp); Debian's clang, used by the fuzz builds,
# needs libomp-dev, without which the solves are serial and give the same result.
find_package(OpenMP COMPONENTS CXX)
if(OpenMP_CXX_FOUND)
  set_source_files_properties(solvers/conjugate_gradient.cpp solvers/aggregation_multigrid.cpp PROPERTIES COMPILE_OPTIONS "${OpenMP_CXX_FLAGS}")
  target_link_libraries(hexgap_algorithms PRIVATE OpenMP::OpenMP_CXX)
endif()
