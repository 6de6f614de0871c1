#include "algorithms/tetrahedralize/tetgen_contained.h"

#include <tetgen.h>

#include <cmath>

#include <cstring>
#include <unordered_map>
#include <unordered_set>
#include <vector>
#include "kernel/vec3.h"

#include "kernel/cells.h"
#include "kernel/face_key.h"
#include "kernel/predicates.h"

namespace hexgap {
namespace {

template <class T>
void append_raw(std::string& out, const T* data, std::size_t count) {
  out.append(reinterpret_cast<const char*>(data), count * sizeof(T));
}

// TetGen (built as a library) stops by throwing its exit code; the codes'
// meanings are those of its terminatetetgen().
std::string tetgen_stop_reason(int code) {
  const char* why = code == 1    ? "out of memory"
                    : code == 2  ? "an internal error"
                    : code == 3  ? "a self-intersection of its input"
                    : code == 4  ? "an input feature too small for its tolerance"
                    : code == 5  ? "two input facets too close"
                    : code == 10 ? "an input error"
                                 : "an unknown reason";
  return "TetGen stopped with code " + std::to_string(code) + " (" + why + ")";
}

// Runs in the child: TetGen on `surface`, result serialised as
// [np][3 np doubles][nt][4 nt ints].
std::string tetgen_job(const PolySurface& surface, const std::string& switches, std::string& output) {
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.points.size());
  in.pointlist = new REAL[3 * surface.points.size()];
  for (std::size_t i = 0; i < surface.points.size(); ++i)
    for (int k = 0; k < 3; ++k) in.pointlist[3 * i + k] = surface.points[i][k];
  in.numberoffacets = static_cast<int>(surface.facets.size());
  in.facetlist = new tetgenio::facet[surface.facets.size()];
  in.facetmarkerlist = new int[surface.facets.size()];
  for (std::size_t f = 0; f < surface.facets.size(); ++f) {
    tetgenio::facet& tf = in.facetlist[f];
    tf.numberofpolygons = 1;
    tf.polygonlist = new tetgenio::polygon[1];
    tf.numberofholes = 0;
    tf.holelist = nullptr;
    const int n = surface.facets[f].size();
    tf.polygonlist[0].numberofvertices = n;
    tf.polygonlist[0].vertexlist = new int[n];
    for (int k = 0; k < n; ++k) tf.polygonlist[0].vertexlist[k] = surface.facets[f].v[k];
    in.facetmarkerlist[f] = static_cast<int>(f) + 1;
  }
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('\0');
  try {
    tetrahedralize(sw.data(), &in, &out);
  } catch (int code) {
    return tetgen_stop_reason(code);
  }
  if (out.numberoftetrahedra <= 0 || out.numberofcorners != 4) return "TetGen produced no tetrahedra";
  std::int64_t np = out.numberofpoints, nt = out.numberoftetrahedra;
  append_raw(output, &np, 1);
  append_raw(output, out.pointlist, static_cast<std::size_t>(3 * np));
  append_raw(output, &nt, 1);
  append_raw(output, out.tetrahedronlist, static_cast<std::size_t>(4 * nt));
  // Region numbers (-A): one per tet, 0 when TetGen gave none.
  std::vector<double> region(static_cast<std::size_t>(nt), 0.0);
  if (out.numberoftetrahedronattributes > 0 && out.tetrahedronattributelist)
    for (std::int64_t t = 0; t < nt; ++t)
      region[t] = out.tetrahedronattributelist[t * out.numberoftetrahedronattributes];
  append_raw(output, region.data(), region.size());
  return "";
}

Result<TetMesh> decode(const std::string& bytes) {
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  auto take = [&](void* dst, std::size_t n) {
    if (static_cast<std::size_t>(end - p) < n) return false;
    std::memcpy(dst, p, n);
    p += n;
    return true;
  };
  TetMesh m;
  std::int64_t np = 0, nt = 0;
  if (!take(&np, 8) || np < 0 || static_cast<std::size_t>(np) > bytes.size() / 24)
    return Error{"TetGen result: malformed"};
  std::vector<double> xyz(static_cast<std::size_t>(3 * np));
  if (!take(xyz.data(), xyz.size() * 8)) return Error{"TetGen result: truncated points"};
  if (!take(&nt, 8) || nt < 0 || static_cast<std::size_t>(nt) > bytes.size() / 16)
    return Error{"TetGen result: malformed"};
  std::vector<int> tets(static_cast<std::size_t>(4 * nt));
  if (!take(tets.data(), tets.size() * sizeof(int))) return Error{"TetGen result: truncated tets"};
  m.points.resize(static_cast<std::size_t>(np));
  for (std::size_t i = 0; i < m.points.size(); ++i) m.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  m.tets.resize(static_cast<std::size_t>(nt));
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      int v = tets[4 * t + k];
      if (v < 0 || v >= np) return Error{"TetGen result: tet " + std::to_string(t) + " has an index out of range"};
      m.tets[t][k] = v;
    }
  std::vector<double> region(static_cast<std::size_t>(nt));
  if (!take(region.data(), region.size() * sizeof(double))) return Error{"TetGen result: truncated regions"};
  m.tet_refs.resize(m.tets.size());
  for (std::size_t t = 0; t < region.size(); ++t) {
    if (!(std::fabs(region[t]) < 2e9)) return Error{"TetGen result: region number out of range"};
    m.tet_refs[t] = static_cast<int>(region[t]);
  }
  return m;
}

