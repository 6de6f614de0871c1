// `hexgap mesh`'s arguments and the pure step from them to the library's
// options: every value checked, nothing read or written (tests call it).
#pragma once
#include <string>
#include <vector>

#include "algorithms/pipeline/mesh_pipeline.h"
#include "kernel/result.h"

namespace hexgap::cli {

struct MeshArgs {
  std::string input;
  std::vector<std::string> outputs;
  std::string encoding = "auto";  // io::encoding_named
  bool zlib = false;
  std::string vtu_header = "uint64";  // or "uint32"
  std::string size, tet_size, param, report, html, ff = "lbfgs", seams = "glue", save_param, fill;
  double hausdorff = -1;
  double feature_angle = 60;
  double ff_free_spread = 10;    // degrees; 0: every smooth boundary vertex aligned to its normal
  double patch_angle = 0;        // 0: the maps' default (30)
  double patch_inset = -1;       // < 0: the maps' default (0)
  double patch_completion = 45;  // FrameAlignedOptions::completion_angle_degrees (0: off)
  double quad_max_fold = 180, quad_min_angle = 0, hex_min_dihedral = 0;
  std::string push = "0.7";  // the outer hexes' scaled-Jacobian floor, or "off"
  bool conforming = false;
  bool no_void_optimise = false;
  bool no_untangle = false;
  double tetgen_seconds = 600;
  bool tetgen_seconds_given = false;
  double tetgen_memory_gib = 8;
};

// The options of a run from its arguments; the sizes (which need the input's
// bounding box) and the parameterization source are set by the caller
// (parse_size, named_param_source). An error names the argument and what it expects.
Result<MeshOptions> mesh_options(const MeshArgs& a);

// "--size 0.1" (model units) or "--size 2%" (of `diagonal`); "" gives 0 (the default).
bool parse_size(const std::string& text, double diagonal, double& out);

// --size (and, for a surface input, --tet-size) into `opt`, against the
// input's bounding-box diagonal; an error names the argument.
Status apply_sizes(const MeshArgs& a, double diagonal, bool surface, MeshOptions& opt);

// The parameterizations named on the command line ("" is auto); false for
// anything else, which is a file name.
bool named_param_source(const std::string& name, MeshOptions::ParamSource& out);

}  // namespace hexgap::cli
