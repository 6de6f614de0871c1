// Exact predicates in (u,v,w) parameter space, for hex extraction. Points are
// parameter values stored as Vec3 (u,v,w). A tet's orientation in parameter
// space may be either sign (the map can be inverted); a flat tet contains
// nothing.
#pragma once
#include <array>

#include "kernel/predicates.h"
#include "kernel/vec3.h"

namespace hexgap {

using ParamTet = std::array<Vec3, 4>;

// p strictly inside the tet (not on any face). False for a flat tet.
bool point_in_tet_strict(Vec3 p, const ParamTet& t);
// p inside or on the boundary of the tet. False for a flat tet.
bool point_in_tet_closed(Vec3 p, const ParamTet& t);

// The interiors of two non-flat tets intersect (touching faces, edges or
// vertices is not an overlap). False when either is flat. Exact: separating
// axis test over face normals and edge-pair directions, with every sign an
// exact determinant.
bool tets_overlap(const ParamTet& a, const ParamTet& b);

// Exact sign of det(u1-u0, v1-v0, w1-w0) for finite inputs.
Sign sign_det3_of_differences(Vec3 u0, Vec3 u1, Vec3 v0, Vec3 v1, Vec3 w0, Vec3 w1);

}  // namespace hexgap