// The tets split into regions: tets sharing a face that is not on an input
// facet are in one region (a connected part of space minus the surface, so
// on one side of it). Exact and combinatorial: TetGen's own region numbers
// (-A) are not used, since on one pushed void (HexMe i14c) it left tets with
// region 0 that touched no input facet while every region did. Error when a
// face has more than two tets.
// `facets`: the input facets' triangles (only the keys are read).
using OrientedFacets = std::unordered_map<FaceKey, std::array<Index, 3>, FaceKeyHash>;  // facet triangle, outward
Result<std::vector<int>> face_connected_regions(const TetMesh& m, const OrientedFacets& facets) {
  const auto& topo = topology(CellType::Tet);
  std::unordered_map<FaceKey, std::array<Index, 2>, FaceKeyHash> owners;
  owners.reserve(2 * m.tets.size());
  std::vector<Index> parent(m.tets.size());
  for (std::size_t t = 0; t < parent.size(); ++t) parent[t] = static_cast<Index>(t);
  auto root = [&](Index x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<Index, 3> ids{};
      for (int i = 0; i < 3; ++i) ids[i] = m.tets[t][topo.faces[f].v[i]];
      const FaceKey key = make_key(ids);
      auto [it, inserted] = owners.emplace(key, std::array<Index, 2>{static_cast<Index>(t), kNone});
      if (inserted) continue;
      if (it->second[1] != kNone) return Error{"TetGen result: a face shared by more than two tets"};
      it->second[1] = static_cast<Index>(t);
      if (facets.count(key)) continue;
      const Index a = root(it->second[0]), b = root(static_cast<Index>(t));
      if (a != b) parent[a] = b;
    }
  std::vector<int> region(m.tets.size());
  for (std::size_t t = 0; t < region.size(); ++t) region[t] = static_cast<int>(root(static_cast<Index>(t)));
  return region;
}

}  // namespace

