// How much of a model's feature curves the output's hex edges follow: the
// report's answer to "are the sharp edges meshed by hexes?". A measurement in
// floating point (a tolerance, no exact predicate): it decides nothing.
//
// Feature edges are the input's tagged curves when it has them (HexMe .vtk),
// else the boundary edges whose two triangles' normals differ by more than the
// feature angle. They are chained into curves, broken at vertices where the
// count of feature edges is not two. A feature edge is followed where hex
// edges run along it: each of three sample points (1/4, 1/2, 3/4) counts when
// a hex edge within `tolerance` of it is parallel to it (|cos| >= 0.98). A
// curve is followed when at least 90% of its length is.
#pragma once
#include "kernel/cell_mesh.h"
#include "kernel/tet_mesh.h"

namespace hexgap {

struct FeatureAlignment {
  bool tagged = false;  // curves from the input's tags, else from the feature angle
  std::size_t curves = 0, curves_followed = 0;
  double length = 0, length_followed = 0;
};

FeatureAlignment feature_alignment(const TetMesh& input, const CellMesh& output, double feature_angle_degrees,
                                   double tolerance);

}  // namespace hexgap
