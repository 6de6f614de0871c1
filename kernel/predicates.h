// The exact core of hexgap: every topological decision in the project reduces
// to these functions. Each one is exact for all finite double inputs (CGAL's
// filtered predicates: interval arithmetic first, exact arithmetic when the
// filter cannot decide). Inputs must be finite; this is checked.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

enum class Sign : int { Negative = -1, Zero = 0, Positive = 1 };

// sign of det(b-a, c-a, d-a): Positive when a,b,c,d is a positively oriented tet,
// i.e. d lies on the side of plane (a,b,c) that sees a,b,c counter-clockwise.
Sign orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

// sign of det(b-a, c-a) in 2D: Positive when a,b,c turn counter-clockwise.
Sign orient2d(double ax, double ay, double bx, double by, double cx, double cy);

// a, b, c collinear: exact.
bool collinear3d(Vec3 a, Vec3 b, Vec3 c);

// For coplanar a, b, c, d with a, b, c not collinear: Positive when d and c
// lie on the same side of line ab in their plane, Negative on opposite
// sides, Zero when d is on the line (CGAL::coplanar_orientation): exact.
// Precondition violations are invariant failures.
Sign coplanar_orientation(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

// Lexicographic comparison of (x, y, z): exact (plain double comparison is exact).
int compare_lexicographic(Vec3 a, Vec3 b);

// Per-predicate counters, readable by tests ("should never be degenerate" stays 0).
struct PredicateCounter {
  std::uint64_t calls = 0;
  std::uint64_t degenerate = 0;  // result was Zero / collinear
};
struct PredicateStats {
  PredicateCounter orient3d, orient2d, collinear3d, coplanar_orientation;
  // Interval filters of hexgap's own exact predicates that could not decide
  // and fell back to rationals (CGAL's own filters are not instrumented).
  std::uint64_t filter_failures_det3 = 0, filter_failures_points_within = 0, filter_failures_volume_sign = 0,
                filter_failures_hex_jacobian = 0;
};
enum class FilterSite { Det3, PointsWithin, VolumeSign, HexJacobian };
// Called by kernel/ predicates when their interval filter fails.
void note_filter_failure(FilterSite site);
PredicateStats predicate_stats();
void reset_predicate_stats();

}  // namespace hexgap
