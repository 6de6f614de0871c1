// Certified distance comparisons (exact: CGAL's filtered
// Compare_squared_distance_3 on Epick, interval filter then exact fallback).
#pragma once
#include <array>

#include "kernel/vec3.h"

namespace hexgap {

// True only when the Euclidean distance from p to the closed triangle (a,b,c)
// is proven to be <= eps (eps >= 0, finite). The comparison is made against a
// lower bound of eps^2, so "true" is never a rounding accident; a degenerate
// triangle is treated as the segment or point it is.
bool distance_at_most(Vec3 p, Vec3 a, Vec3 b, Vec3 c, double eps);

// True only when |p - q| <= eps is proven (interval filter, exact fallback).
bool points_within(Vec3 p, Vec3 q, double eps);

// Barycentric weights (v, w) of b and c of the point of triangle (a,b,c)
// nearest to p, in floating point (Ericson's region walk; a degenerate
// triangle gives a point of it, not always the nearest). A construction:
// callers that decide certify what they make of it.
std::array<double, 2> nearest_weights(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

// |p - that nearest point|, in floating point (a construction).
double point_triangle_distance(Vec3 p, Vec3 a, Vec3 b, Vec3 c);

// Largest double <= x*x (a certified lower bound of the square).
double square_rounded_down(double x);

}  // namespace hexgap