// Keeps the tets of the regions that are material: a region
// (face_connected_regions) is material when the input surface's outward
// orientation puts it behind its facets (exact orient3d on a tet with a face
// on an input facet). Cavities inside inner shells and the outside are dropped.
Result<TetMesh> keep_material_regions(TetMesh m, const PolySurface& surface) {
  OrientedFacets oriented;
  for (const Facet& f : surface.facets) {
    if (f.size() == 3) {
      oriented[make_key(f.v, 3)] = {f.v[0], f.v[1], f.v[2]};
    } else {
      const int tri[4][3] = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {1, 3, 0}};
      for (const auto& t : tri) {
        std::array<Index, 3> ids{f.v[t[0]], f.v[t[1]], f.v[t[2]]};
        oriented[make_key(ids)] = ids;
      }
    }
  }
  auto regions = face_connected_regions(m, oriented);
  if (!regions) return regions.error();
  m.tet_refs = std::move(regions).value();
  const auto& topo = topology(CellType::Tet);
  std::unordered_map<int, int> material;  // region -> +1 material, -1 void
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<Index, 3> ids{};
      for (int i = 0; i < 3; ++i) ids[i] = m.tets[t][topo.faces[f].v[i]];
      auto it = oriented.find(make_key(ids));
      if (it == oriented.end()) continue;
      const auto& o = it->second;
      Sign side = orient3d(m.points[o[0]], m.points[o[1]], m.points[o[2]], m.points[m.tets[t][f]]);
      if (side == Sign::Zero) return Error{"TetGen produced a flat tet on an input facet"};
      int verdict = side == Sign::Negative ? 1 : -1;
      auto [r, inserted] = material.emplace(m.tet_refs[t], verdict);
      if (!inserted && r->second != verdict)
        return Error{
            "the surface does not bound a solid consistently: a region between its shells lies inside one shell's "
            "orientation and outside another's (nested shells with the same orientation?)"};
    }
  TetMesh out;
  out.points = std::move(m.points);
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    auto r = material.find(m.tet_refs[t]);
    if (r == material.end())
      return Error{"TetGen result: tets (tet " + std::to_string(t) + ") in a region that touches no input facet"};
    if (r->second > 0) {
      out.tets.push_back(m.tets[t]);
      out.tet_refs.push_back(0);
    }
  }
  if (out.tets.empty()) return Error{"TetGen's output has no tet inside the surface"};
  return out;
}

namespace {

std::string make_switches(const TetgenOptions& o) {
  // A: region numbers (unused since keep_material_regions finds the regions
  // from the facets; kept so that TetGen's calls stay the ones measured). M: no merging
  // of coplanar facets or close vertices: TetGen otherwise merges nearly
  // coplanar neighbours and re-triangulates them, dropping input facets even
  // with -Y (measured on a rocker-arm void: 1535 of 12272 facets lost, regions
  // leaking; fandisk's void likewise). Tried and rejected: -T1e-16 (a near-exact
  // coplanarity tolerance) also fixed fandisk but made one rotated-box fill
  // grow past 4 GiB.
  std::string s = "pQAM";
  if (o.preserve_boundary) s += "Y";
  if (o.radius_edge > 0) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "q%.4g", o.radius_edge);
    s += buf;
  }
  if (o.max_edge > 0) {
    // Volume of the regular tet of edge max_edge (the surface is normalised
    // to a diagonal near 1 first, so this is a normal number).
    double vol = o.max_edge * o.max_edge * o.max_edge / (6.0 * std::sqrt(2.0));
    char buf[48];
    std::snprintf(buf, sizeof buf, "a%.6g", vol);
    s += buf;
  }
  return s;
}

}  // namespace

Result<TetMesh> run_tetgen_contained(const PolySurface& surface, const std::string& switches,
                                     const ContainmentLimits& limits) {
  auto bytes = run_contained([&](std::string& out) { return tetgen_job(surface, switches, out); }, limits,
                             "TetGen (-" + switches + ")");
  if (!bytes) return bytes.error();
  return decode(bytes.value());
}

namespace {
// A power of two that brings the bounding-box diagonal near 1, so that
// TetGen's volume bound neither overflows nor underflows whatever the units
// (1e-200 or 1e200). Scaling by a power of two is exact unless it leaves the
// normal range, which is checked; 1 when it would not be exact.
double normalising_scale(const PolySurface& s) {
  BoundingBox box;
  for (const Vec3& p : s.points) box.add(p);
  const double diag = box.diagonal();
  if (!(diag > 0) || !std::isfinite(diag)) return 1.0;
  const double scale = std::ldexp(1.0, -std::ilogb(diag));
  for (const Vec3& p : s.points) {
    Vec3 q = scale * p;
    if (!is_finite(q) || !same_coordinates((1.0 / scale) * q, p)) return 1.0;
  }
  return scale;
}
}  // namespace

