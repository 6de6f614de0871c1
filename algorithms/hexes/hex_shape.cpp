#include "algorithms/hexes/hex_shape.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "kernel/cells.h"
#include "kernel/hex_jacobian.h"
#include "kernel/predicates.h"

namespace hexgap {

// Eigen's closed-form 3x3 eigenvalues: 81 ns a call here against 644 for
// its iterative solver, with a relative error up to about 1e-8 where two
// eigenvalues meet (tested against the singular values); every caller
// compares the result with bounds like 10 or ranks shapes by it.
double metric_condition(Vec3 a, Vec3 b, Vec3 c) {
  if (dot(a, cross(b, c)) == 0) return HUGE_VAL;
  Eigen::Matrix3d J;
  J << a.x, b.x, c.x, a.y, b.y, c.y, a.z, b.z, c.z;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(J.transpose() * J, Eigen::EigenvaluesOnly);
  double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  return lo > 0 ? hi / lo : HUGE_VAL;
}

bool positive_hex(const std::vector<Vec3>& pts, const std::array<Index, 8>& h) {
  const CellTopology& topo = topology(CellType::Hex);
  for (int c = 0; c < 8; ++c) {
    const auto& ct = topo.corner_tets[c];
    if (orient3d(pts[h[ct[0]]], pts[h[ct[1]]], pts[h[ct[2]]], pts[h[ct[3]]]) != Sign::Positive) return false;
  }
  std::array<Vec3, 8> P;
  for (int k = 0; k < 8; ++k) P[k] = pts[h[k]];
  return hex_jacobian_verdict(P, 3) == JacobianVerdict::Positive;
}

double worst_shape(const std::vector<Vec3>& pts, const std::array<Index, 8>& h) {
  const CellTopology& topo = topology(CellType::Hex);
  double worst = 0;
  for (int c = 0; c < 8; ++c) {
    const auto& ct = topo.corner_tets[c];
    const Vec3 o = pts[h[ct[0]]];
    const double m = metric_condition(pts[h[ct[1]]] - o, pts[h[ct[2]]] - o, pts[h[ct[3]]] - o);
    if (std::isnan(m)) return m;
    worst = std::max(worst, m);
  }
  return worst;
}

double min_corner_scaled_jacobian(const std::vector<Vec3>& pts, const std::array<Index, 8>& h) {
  const CellTopology& topo = topology(CellType::Hex);
  double worst = 1;
  for (int c = 0; c < 8; ++c) {
    const auto& ct = topo.corner_tets[c];
    const Vec3 o = pts[h[ct[0]]];
    const Vec3 e1 = pts[h[ct[1]]] - o, e2 = pts[h[ct[2]]] - o, e3 = pts[h[ct[3]]] - o;
    const double l = norm(e1) * norm(e2) * norm(e3);
    const double sj = l > 0 ? dot(e1, cross(e2, e3)) / l : 0.0;
    if (std::isnan(sj)) return sj;
    worst = std::min(worst, sj);
  }
  return worst;
}

bool well_shaped(const std::vector<Vec3>& pts, const std::array<Index, 8>& h, double max_condition) {
  // Both comparisons are false for NaN.
  return worst_shape(pts, h) <= max_condition && min_corner_scaled_jacobian(pts, h) >= kMinHexScaledJacobian;
}

}  // namespace hexgap
