// The checks of `hexgap validate` as a library step (no printing): the
// mesh's exact checks, the optional reference-surface checks, the quality
// checks, and their JSON report. The command line and the Python module
// share it. Links kernel, robust and io only.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "kernel/cell_mesh.h"
#include "kernel/result.h"
#include "robust/cell_mesh_checks.h"

namespace hexgap::cli {

struct ValidateArgs {  // what `hexgap validate` takes (mesh: the file's name in the report)
  std::string mesh, surface, report;
  double hausdorff = -1;
  bool allow_hybrid = false;
  bool strict = false;  // the quality checks fail the mesh too
  double volume_tolerance = 1e-6;
};

struct ValidationRun {
  CellMeshValidation v;
  std::vector<CheckResult> quality;  // quality.* (fail only with strict)
  double reference_volume = 0;
  std::string hausdorff_verdict;
};

// Validates `mesh` as `hexgap validate` does; an Error when the reference
// surface cannot be read or bounds no solid (bad input, not an invalid mesh).
Result<ValidationRun> run_validation(const ValidateArgs& a, const CellMesh& mesh);

// The verdict: the exact checks (and, with strict, the quality checks) passed.
bool verdict(const ValidateArgs& a, const ValidationRun& run);

// The JSON report of `hexgap validate --report`.
nlohmann::json validation_report(const ValidateArgs& a, const CellMesh& mesh, const ValidationRun& run);

}  // namespace hexgap::cli
