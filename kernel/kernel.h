// The one place that chooses CGAL's kernels. Only kernel/*.cpp include this
// header; everything else asks the functions of kernel/predicates.h.
//   Epick: exact predicates (filtered), inexact constructions -> all decisions.
//   Epeck: exact constructions, only where a constructed value must be exact.
#pragma once
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "kernel/vec3.h"

namespace hexgap::cgal {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Point3 = Epick::Point_3;
using Point2 = Epick::Point_2;

inline Point3 to_cgal(Vec3 p) { return Point3(p.x, p.y, p.z); }
inline Epeck::Point_3 to_exact(Vec3 p) { return Epeck::Point_3(p.x, p.y, p.z); }

}  // namespace hexgap::cgal
