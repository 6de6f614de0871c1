// §3.3: "paint" the quad-dominant surface to be. After the imprint, every
// alive facet of the store belongs to one chart:
//  - quad charts: facets with a usable parameterization glued across edges
//    that are not isovalue edges: the neighbour's (u,v,w), mapped through
//    the seam's grid map into this facet's frame (restrict.h, BoundarySeams),
//    has the same constant axis and level and the same values at the edge's
//    ends within kChartGlue (a gluing decision only, later checks are
//    exact). A group is a quad when every facet's corners agree in the frame
//    of its first facet (no cone point inside), it is a disk whose boundary
//    is one loop of isovalue edges with exactly four corners, the corners of
//    one unit square of the integer grid, and no corner is on a singular
//    edge. Without seams all frames are taken as one (a seamless map);
//  - triangle charts: every other facet, grouped by the input triangle it
//    descends from, then merged across edges that are not isovalue edges and
//    have an end on a quad chart's boundary (the paper's relaxation, which
//    lets simplification move the geometry next to the quads).
// Purely combinatorial on the store; nothing is modified.
#pragma once
#include <array>
#include <vector>

#include "algorithms/boundary/restrict.h"
#include "robust/mesh_store.h"

namespace hexgap {

constexpr double kChartGlue = 1e-9;

struct QuadChart {
  std::array<VertexId, 4> corners{};  // oriented like the surface
  std::vector<FacetId> facets;        // store facets of the chart
  // The integer (u,v,w) of each corner in the frame of the tet owning the
  // input facet of `corner_facet[k]` (restrict.h: BoundaryParam::tet).
  std::array<std::array<long, 3>, 4> grid{};
  std::array<Index, 4> corner_tet{};
};

// The optional filter of non-flat or distorted quads (§3.3), off by
// default: a quad chart whose four corners fold by more than
// `max_fold_degrees` (the angle between the normals of the two triangles of
// either diagonal) or have a corner angle outside [min, 180 - min] degrees
// is painted as triangles instead. Floating point: it only chooses which
// charts become quads; every later check is exact.
struct QuadFilter {
  double max_fold_degrees = 180;
  double min_corner_degrees = 0;
};

// Fold and smallest / largest corner angle (degrees) of the quadrilateral
// a b c d, as QuadFilter measures them.
struct QuadShape {
  double fold = 0, min_corner = 0, max_corner = 0;
  bool degenerate = false;  // a zero-length side or zero-area triangle (never passes a filter)
};
QuadShape quad_shape(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

struct ChartPainting {
  std::vector<Index> chart_of;  // per store facet id (kNone for dead facets); quad charts first
  std::size_t chart_count = 0;
  std::vector<QuadChart> quads;            // chart id q < quads.size() is quads[q]
  std::vector<char> quad_corner;           // per store vertex: a corner of some quad chart
  std::size_t valid_groups = 0;            // groups of valid facets examined (quads + rejected)
  std::size_t filtered_quads = 0;          // quad charts the QuadFilter painted as triangles
  std::size_t inconsistent_charts = 0;     // groups whose frames disagree around a point inside
  std::size_t singular_corner_charts = 0;  // groups refused: a corner on a singular edge
};

// `facet_uv` as returned by imprint_isolines; `param` the §3.1 restriction
// (one entry per input facet).
ChartPainting paint_charts(const MeshStore& store, const std::vector<BoundaryParam>& param,
                           const std::vector<std::vector<std::array<double, 2>>>& facet_uv,
                           const QuadFilter& filter = {}, const BoundarySeams* seams = nullptr);

// True when edge (a -> b) of a facet is an isovalue edge in its (u,v): both
// ends on the same integer line u = i or v = j. `axis` receives which (0, 1).
bool isovalue_edge(const std::array<double, 2>& a, const std::array<double, 2>& b, int* axis = nullptr);

}  // namespace hexgap
