// §2 of the paper: a smooth frame field on a tet mesh (Ray et al. 2016).
//
// Frames live at the vertices as band-4 spherical harmonics (frame_basis.h).
// Boundary vertices are constrained: on a smooth part of the boundary to the
// frames with one axis along the normal (two free coefficients, the linear
// relaxation of the paper); on a sharp feature (incident boundary normals in
// two or more groups more than `feature_angle` apart) to the frame of its
// two normals, and on a feature curve tagged in the input (TetMesh::tags) to
// the frame with one axis along the normal and one along the curve. The
// smoothness energy, sum over mesh edges of |f_i - f_j|^2, is minimised by
// preconditioned conjugate gradients (Eigen, incomplete Cholesky), then every vertex
// is projected onto the nearest frame. The projected field is then improved
// on the frames themselves, which the relaxation alone cannot do (§7.2.1):
// by L-BFGS on a rotation per vertex (`lbfgs_iterations`, frame_optimise.h;
// the pipeline's default), or by local steps that each lower the energy
// (`nonlinear`, a Gauss-Seidel on the frame manifold, far slower to converge:
// docs/decisions/009-frame-field.md).
//
// Singular edges: interior edges around which the matchings between the
// frames of consecutive tets (the closest of the 24 cube rotations) do not
// compose to the identity. Floating point throughout: the field is an input
// of the parameterization, never a topological decision.
#pragma once
#include <array>
#include <vector>

#include "algorithms/frame_field/frame_basis.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct FrameFieldOptions {
  bool nonlinear = false;
  int nonlinear_sweeps = 10;
  // Between boundary normals: above it, a sharp feature. 60 measured better
  // than 35 on the shared organic models, whose coarse triangles made
  // hundreds of false features at 35 (630 of the bunny's 3,485 boundary
  // vertices; with the sweeps its share of volume in hexes 32.7% at 60).
  double feature_angle_degrees = 60;
  // A smooth boundary vertex whose incident triangles' normals spread more
  // than this many degrees from their mean is left free (no normal
  // constraint): on a coarsely faceted surface its "normal" is noise, and
  // constraining it pins singular edges to the boundary. 0: every boundary
  // vertex is constrained. Measured (docs/decisions/009-frame-field.md):
  // bunny at the default size, 753 singular edges (455 touching the
  // boundary) at 0, 232 (40) at 10.
  double free_spread_degrees = 10;
  // After the projection (and the sweeps, if any): L-BFGS on the frames
  // themselves (frame_optimise.h) for at most this many iterations; 0: off.
  int lbfgs_iterations = 0;
};

struct FrameField {
  std::vector<SH9> vertex_sh;  // projected, per vertex
  std::vector<Frame> vertex_frames;
  std::vector<Frame> tet_frames;  // nearest frame of the mean of the tet's corners
  double relaxed_energy = 0;      // of the linear solution
  double energy = 0;              // of the projected (and optimised) field
  std::size_t boundary_vertices = 0, feature_vertices = 0;
  std::size_t tagged_feature_vertices = 0;  // on a feature curve tagged in the input (smooth normals)
  std::size_t free_boundary_vertices = 0;   // left free by FrameFieldOptions::free_spread_degrees
  std::vector<std::array<Index, 2>> singular_edges;
  double singular_length = 0;
  double singular_length_diagonals = 0;        // singular_length over the bounding box's diagonal
  std::size_t singular_edges_on_boundary = 0;  // singular edges with an end on the boundary
  double boundary_rotation_p90_degrees = 0;    // between the frames of a boundary edge's two ends
  std::size_t nonlinear_sweeps_done = 0;
  std::size_t lbfgs_iterations_done = 0;
  std::size_t solver_iterations = 0;  // conjugate gradient iterations of the linear solve
};

FrameField compute_frame_field(const TetMesh& mesh, const FrameFieldOptions& options = {});

// The frame the boundary is most aligned with: the one nearest to the
// area-weighted sum of the boundary normals' band-4 functions, so it
// maximises sum area * sum_k (axis_k . n)^4 over the boundary triangles
// (floating point, a construction: it only orients a grid). Rotating the
// mesh rotates it.
Frame boundary_aligned_frame(const TetMesh& mesh);

// The energy sum over edges of |f_i - f_j|^2 of per-vertex coefficients.
double frame_field_energy(const TetMesh& mesh, const std::vector<SH9>& sh);

// The matching of frame b to frame a: perm[k] is the axis of b closest to
// axis k of a, sign[k] the sign of their dot product; false when the closest
// axes are not a permutation.
bool match_frames(const Frame& a, const Frame& b, std::array<int, 3>& perm, std::array<int, 3>& sign);

}  // namespace hexgap
