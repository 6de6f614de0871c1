#include "tools/cli/report.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "kernel/quality.h"
#include "robust/quality_checks.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {

nlohmann::json cell_summary(const CellMesh& mesh) {
  nlohmann::json cells = nlohmann::json::object(), volume = nlohmann::json::object();
  double total = 0, by_type[kCellTypeCount] = {0, 0, 0, 0};
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    cells[cell_type_name(t)] = mesh.block(t).size();
    for (std::size_t i = 0; i < mesh.block(t).size(); ++i) by_type[ti] += cell_volume(mesh, t, i);
    total += by_type[ti];
  }
  for (int ti = 0; ti < kCellTypeCount; ++ti) volume[cell_type_name(static_cast<CellType>(ti))] = by_type[ti];
  return {{"cells", cells},
          {"cell_count", mesh.cell_count()},
          {"vertices", mesh.points.size()},
          {"boundary_triangles", mesh.triangles.size()},
          {"boundary_quads", mesh.quads.size()},
          {"volume_by_type", volume},
          {"volume", total},
          {"hex_volume_share", total > 0 ? by_type[static_cast<int>(CellType::Hex)] / total : 0.0},
          {"hex_count_share",
           mesh.cell_count() ? double(mesh.block(CellType::Hex).size()) / double(mesh.cell_count()) : 0.0}};
}

namespace {
// Minimum dihedral angle bins, degrees: [0,5) [5,10) [10,20) ... [80,90) [90,180].
constexpr double kDihedralEdges[] = {0, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90};
int dihedral_bin(double degrees) {
  int bin = 0;
  while (bin + 1 < 11 && degrees >= kDihedralEdges[bin + 1]) ++bin;
  return bin;
}

// The tets split by where their vertices are: with a vertex inside the
// void (neither on a hex, pyramid or prism nor on the mesh's boundary), which
// a void optimiser may move, and with all four on the void's boundary, whose
// shape the void's boundary forces. Counts and how many are below 10 degrees
// (`dihedral`: each tet's minimum dihedral angle, in the mesh's order).
nlohmann::json void_tet_split(const CellMesh& mesh, const std::vector<double>& dihedral) {
  std::vector<char> on_void_boundary(mesh.points.size(), 0);
  for (CellType t : {CellType::Pyramid, CellType::Prism, CellType::Hex})
    for (Index v : mesh.block(t).vertices) on_void_boundary[v] = 1;
  std::map<std::array<Index, 3>, int> triangle_uses;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    const CellTopology& topo = topology(t);
    for (std::size_t i = 0; i < mesh.block(t).size(); ++i)
      for (int f = 0; f < topo.face_count; ++f) {
        if (topo.faces[f].size != 3) continue;
        std::array<Index, 3> key;
        for (int k = 0; k < 3; ++k) key[k] = mesh.cell(t, i)[topo.faces[f].v[k]];
        std::sort(key.begin(), key.end());
        ++triangle_uses[key];
      }
  }
  for (const auto& [key, uses] : triangle_uses)
    if (uses == 1)
      for (Index v : key) on_void_boundary[v] = 1;
  std::size_t inner = 0, inner_below = 0, forced = 0, forced_below = 0;
  double inner_min = 180;
  for (std::size_t i = 0; i < mesh.block(CellType::Tet).size(); ++i) {
    const Index* v = mesh.cell(CellType::Tet, i);
    const double d = dihedral[i];
    if (std::all_of(v, v + 4, [&](Index x) { return on_void_boundary[x] != 0; })) {
      ++forced;
      forced_below += d < 10;
    } else {
      ++inner;
      inner_below += d < 10;
      inner_min = std::min(inner_min, d);
    }
  }
  return {{"with_inner_vertex", inner},
          {"with_inner_vertex_below_10", inner_below},
          {"with_inner_vertex_min_dihedral", inner > 0 ? inner_min : -1.0},
          {"all_on_void_boundary", forced},
          {"all_on_void_boundary_below_10", forced_below}};
}
}  // namespace

nlohmann::json quality_summary(const CellMesh& mesh) {
  nlohmann::json quality = nlohmann::json::object();
  std::vector<double> tet_dihedral;  // per tet, unsorted, for void_tet_split
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    const std::size_t n = mesh.block(t).size();
    if (n == 0) continue;
    std::vector<double> sj(n), cn(n), dihedral(n);
    std::vector<std::size_t> histogram(10, 0), dihedral_histogram(11, 0);
    std::size_t below_10 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      sj[i] = scaled_jacobian(mesh, t, i);
      cn[i] = condition_number(mesh, t, i);
      dihedral[i] = min_dihedral_degrees(mesh, t, i);
      int bin = static_cast<int>(std::floor((sj[i] + 1.0) * 5.0));
      ++histogram[std::clamp(bin, 0, 9)];
      ++dihedral_histogram[dihedral_bin(dihedral[i])];
      below_10 += dihedral[i] < 10;
    }
    if (t == CellType::Tet) tet_dihedral = dihedral;
    std::sort(sj.begin(), sj.end());
    std::sort(cn.begin(), cn.end());
    std::sort(dihedral.begin(), dihedral.end());
    quality[cell_type_name(t)] = {{"scaled_jacobian_min", sj.front()},
                                  {"scaled_jacobian_p01", sj[n / 100]},
                                  {"scaled_jacobian_median", sj[n / 2]},
                                  {"scaled_jacobian_histogram", histogram},
                                  {"histogram_bins", "10 bins of width 0.2 over [-1, 1]"},
                                  {"min_dihedral_min", dihedral.front()},
                                  {"min_dihedral_p01", dihedral[n / 100]},
                                  {"min_dihedral_median", dihedral[n / 2]},
                                  {"min_dihedral_below_10", below_10},
                                  {"min_dihedral_histogram", dihedral_histogram},
                                  {"min_dihedral_bins", "degrees: [0,5) [5,10) [10,20) [20,30) ... [80,90) [90,180]"},
                                  {"condition_number_median", std::isfinite(cn[n / 2]) ? cn[n / 2] : -1.0},
                                  {"condition_number_max", std::isfinite(cn.back()) ? cn.back() : -1.0}};
  }
  if (mesh.block(CellType::Tet).size() > 0) {
    quality["tet"]["on_hex_quad_corners"] = quad_corner_tets(mesh, 0).count;
    quality["tet"]["void"] = void_tet_split(mesh, tet_dihedral);
  }
  return quality;
}

std::vector<io::CellField> quality_fields(const CellMesh& m) {
  io::CellField sj{"scaled_jacobian", {}}, type{"hexgap_cell_type", {}};
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    for (std::size_t i = 0; i < m.block(t).size(); ++i) {
      sj.values.push_back(scaled_jacobian(m, t, i));
      type.values.push_back(ti);
    }
  }
  return {sj, type};
}

Status write_json(const nlohmann::json& j, const std::string& path) {
  return io::write_file_atomically(path, j.dump(2) + "\n");
}

long peak_rss_kib() {
  struct rusage u {};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

}  // namespace hexgap::cli
