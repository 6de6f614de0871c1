// The JSON report of `hexgap mesh --report` (built with nlohmann-json; the
// field names are documented by the report itself and read by scripts/).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algorithms/pipeline/mesh_pipeline.h"
#include "tools/cli/mesh_args.h"

namespace hexgap::cli {

// Cells by type and the two shares the output is judged by, the boundary's
// measured as `hexgap validate` does.
nlohmann::json output_summary(const CellMesh& mesh);

// `summary` and `quality` as cell_summary / quality_summary made them (with
// the boundary's shares added to the summary).
nlohmann::json mesh_report(const MeshArgs& a, const MeshRun& r, const std::string& source,
                           const nlohmann::json& input_info, const std::vector<std::string>& outputs,
                           const nlohmann::json& summary, const nlohmann::json& quality, double total_seconds);

}  // namespace hexgap::cli
