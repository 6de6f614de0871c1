#include "kernel/surface.h"

#include <algorithm>

namespace hexgap {

Index PolySurface::add_facet(const Facet& f, int ref) {
  facets.push_back(f);
  if (!refs.empty() || ref != 0) {
    refs.resize(facets.size() - 1, 0);
    refs.push_back(ref);
  }
  return static_cast<Index>(facets.size() - 1);
}

std::size_t PolySurface::triangle_count() const {
  return static_cast<std::size_t>(
      std::count_if(facets.begin(), facets.end(), [](const Facet& f) { return f.size() == 3; }));
}

std::size_t PolySurface::quad_count() const { return facets.size() - triangle_count(); }

std::array<std::array<Index, 3>, 2> split_quad(const Facet& q) {
  int m = 0;
  for (int k = 1; k < 4; ++k)
    if (q.v[k] < q.v[m]) m = k;
  const Index a = q.v[m], b = q.v[(m + 1) % 4], c = q.v[(m + 2) % 4], d = q.v[(m + 3) % 4];
  return {{{a, b, c}, {a, c, d}}};
}

std::array<std::array<Index, 3>, 2> split_quad_other_diagonal(const Facet& q) {
  const auto [first, second] = split_quad(q);
  // split_quad gives (a, b, c), (a, c, d): the other diagonal is b-d.
  const Index a = first[0], b = first[1], c = first[2], d = second[2];
  return {{{b, c, d}, {b, d, a}}};
}

std::vector<std::array<Index, 3>> triangulate(const PolySurface& s, std::vector<Index>* facet_of) {
  std::vector<std::array<Index, 3>> out;
  out.reserve(s.facets.size() * 2);
  if (facet_of) facet_of->clear();
  for (Index i = 0; i < static_cast<Index>(s.facets.size()); ++i) {
    const Facet& f = s.facets[i];
    if (f.size() == 3) {
      out.push_back({f.v[0], f.v[1], f.v[2]});
      if (facet_of) facet_of->push_back(i);
      continue;
    }
    for (const auto& t : split_quad(f)) {
      out.push_back(t);
      if (facet_of) facet_of->push_back(i);
    }
  }
  return out;
}

void flip_orientation(PolySurface& s) {
  for (Facet& f : s.facets) {
    if (f.size() == 3)
      std::swap(f.v[1], f.v[2]);
    else
      std::swap(f.v[1], f.v[3]);
  }
}

}  // namespace hexgap
