// Floating-point distances to a triangle surface (CGAL's AABB tree on the
// kernel of kernel.h): the distance from a point, and along a ray to the
// first triangle hit. Constructions only: they propose moves and sizes,
// never decide validity.
#pragma once
#include <memory>

#include "kernel/surface.h"

namespace hexgap {

class SurfaceDistance {
 public:
  // `surface`'s facets, quads as their two canonical triangles.
  explicit SurfaceDistance(const PolySurface& surface);
  ~SurfaceDistance();
  SurfaceDistance(const SurfaceDistance&) = delete;
  SurfaceDistance& operator=(const SurfaceDistance&) = delete;

  double distance(Vec3 p) const;
  // From p along the unit direction d to the first triangle; HUGE_VAL when
  // none, 0 when the ray runs within a triangle.
  double distance_along(Vec3 p, Vec3 d) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace hexgap
