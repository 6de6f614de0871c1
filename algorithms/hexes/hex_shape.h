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
// vectors); HUGE_VAL when J is singular. Floating point: a shape measure.
double metric_condition(Vec3 a, Vec3 b, Vec3 c);

// The largest metric condition number of a hex's corner tets, NaN when one
// is NaN (floating point: a shape measure; filters and rankings read it).
double worst_shape(const std::vector<Vec3>& pts, const std::array<Index, 8>& h);

// worst_shape <= max_condition; false for NaN.
bool well_shaped(const std::vector<Vec3>& pts, const std::array<Index, 8>& h, double max_condition);

}  // namespace hexgap
