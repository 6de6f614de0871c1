#include "tools/cli/report.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>

#include "kernel/quality.h"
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

nlohmann::json quality_summary(const CellMesh& mesh) {
  nlohmann::json quality = nlohmann::json::object();
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    CellType t = static_cast<CellType>(ti);
    const std::size_t n = mesh.block(t).size();
    if (n == 0) continue;
    std::vector<double> sj(n), cn(n);
    std::vector<std::size_t> histogram(10, 0);
    for (std::size_t i = 0; i < n; ++i) {
      sj[i] = scaled_jacobian(mesh, t, i);
      cn[i] = condition_number(mesh, t, i);
      int bin = static_cast<int>(std::floor((sj[i] + 1.0) * 5.0));
      ++histogram[std::clamp(bin, 0, 9)];
    }
    std::sort(sj.begin(), sj.end());
    std::sort(cn.begin(), cn.end());
    quality[cell_type_name(t)] = {{"scaled_jacobian_min", sj.front()},
                                  {"scaled_jacobian_p01", sj[n / 100]},
                                  {"scaled_jacobian_median", sj[n / 2]},
                                  {"scaled_jacobian_histogram", histogram},
                                  {"histogram_bins", "10 bins of width 0.2 over [-1, 1]"},
                                  {"condition_number_median", std::isfinite(cn[n / 2]) ? cn[n / 2] : -1.0},
                                  {"condition_number_max", std::isfinite(cn.back()) ? cn.back() : -1.0}};
  }
  return quality;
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