Result<TetgenResult> tetrahedralize_surface(const PolySurface& surface_only, const TetgenOptions& input_options,
                                            std::vector<Vec3>* boundary_steiner, const std::vector<Vec3>* interior) {
  // Interior points are isolated points of TetGen's input (vertices of the
  // result where they lie inside, carved away with the outside otherwise).
  PolySurface with_interior;
  const bool has_interior = interior && !interior->empty();
  if (has_interior) {
    with_interior = surface_only;
    with_interior.points.insert(with_interior.points.end(), interior->begin(), interior->end());
  }
  const PolySurface& input = has_interior ? with_interior : surface_only;
  const double scale = normalising_scale(input);
  PolySurface scaled = input;
  for (Vec3& p : scaled.points) p = scale * p;
  TetgenOptions options = input_options;
  options.max_edge *= scale;
  const PolySurface& surface = input;
  TetgenResult r;
  r.switches = make_switches(options);
  auto mesh = run_tetgen_contained(scaled, r.switches, options.limits);
  if (!mesh) return mesh.error();
  r.mesh = std::move(mesh).value();
  for (Vec3& p : r.mesh.points) p = (1.0 / scale) * p;  // exact for the input points (checked below)
  auto kept = keep_material_regions(std::move(r.mesh), surface);
  if (!kept) return kept.error();
  r.mesh = std::move(kept).value();
  TetMesh& m = r.mesh;
  // The surface's points must keep their indices; interior points may be
  // dropped by TetGen where they fall outside (they are not checked).
  if (m.points.size() < surface_only.points.size()) return Error{"TetGen lost input points"};
  for (std::size_t i = 0; i < surface_only.points.size(); ++i)
    if (!same_coordinates(m.points[i], surface_only.points[i]))
      return Error{"TetGen moved input point " + std::to_string(i)};
  // TetGen's tets follow hexgap's convention (det(b-a,c-a,d-a) > 0): require
  // every one to be strictly positive, exactly.
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& v = m.tets[t];
    if (orient3d(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]) != Sign::Positive)
      return Error{"TetGen produced a tet that is not strictly positive (tet " + std::to_string(t) + ")"};
  }
  if (options.preserve_boundary) {
    // The boundary must be the input surface: same triangles, quads as two triangles.
    std::unordered_set<FaceKey, FaceKeyHash> tri_keys;
    std::unordered_set<FaceKey, FaceKeyHash> quad_keys;
    for (const Facet& f : surface.facets) {
      if (f.size() == 3)
        tri_keys.insert(make_key(f.v, 3));
      else
        quad_keys.insert(make_key(f.v, 4));
    }
    auto boundary = tet_boundary_triangles(m);
    std::size_t from_quads = 0;
    // Any other point on the boundary (a Steiner point, or an interior point
    // TetGen put there) breaks the preserved boundary.
    const Index n_input = static_cast<Index>(surface_only.points.size());
    bool steiner = false;
    for (const auto& t : boundary)
      for (Index v : t)
        if (v >= n_input) {
          steiner = true;
          if (boundary_steiner) boundary_steiner->push_back(m.points[v]);
        }
    if (steiner) return Error{"TetGen inserted a Steiner point on the boundary despite -Y"};
    for (const auto& t : boundary) {
      if (tri_keys.count(make_key(t))) continue;
      ++from_quads;
    }
    if (boundary.size() - from_quads != tri_keys.size() || from_quads != 2 * quad_keys.size())
      return Error{"TetGen's boundary differs from the input surface (" + std::to_string(boundary.size()) +
                   " boundary triangles for " + std::to_string(surface.facets.size()) + " input facets)"};
  }
  return r;
}

}  // namespace hexgap
