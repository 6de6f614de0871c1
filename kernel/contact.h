// Domain predicates on triangles and quads: how two facets of a surface meet.
// Exact for all finite inputs (CGAL Epick filtered predicates). Vertices are
// "shared" when their *indices* are equal; coincident points with different
// indices are not shared, so meeting there is a crossing.
#pragma once
#include <array>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

enum class Contact {
  Disjoint,      // no common point, no shared vertex
  SharedVertex,  // they share exactly one vertex and meet only there (allowed)
  SharedEdge,    // they share exactly one edge and meet only along it (allowed)
  Crossing,      // any other contact (forbidden); also: a degenerate triangle,
                 // or the same triangle twice
};

inline bool is_forbidden(Contact c) { return c == Contact::Crossing; }

struct IndexedTriangle {
  std::array<Vec3, 3> p;
  std::array<Index, 3> id;
};

// Classifies how triangles t and u meet. Pairs sharing 0, 1, 2 or 3 vertices,
// coplanar configurations included. A degenerate triangle (collinear corners)
// is always Crossing, and counted in contact_stats().degenerate_input.
Contact classify_triangles(const IndexedTriangle& t, const IndexedTriangle& u);

// A facet of a polygon surface: 3 or 4 corners (id[3] == kNone for triangles).
struct IndexedFacet {
  std::array<Vec3, 4> p;
  std::array<Index, 4> id;
  int size() const { return id[3] == kNone ? 3 : 4; }
};

// True when facets f and g meet other than in exactly a shared vertex or a
// shared edge, for *every* triangulation of each quad (a quad is tested with
// both of its diagonals, since a later constrained tetrahedralization may pick
// either). Precondition: f and g are different facets.
bool facets_cross(const IndexedFacet& f, const IndexedFacet& g);

// True when a quad is usable whichever diagonal is chosen: both triangulations
// are non-degenerate and neither folds onto itself (its two triangles never
// overlap beyond their shared diagonal). Triangles: not degenerate.
bool facet_is_sound(const IndexedFacet& f);

// p lies on the closed triangle (a,b,c) (exact; false for a degenerate triangle).
bool point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

// The closed polygon w[0..n) lies in one plane and is convex (collinear
// corners allowed; exact). Used to find convex flat unions of facets, for
// distance certificates.
bool convex_flat_polygon(const std::vector<Vec3>& w);

struct ContactStats {
  unsigned long long calls = 0, degenerate_input = 0, coplanar = 0, crossing = 0;
};
ContactStats contact_stats();
void reset_contact_stats();

}  // namespace hexgap
