// Constrained tetrahedralization of a closed surface with TetGen 1.5, run in
// a contained child process (robust/contained_process.h): TetGen's crashes,
// aborts, hangs and memory blow-ups become Errors.
#pragma once
#include <string>

#include "kernel/result.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"
#include "robust/contained_process.h"

namespace hexgap {

struct TetgenOptions {
  double max_edge = 0;            // target edge length; 0 = no volume bound
  double radius_edge = 1.5;       // TetGen -q quality bound (radius-edge ratio)
  bool preserve_boundary = true;  // -Y: no Steiner point on the boundary
  ContainmentLimits limits;
};

struct TetgenResult {
  TetMesh mesh;          // input points first, in input order
  std::string switches;  // the TetGen command line used
};

// Precondition (checked by the caller with the exact input checks; the child
// is the safety net): `surface` is a closed, oriented 2-manifold without
// self-intersection. Postconditions, checked here exactly: every input point
// kept at its index; with preserve_boundary, the boundary of the result is the
// input surface (each quad as two triangles on its four vertices); every tet
// positive.
// When the failure is a Steiner point on the boundary despite -Y, and
// `boundary_steiner` is given, it receives those points (where TetGen could
// not recover the surface: the caller may change the surface there).
// `interior` (optional): isolated points for TetGen, vertices of the result
// where they lie strictly inside. Only the surface's points keep their
// indices: TetGen drops interior points that fall outside, and the others
// follow the surface's points in no promised order. One on the boundary is
// an error.
Result<TetgenResult> tetrahedralize_surface(const PolySurface& surface, const TetgenOptions& options,
                                            std::vector<Vec3>* boundary_steiner = nullptr,
                                            const std::vector<Vec3>* interior = nullptr);

// TetGen's tets (input points first) split into regions by the input
// facets: tets sharing a face that is not on a facet are in one region
// (exact, combinatorial; TetGen's own region numbers are not used). The
// result holds the tets of the regions behind the facets' outward side
// (exact orient3d), with tet_refs 0. Errors: a face of more than two tets, a
// region with facets on both its sides, a region touching no facet, no tet
// left.
Result<TetMesh> keep_material_regions(TetMesh tets, const PolySurface& surface);

// The raw contained call, without the postcondition checks: for tests of the
// containment itself (inputs that make TetGen crash).
Result<TetMesh> run_tetgen_contained(const PolySurface& surface, const std::string& switches,
                                     const ContainmentLimits& limits);

}  // namespace hexgap
