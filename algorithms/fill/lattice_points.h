// §6.1, first half: points for the void laid out on the local hex grid, so
// that the tetrahedralization of the void can be recombined into hexes
// (Carrier-Baudouin et al. 2014's frontal point insertion, fed by our frames).
//
// The front starts one cell beyond every hex face of the void boundary (the
// next layer of the extracted hexes' grid) and steps one hex edge along the
// local frame's six directions. A point is kept when it is at least
// kSurfaceMargin hex edges from the void's boundary, at least kPointSpacing
// hex edges from every point already placed (the boundary's vertices
// included), and the step that reached it does not cross the boundary.
//
// Floating point throughout, and deliberately so: these points only choose
// where TetGen puts interior vertices. A point that lands outside the void
// is carved away with the outside; one that lands badly only makes worse
// tets. Validity is decided later, exactly (TetGen's postconditions, the
// recombination's checks, the validator).
#pragma once
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "kernel/grid_cells.h"
#include "kernel/surface.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

using LatticeFrame = std::array<Vec3, 3>;  // three axes, unit length

// A frame for any point of the domain: the frame of the tet (of the input
// mesh) whose centroid is nearest, among those in the point's grid cell and
// the 26 around it; the identity when none is there.
class FrameSampler {
 public:
  FrameSampler() = default;
  // `tet_frames`: one per tet of `mesh` (a zero first axis: none there);
  // `cell`: the grid's cell size.
  FrameSampler(const TetMesh& mesh, const std::vector<LatticeFrame>& tet_frames, double cell);
  LatticeFrame at(Vec3 p) const;
  bool empty() const { return frames_.empty(); }

 private:
  UniformGrid grid_;
  std::vector<Vec3> centroids_;
  std::vector<LatticeFrame> frames_;
  std::unordered_map<std::uint64_t, std::vector<Index>> cells_;
};

constexpr double kSurfaceMargin = 0.45;  // hex edges between a lattice point and the void's boundary
constexpr double kPointSpacing = 0.65;   // hex edges between two points

struct LatticePoints {
  std::vector<Vec3> points;
  std::size_t seeds = 0, refused_near_surface = 0, refused_near_point = 0, refused_crossing = 0;
  bool capped = false;  // the point budget ran out (the front stopped there)
};

// Where the front starts: `to`, reached from `from`, a point of facet
// `facet` of the void's boundary (its centre), the step leaving that facet
// into the void; the step must not cross any other facet.
struct LatticeSeed {
  Vec3 from, to;
  Index facet = kNone;
};

// `hex_edge`: the step. At most `budget` points.
LatticePoints frontal_lattice_points(const PolySurface& void_surface, const std::vector<LatticeSeed>& seeds,
                                     const FrameSampler& frames, double hex_edge, std::size_t budget);

}  // namespace hexgap
