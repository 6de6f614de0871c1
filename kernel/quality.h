// Floating-point shape measures (constructions, reported only; no decision
// is taken on them in kernel/ or robust/).
#pragma once
#include "kernel/cell_mesh.h"

namespace hexgap {

// Verdict-style scaled Jacobian: the minimum over the corner tets of the cell
// (cells.h corner_tets) of det(e1,e2,e3)/(|e1||e2||e3|), with the tet value
// scaled by sqrt(2) so that a regular tet scores 1. In [-1, 1].
double scaled_jacobian(const CellMesh& mesh, CellType t, std::size_t i);

// Verdict-style condition number: the maximum over the corner tets of
// |A|_F |A^-1|_F / 3, with A the corner's three edge vectors (1 for a cube,
// infinity for a flat corner). For tets, A is first mapped from the regular tet.
double condition_number(const CellMesh& mesh, CellType t, std::size_t i);

// The smallest interior dihedral angle of the cell, in degrees: over every
// edge, 180 minus the angle between the outward normals of its two faces
// (a quad face's normal taken on the triangle of the edge and the next
// corner). 70.5 for a regular tet, 90 for a cube, near 0 for a flat cell.
double min_dihedral_degrees(const CellMesh& mesh, CellType t, std::size_t i);

// The same for the tet (a, b, c, d) given by its corners (either orientation);
// 0 when a face is degenerate. Floating point, for optimisers to rate moves.
double tet_min_dihedral_degrees(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

// The angle between a and b in degrees, in [0, 180]; false (and 0) when
// either is the zero vector (or not finite), for the caller to rate.
bool angle_degrees(Vec3 a, Vec3 b, double& degrees);

}  // namespace hexgap
