#include "kernel/quality.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hexgap {

namespace {
// Calls f(e1, e2, e3) with the three edge vectors of every corner tet of the cell.
template <class F>
void for_each_corner(const CellMesh& mesh, CellType t, std::size_t i, F f) {
  const Index* v = mesh.cell(t, i);
  const CellTopology& topo = topology(t);
  for (int c = 0; c < topo.corner_tet_count; ++c) {
    const auto& ct = topo.corner_tets[c];
    const Vec3 o = mesh.points[v[ct[0]]];
    f(mesh.points[v[ct[1]]] - o, mesh.points[v[ct[2]]] - o, mesh.points[v[ct[3]]] - o);
  }
}
}  // namespace

double scaled_jacobian(const CellMesh& mesh, CellType t, std::size_t i) {
  double worst = 1.0;
  for_each_corner(mesh, t, i, [&](Vec3 e1, Vec3 e2, Vec3 e3) {
    double l = norm(e1) * norm(e2) * norm(e3);
    double sj = l > 0 ? dot(e1, cross(e2, e3)) / l : 0.0;
    if (t == CellType::Tet) sj *= std::sqrt(2.0);
    worst = std::min(worst, sj);
  });
  return std::clamp(worst, -1.0, 1.0);
}

namespace {
double frobenius_condition(Vec3 a, Vec3 b, Vec3 c) {
  // |A|_F |A^-1|_F with A = [a b c] (columns); A^-1 rows are the cross products / det.
  double d = dot(a, cross(b, c));
  if (!(d > 0)) return HUGE_VAL;
  Vec3 r0 = cross(b, c), r1 = cross(c, a), r2 = cross(a, b);
  double fa = std::sqrt(dot(a, a) + dot(b, b) + dot(c, c));
  double fi = std::sqrt(dot(r0, r0) + dot(r1, r1) + dot(r2, r2)) / d;
  return fa * fi;
}
}  // namespace

double condition_number(const CellMesh& mesh, CellType t, std::size_t i) {
  double worst = 1.0;
  for_each_corner(mesh, t, i, [&](Vec3 e1, Vec3 e2, Vec3 e3) {
    if (t == CellType::Tet) {
      // Map from the regular tet W = [(1,0,0) (1/2,sqrt3/2,0) (1/2,sqrt3/6,sqrt(2/3))]: A W^-1.
      const double s3 = std::sqrt(3.0), s23 = std::sqrt(2.0 / 3.0);
      Vec3 w2 = (2.0 / s3) * (e2 - 0.5 * e1);
      Vec3 w3 = (1.0 / s23) * (e3 - 0.5 * e1 - (s3 / 6.0) * w2);
      e2 = w2;
      e3 = w3;
    }
    worst = std::max(worst, frobenius_condition(e1, e2, e3) / 3.0);
  });
  return worst;
}

double min_dihedral_degrees(const CellMesh& mesh, CellType t, std::size_t i) {
  const Index* v = mesh.cell(t, i);
  const CellTopology& topo = topology(t);
  // Per directed face edge (a, b): the face's outward normal near it.
  struct EdgeNormal {
    int a, b;
    Vec3 n;
  };
  std::array<EdgeNormal, 24> edges{};
  int count = 0;
  for (int f = 0; f < topo.face_count; ++f) {
    const LocalFace& face = topo.faces[f];
    for (int k = 0; k < face.size; ++k) {
      const int a = face.v[k], b = face.v[(k + 1) % face.size], c = face.v[(k + 2) % face.size];
      const Vec3 pa = mesh.points[v[a]];
      edges[count++] = {a, b, cross(mesh.points[v[b]] - pa, mesh.points[v[c]] - pa)};
    }
  }
  double worst = 180;
  for (int e = 0; e < count; ++e)
    for (int g = 0; g < count; ++g) {
      if (edges[g].a != edges[e].b || edges[g].b != edges[e].a || g < e) continue;
      double between = 0;
      const bool defined = angle_degrees(edges[e].n, edges[g].n, between);
      worst = std::min(worst, defined ? 180 - between : 0.0);
    }
  return worst;
}

double tet_min_dihedral_degrees(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  // Face k is opposite corner k; every two faces meet at the edge of the
  // other two corners, where the dihedral is 180 minus the angle between
  // their outward normals (the orientation cancels). The smallest dihedral
  // is at the pair of unit normals with the smallest dot product: one acos.
  const std::array<Vec3, 4> p{a, b, c, d};
  std::array<Vec3, 4> n{};
  for (int k = 0; k < 4; ++k) {
    const Vec3 q0 = p[(k + 1) % 4], q1 = p[(k + 2) % 4], q2 = p[(k + 3) % 4];
    n[k] = cross(q1 - q0, q2 - q0);
    if (k % 2 == 1) n[k] = -1.0 * n[k];  // odd faces of the cyclic pattern turn the other way
    const double length = norm(n[k]);
    if (!(length > 0) || !std::isfinite(length)) return 0;
    n[k] = (1 / length) * n[k];
  }
  double lowest = 1;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) lowest = std::min(lowest, dot(n[i], n[j]));
  return 180 - std::acos(std::clamp(lowest, -1.0, 1.0)) * 180 / M_PI;
}

bool angle_degrees(Vec3 a, Vec3 b, double& degrees) {
  const double na = norm(a), nb = norm(b);
  degrees = 0;
  if (!(na > 0 && nb > 0) || !std::isfinite(na * nb)) return false;
  degrees = std::acos(std::clamp(dot(a, b) / (na * nb), -1.0, 1.0)) * 180 / M_PI;
  return true;
}

}  // namespace hexgap
