// A polygon surface of triangles and quads with per-facet attributes.
// Facets are oriented (right-hand rule gives the outward normal for a solid
// boundary). A triangle stores kNone in its fourth slot.
#pragma once
#include <array>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

struct Facet {
  std::array<Index, 4> v{kNone, kNone, kNone, kNone};
  int size() const { return v[3] == kNone ? 3 : 4; }
  static Facet triangle(Index a, Index b, Index c) { return Facet{{a, b, c, kNone}}; }
  static Facet quad(Index a, Index b, Index c, Index d) { return Facet{{a, b, c, d}}; }
};

struct PolySurface {
  std::vector<Vec3> points;
  std::vector<Facet> facets;
  // Per-facet attributes, same size as facets (or empty = defaults).
  std::vector<int> refs;                   // reference / tag from the file (0 default)
  std::vector<Index> origin;               // input facet this facet came from (kNone = itself)
  std::vector<unsigned char> valid_param;  // 1 when the facet has a valid parameterization

  Index add_facet(const Facet& f, int ref = 0);
  std::size_t triangle_count() const;
  std::size_t quad_count() const;
};

// The canonical split of a quad: along the diagonal through its smallest
// vertex id, so every copy of one quad (any starting corner, either
// orientation) is split the same way (volumes of adjacent cells then agree).
std::array<std::array<Index, 3>, 2> split_quad(const Facet& quad);
// The split along the other diagonal, same orientation.
std::array<std::array<Index, 3>, 2> split_quad_other_diagonal(const Facet& quad);

// Triangles of the surface: triangles as they are, quads by split_quad.
// `facet_of` (optional) receives the facet of each triangle.
std::vector<std::array<Index, 3>> triangulate(const PolySurface& s, std::vector<Index>* facet_of = nullptr);

// Reverses the orientation of every facet.
void flip_orientation(PolySurface& s);

}  // namespace hexgap
