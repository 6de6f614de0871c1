// Exact sign and floating-point value of the volume enclosed by an oriented
// closed triangle surface (sum of signed tet volumes against the origin).
#pragma once
#include <array>
#include <vector>

#include "kernel/predicates.h"
#include "kernel/vec3.h"

namespace hexgap {

// Exact sign of sum_i det(a_i, b_i, c_i): decided with interval arithmetic,
// falling back to exact rationals. Inputs must be finite.
Sign enclosed_volume_sign(const std::vector<Vec3>& points, const std::vector<std::array<Index, 3>>& triangles);

// Floating-point value of the same volume (a construction: reported, never compared).
double enclosed_volume(const std::vector<Vec3>& points, const std::vector<std::array<Index, 3>>& triangles);

// Floating-point signed volume of a tet (det/6): a construction.
double tet_volume(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

}  // namespace hexgap
