// Certified upper bound of the symmetric Hausdorff distance between two
// polygon surfaces: "within eps" is proven, never estimated.
//
// Method (one side, A -> B): the distance to one triangle t of B is a convex
// function, so a triangle T of A lies within eps of t as soon as its three
// corners do. A triangle of A that no single t covers is split in four
// (dyadic barycentric points; the rounding of the constructed corners, delta,
// is bounded and taken off eps) and each child is tried again; a child whose
// diameter D is small enough passes when one corner is within eps - D - delta
// of some t. What remains unproven at the depth limit is reported: those facets
// are what a remeshing loop blames. Every comparison is kernel/distance.h's
// certified one. Quads are tested with the triangles of both diagonals.
#pragma once
#include <vector>

#include "kernel/surface.h"

namespace hexgap {

struct HausdorffOptions {
  int max_depth = 10;  // subdivision levels per triangle
};

struct HausdorffCertificate {
  double eps = 0;
  bool certified = false;           // both directions proven within eps
  bool violation_proven = false;    // some corner is proven farther than eps from the other surface
  Vec3 violation_point{};           // that corner, when violation_proven
  std::vector<Index> far_facets_a;  // facets of A not proven within eps of B
  std::vector<Index> far_facets_b;  // facets of B not proven within eps of A
  std::size_t tests = 0;            // certified point-triangle comparisons made
};

struct OneSidedResult {
  std::vector<Index> far_facets;  // facets of `from` not proven within eps of `to`
  bool violation_proven = false;  // a corner of a far facet is proven farther than eps from all of `to`
  Vec3 violation_point{};
  std::size_t tests = 0;
};

// One direction: which facets of `from` are not proven within eps of `to`.
OneSidedResult facets_not_within(const PolySurface& from, const PolySurface& to, double eps,
                                 const HausdorffOptions& options = {});

HausdorffCertificate certify_hausdorff(const PolySurface& a, const PolySurface& b, double eps,
                                       const HausdorffOptions& options = {});

}  // namespace hexgap
