// The filters every hex hexgap emits passes, wherever it comes from (§4's
// extraction, §6.1's recombination of void tets): exact positivity, and a
// floating shape measure.
#pragma once
#include <array>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

// Exact: every corner tet strictly positive and the trilinear Jacobian
// proven positive in the whole cell (hex_jacobian_verdict, depth 3).
// Corners in kernel/cells.h's hex order.
bool positive_hex(const std::vector<Vec3>& pts, const std::array<Index, 8>& h);

// The metric tensor condition number at one corner (J = three edge
// vectors); HUGE_VAL when J's determinant is zero in floating point, about
// 1e16 or more when it is singular to rounding. Floating point: a shape
// measure.
double metric_condition(Vec3 a, Vec3 b, Vec3 c);

// The largest metric condition number of a hex's corner tets, NaN when one
// is NaN (floating point: a shape measure; filters and rankings read it).
double worst_shape(const std::vector<Vec3>& pts, const std::array<Index, 8>& h);

// The smallest scaled Jacobian of a hex's corner tets (det / product of the
// edge lengths, the validator's measure), NaN when one is NaN. Floating
// point: a shape measure.
double min_corner_scaled_jacobian(const std::vector<Vec3>& pts, const std::array<Index, 8>& h);

// Every hex hexgap keeps has its corners' scaled Jacobians at least this:
// the quality bound (kept hexes' minimum >= 0.5), which the metric
// condition number alone did not keep (measured: inset patches on the
// 161k-tet bunny gave a hex at 0.49 with condition <= 10).
constexpr double kMinHexScaledJacobian = 0.5;

// worst_shape <= max_condition and min_corner_scaled_jacobian >=
// kMinHexScaledJacobian; false for NaN.
bool well_shaped(const std::vector<Vec3>& pts, const std::array<Index, 8>& h, double max_condition);

}  // namespace hexgap
