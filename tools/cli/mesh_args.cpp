#include "tools/cli/mesh_args.h"

#include <cmath>
#include <cstdlib>

namespace hexgap::cli {

Result<MeshOptions> mesh_options(const MeshArgs& a) {
  if (a.ff != "linear" && a.ff != "sweeps" && a.ff != "lbfgs")
    return Error{"--ff '" + a.ff + "': expected lbfgs, sweeps or linear"};
  if (a.seams != "glue" && a.seams != "cut") return Error{"--seams '" + a.seams + "': expected glue or cut"};
  if (!a.fill.empty() && a.fill != "tetgen" && a.fill != "recombine")
    return Error{"--fill '" + a.fill + "': expected tetgen or recombine"};
  const std::string fill = !a.fill.empty() ? a.fill : "recombine";
  if (!(a.feature_angle > 0 && a.feature_angle < 180))
    return Error{"--feature-angle " + std::to_string(a.feature_angle) +
                 ": expected degrees strictly between 0 and 180"};
  if (!(a.ff_free_spread >= 0 && a.ff_free_spread < 90))
    return Error{"--ff-free-spread " + std::to_string(a.ff_free_spread) + ": expected degrees in [0, 90) (0: off)"};
  if (!(a.patch_angle >= 0 && a.patch_angle < 90))
    return Error{"--patch-angle " + std::to_string(a.patch_angle) + ": expected degrees in [0, 90) (0: the default)"};
  if (!(a.patch_completion >= 0 && a.patch_completion < 90))
    return Error{"--patch-completion " + std::to_string(a.patch_completion) + ": expected degrees in [0, 90) (0: off)"};
  if (a.patch_inset != -1 && !(a.patch_inset >= 0 && a.patch_inset < 0.5))
    return Error{"--patch-inset " + std::to_string(a.patch_inset) + ": expected a fraction of a cell in [0, 0.5)"};
  if (!(a.quad_max_fold > 0 && a.quad_max_fold <= 180))
    return Error{"--quad-max-fold " + std::to_string(a.quad_max_fold) + ": expected degrees in (0, 180]"};
  if (!(a.quad_min_angle >= 0 && a.quad_min_angle < 90))
    return Error{"--quad-min-angle " + std::to_string(a.quad_min_angle) + ": expected degrees in [0, 90)"};
  if (!(a.hex_min_dihedral >= 0 && a.hex_min_dihedral < 90))
    return Error{"--hex-min-dihedral " + std::to_string(a.hex_min_dihedral) + ": expected degrees in [0, 90)"};
  double push_floor = std::nan("");
  if (a.push != "off") {
    char* end = nullptr;
    push_floor = std::strtod(a.push.c_str(), &end);
    if (a.push.empty() || *end != '\0' || !(push_floor >= 0 && push_floor <= 1))
      return Error{"--push '" + a.push + "': expected a scaled Jacobian in [0, 1] or off"};
  }
  MeshOptions opt;
  opt.ff_solve = a.ff == "linear"   ? MeshOptions::FieldSolve::Linear
                 : a.ff == "sweeps" ? MeshOptions::FieldSolve::Sweeps
                                    : MeshOptions::FieldSolve::Lbfgs;
  opt.glue_seams = a.seams == "glue";
  opt.feature_angle_degrees = a.feature_angle;
  opt.ff_free_spread_degrees = a.ff_free_spread;
  opt.patch_angle_degrees = a.patch_angle;
  opt.patch_inset = a.patch_inset;
  opt.patch_completion_degrees = a.patch_completion;
  opt.quad_filter.max_fold_degrees = a.quad_max_fold;
  opt.quad_filter.min_corner_degrees = a.quad_min_angle;
  opt.hex_min_dihedral = a.hex_min_dihedral;
  opt.push_min_scaled_jacobian = push_floor;
  opt.hausdorff = a.hausdorff;
  opt.conforming = a.conforming;
  opt.optimise_void = !a.no_void_optimise;
  opt.untangle_map = !a.no_untangle;
  opt.fill = fill == "recombine" ? MeshOptions::Fill::Recombine : MeshOptions::Fill::Tetgen;
  opt.limits.seconds = a.tetgen_seconds;
  if (a.tetgen_seconds_given) opt.void_fill_seconds = a.tetgen_seconds;  // the user's limit for every call
  opt.limits.memory_bytes = static_cast<std::size_t>(a.tetgen_memory_gib * double(1ull << 30));
  return opt;
}

bool parse_size(const std::string& text, double diagonal, double& out) {
  if (text.empty()) {
    out = 0;
    return true;
  }
  try {
    std::size_t used = 0;
    bool percent = text.back() == '%';
    double v = std::stod(percent ? text.substr(0, text.size() - 1) : text, &used);
    if (used != text.size() - (percent ? 1 : 0) || !(v > 0) || !std::isfinite(v)) return false;
    out = percent ? v / 100.0 * diagonal : v;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

Status apply_sizes(const MeshArgs& a, double diagonal, bool surface, MeshOptions& opt) {
  if (surface && !parse_size(a.tet_size, diagonal, opt.tet_size))
    return Error{"--tet-size '" + a.tet_size + "' is not a positive length or percentage"};
  if (!parse_size(a.size, diagonal, opt.hex_size))
    return Error{"--size '" + a.size + "' is not a positive length or percentage"};
  return ok_status();
}

bool named_param_source(const std::string& name, MeshOptions::ParamSource& out) {
  if (name.empty() || name == "auto")
    out = MeshOptions::ParamSource::Auto;
  else if (name == "ff" || name == "cubecover")
    out = MeshOptions::ParamSource::FrameField;
  else if (name == "pgp")
    out = MeshOptions::ParamSource::Pgp;
  else if (name == "pgp-nocurl")
    out = MeshOptions::ParamSource::PgpNoCurl;
  else if (name == "axis")
    out = MeshOptions::ParamSource::Axis;
  else if (name == "global")
    out = MeshOptions::ParamSource::Global;
  else if (name == "none")
    out = MeshOptions::ParamSource::None;
  else
    return false;
  return true;
}

}  // namespace hexgap::cli
