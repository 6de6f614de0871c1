#include "kernel/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <cmath>
#include <vector>

#include "kernel/kernel.h"

namespace hexgap {
namespace {
using K = cgal::Epick;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using cgal::to_cgal;
}  // namespace

struct SurfaceDistance::Tree {
  Triangles triangles;
  CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree;
};

SurfaceDistance::SurfaceDistance(const PolySurface& surface) : tree_(new Tree) {
  for (const auto& t : triangulate(surface))
    tree_->triangles.emplace_back(to_cgal(surface.points[t[0]]), to_cgal(surface.points[t[1]]),
                                  to_cgal(surface.points[t[2]]));
  tree_->tree.insert(tree_->triangles.begin(), tree_->triangles.end());
  tree_->tree.build();
  tree_->tree.accelerate_distance_queries();
}

SurfaceDistance::~SurfaceDistance() = default;

double SurfaceDistance::distance(Vec3 p) const {
  return std::sqrt(CGAL::to_double(tree_->tree.squared_distance(to_cgal(p))));
}

double SurfaceDistance::distance_along(Vec3 p, Vec3 d) const {
  const K::Ray_3 ray(to_cgal(p), K::Vector_3(d.x, d.y, d.z));
  const auto hit = tree_->tree.first_intersection(ray);
  if (!hit) return HUGE_VAL;
  if (const K::Point_3* q = boost::get<K::Point_3>(&hit->first))
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(*q, ray.source())));
  return 0;
}

}  // namespace hexgap
