// JSON reports of the command line (nlohmann-json), written atomically.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kernel/cell_mesh.h"
#include "kernel/result.h"
#include "tools/io/mesh_io.h"

namespace hexgap::cli {

// Counts per cell type and volume shares of a mesh.
nlohmann::json cell_summary(const CellMesh& mesh);
// Shape quality per cell type (reported, not judged): scaled Jacobian
// min / 1st percentile / median and a 10-bin histogram over [-1, 1],
// condition number median / max.
nlohmann::json quality_summary(const CellMesh& mesh);
// The per-cell fields every written mesh carries: scaled_jacobian and
// hexgap_cell_type (kernel/cells.h's numbering), in the writers' cell order.
std::vector<io::CellField> quality_fields(const CellMesh& mesh);
Status write_json(const nlohmann::json& j, const std::string& path);
// Peak resident memory of this process (KiB).
long peak_rss_kib();

}  // namespace hexgap::cli
