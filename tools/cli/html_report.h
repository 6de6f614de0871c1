// The HTML report of a run: one self-contained file that works offline (no
// library, no request): the summary, the stage times as bars, the quality
// histograms per cell type, auto's candidates, and a 3D view of the mesh
// (drag to turn, a clipping plane through the cells, cells coloured by type)
// drawn by a small canvas renderer written here. `hexgap mesh --html` and
// `hexgap report`.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "kernel/cell_mesh.h"

namespace hexgap::cli {

// What the 3D view draws: the points, every distinct face of the cells with
// the one or two cells it bounds, and each cell's type and centroid (the
// clipping plane keeps the cells whose centroid lies on its near side and
// draws the faces between a kept cell and a cut one or the outside).
nlohmann::json view_of(const CellMesh& mesh);

// The page for `report` (hexgap mesh's JSON report) and `view` (view_of, or
// null for no 3D view).
std::string html_report(const nlohmann::json& report, const nlohmann::json& view);

}  // namespace hexgap::cli
