// The compiled part of the Python module `hexgap` (pybind11): numpy arrays in
// and out, the library's own checks and messages, the GIL released during the
// long stages. Cells cross in meshio's names and VTK's node orders
// (tools/io/node_order.h). Every error of the library, and every malformed
// array, raises hexgap.Error with a one-line message; nothing here asserts
// on user data.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <string>

#include "algorithms/frame_field/frame_field.h"
#include "algorithms/models/builtin_part.h"
#include "algorithms/pipeline/mesh_pipeline.h"
#include "algorithms/pipeline/parameterization_sources.h"
#include "robust/tet_mesh_checks.h"
#include "tools/cli/mesh_args.h"
#include "tools/cli/mesh_report.h"
#include "tools/cli/report.h"
#include "tools/cli/validation.h"
#include "tools/io/mesh_io.h"
#include "tools/io/node_order.h"

namespace py = pybind11;
using namespace hexgap;

namespace {

struct HexgapError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T>
T value_or_raise(Result<T> r) {
  if (!r) throw HexgapError(r.error().message);
  return std::move(r).value();
}

py::object as_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

// ---- arrays ---------------------------------------------------------------

using Floats = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<long long, py::array::c_style | py::array::forcecast>;

std::vector<Vec3> points_from(const py::handle& obj) {
  const Floats a = Floats::ensure(obj);
  if (!a || a.ndim() != 2 || a.shape(1) != 3) throw HexgapError("points: expected an array of shape (n, 3)");
  std::vector<Vec3> out(static_cast<std::size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = {r(i, 0), r(i, 1), r(i, 2)};
  return out;
}

// Rows of `width` vertex indices, each in [0, vertices): checked here, so the
// library never sees an index out of range.
std::vector<std::vector<long long>> rows_from(const py::handle& obj, int width, std::size_t vertices,
                                              const std::string& what) {
  const Ints a = Ints::ensure(obj);
  if (!a || a.ndim() != 2 || a.shape(1) != width)
    throw HexgapError(what + ": expected an integer array of shape (n, " + std::to_string(width) + ")");
  std::vector<std::vector<long long>> out(static_cast<std::size_t>(a.shape(0)), std::vector<long long>(width));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (int k = 0; k < width; ++k) {
      const long long v = r(i, k);
      if (v < 0 || static_cast<std::size_t>(v) >= vertices)
        throw HexgapError(what + " row " + std::to_string(i) + ": vertex index " + std::to_string(v) +
                          " out of range (" + std::to_string(vertices) + " points)");
      out[i][k] = v;
    }
  return out;
}

py::array_t<double> points_array(const std::vector<Vec3>& p) {
  py::array_t<double> a({static_cast<py::ssize_t>(p.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < p.size(); ++i) {
    w(i, 0) = p[i].x;
    w(i, 1) = p[i].y;
    w(i, 2) = p[i].z;
  }
  return a;
}

// meshio's name of each cell type, indexed by CellType.
constexpr const char* kMeshioNames[kCellTypeCount] = {"tetra", "pyramid", "wedge", "hexahedron"};

py::dict cells_dict(const CellMesh& m) {
  py::dict cells;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    const std::size_t n = m.block(t).size();
    if (n == 0) continue;
    const int nv = vertex_count(t);
    py::array_t<long long> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(nv)});
    auto w = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < n; ++i) {
      long long in[8], out[8];
      for (int k = 0; k < nv; ++k) in[k] = m.cell(t, i)[k];
      io::permute_nodes(io::Format::Vtk, t, in, out);
      for (int k = 0; k < nv; ++k) w(i, k) = out[k];
    }
    cells[kMeshioNames[ti]] = a;
  }
  return cells;
}

// A cell mesh from points and a dict of meshio-named cell arrays (VTK order).
CellMesh cell_mesh_from(const py::handle& points, const py::dict& cells) {
  CellMesh m;
  m.points = points_from(points);
  for (const auto& [key, value] : cells) {
    const std::string name = py::str(key);
    const auto* found = std::find(std::begin(kMeshioNames), std::end(kMeshioNames), name);
    if (found == std::end(kMeshioNames)) continue;  // faces and lower-dimensional cells: the volume cells decide
    const CellType t = static_cast<CellType>(found - std::begin(kMeshioNames));
    for (const auto& row : rows_from(value, vertex_count(t), m.points.size(), name)) {
      long long internal[8];
      io::permute_nodes(io::Format::Vtk, t, row.data(), internal);
      Index v[8];
      for (int k = 0; k < vertex_count(t); ++k) v[k] = static_cast<Index>(internal[k]);
      m.add_cell(t, v);
    }
  }
  return m;
}

TetMesh tet_mesh_from(const py::handle& points, const py::handle& tets) {
  TetMesh m;
  m.points = points_from(points);
  for (const auto& row : rows_from(tets, 4, m.points.size(), "tets"))
    m.tets.push_back({static_cast<Index>(row[0]), static_cast<Index>(row[1]), static_cast<Index>(row[2]),
                      static_cast<Index>(row[3])});
  return m;
}

PolySurface surface_from(const py::handle& points, const py::handle& triangles) {
  PolySurface s;
  s.points = points_from(points);
  for (const auto& row : rows_from(triangles, 3, s.points.size(), "triangles"))
    s.facets.push_back(
        Facet::triangle(static_cast<Index>(row[0]), static_cast<Index>(row[1]), static_cast<Index>(row[2])));
  return s;
}

// ---- options ----------------------------------------------------------------

// `hexgap mesh`'s arguments from keyword options with the same names (size,
// tet_size, param, ff, seams, fill, hausdorff, feature_angle, ff_free_spread,
// patch_angle, patch_inset, patch_completion, quad_max_fold, quad_min_angle, hex_min_dihedral,
// push, conforming, void_optimise, untangle, tetgen_seconds, tetgen_memory_gib).
cli::MeshArgs mesh_args_from(const py::dict& options) {
  cli::MeshArgs a;
  auto text = [](const py::handle& v) {
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    return py::str(v).cast<std::string>();  // numbers as the command line would spell them
  };
  for (const auto& [key, value] : options) {
    const std::string k = py::str(key);
    if (k == "size")
      a.size = text(value);
    else if (k == "tet_size")
      a.tet_size = text(value);
    else if (k == "param")
      a.param = text(value);
    else if (k == "ff")
      a.ff = text(value);
    else if (k == "seams")
      a.seams = text(value);
    else if (k == "fill")
      a.fill = text(value);
    else if (k == "push")
      a.push = text(value);
    else if (k == "hausdorff")
      a.hausdorff = value.cast<double>();
    else if (k == "feature_angle")
      a.feature_angle = value.cast<double>();
    else if (k == "ff_free_spread")
      a.ff_free_spread = value.cast<double>();
    else if (k == "patch_angle")
      a.patch_angle = value.cast<double>();
    else if (k == "patch_inset")
      a.patch_inset = value.cast<double>();
    else if (k == "patch_completion")
      a.patch_completion = value.cast<double>();
    else if (k == "quad_max_fold")
      a.quad_max_fold = value.cast<double>();
    else if (k == "quad_min_angle")
      a.quad_min_angle = value.cast<double>();
    else if (k == "hex_min_dihedral")
      a.hex_min_dihedral = value.cast<double>();
    else if (k == "conforming")
      a.conforming = value.cast<bool>();
    else if (k == "void_optimise")
      a.no_void_optimise = !value.cast<bool>();
    else if (k == "untangle")
      a.no_untangle = !value.cast<bool>();
    else if (k == "tetgen_seconds") {
      a.tetgen_seconds = value.cast<double>();
      a.tetgen_seconds_given = true;
    } else if (k == "tetgen_memory_gib")
      a.tetgen_memory_gib = value.cast<double>();
    else
      throw HexgapError("unknown option '" + k + "'");
  }
  return a;
}

MeshOptions options_for(const cli::MeshArgs& a, const std::vector<Vec3>& points, bool surface) {
  MeshOptions opt = value_or_raise(cli::mesh_options(a));
  if (!cli::named_param_source(a.param, opt.param_source))
    throw HexgapError("param '" + a.param +
                      "': expected auto, ff, cubecover, pgp, pgp-nocurl, global, axis or none (a map from numpy "
                      "goes to hex_dominant)");
  BoundingBox box;
  for (const Vec3& p : points) box.add(p);
  if (Status st = cli::apply_sizes(a, box.diagonal(), surface, opt); !st) throw HexgapError(st.error().message);
  return opt;
}

// ---- results ------------------------------------------------------------------

py::dict result_dict(const cli::MeshArgs& a, const MeshRun& r, const std::string& source, const nlohmann::json& info,
                     double seconds) {
  py::dict out;
  out["points"] = points_array(r.mesh.points);
  out["cells"] = cells_dict(r.mesh);
  const nlohmann::json report =
      cli::mesh_report(a, r, source, info, {}, cli::output_summary(r.mesh), cli::quality_summary(r.mesh), seconds);
  out["report"] = as_python(report);
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

py::dict mesh(const py::object& points, const py::object& triangles, const py::object& tets, const py::dict& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (points.is_none() != (triangles.is_none() && tets.is_none()) || (!triangles.is_none() && !tets.is_none()))
    throw HexgapError(
        "mesh: give points with either triangles (a closed surface) or tets, or nothing (the built-in part)");
  const cli::MeshArgs a = mesh_args_from(options);
  const ProgressFn quiet = [](const StageRecord&) {};
  nlohmann::json info;
  std::string source = "numpy";
  Result<MeshRun> run = Error{""};
  if (!tets.is_none()) {
    TetMesh m = tet_mesh_from(points, tets);
    const MeshOptions opt = options_for(a, m.points, false);
    info = {{"kind", "tet mesh"}, {"tets", m.tets.size()}, {"vertices", m.points.size()}};
    py::gil_scoped_release unlocked;
    run = mesh_tet_mesh(std::move(m), source, opt, nullptr, quiet);
  } else {
    PolySurface s = points.is_none() ? make_block_with_hole() : surface_from(points, triangles);
    if (points.is_none()) source = "builtin:block_with_hole";
    MeshOptions opt = options_for(a, s.points, true);
    if (points.is_none() && a.param.empty()) opt.param_source = MeshOptions::ParamSource::Axis;  // as the CLI
    info = {{"kind", "surface"}, {"facets", s.facets.size()}, {"vertices", s.points.size()}};
    py::gil_scoped_release unlocked;
    run = mesh_surface(std::move(s), source, opt, quiet);
  }
  const MeshRun r = value_or_raise(std::move(run));
  return result_dict(a, r, source, info, seconds_since(t0));
}

py::dict hex_dominant(const py::object& points, const py::object& tets, const py::object& corners,
                      const py::object& facet_valid, const py::dict& options) {
  const auto t0 = std::chrono::steady_clock::now();
  TetMesh m = tet_mesh_from(points, tets);
  const Floats c = Floats::ensure(corners);
  if (!c || c.ndim() != 3 || c.shape(0) != static_cast<py::ssize_t>(m.tets.size()) || c.shape(1) != 4 ||
      c.shape(2) != 3)
    throw HexgapError("param: expected an array of shape (tets, 4, 3): the (u, v, w) of each tet corner");
  Parameterization p;
  p.corners.resize(m.tets.size());
  p.facet_valid.assign(m.tets.size(), {1, 1, 1, 1});
  auto r = c.unchecked<3>();
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    for (int k = 0; k < 4; ++k) p.corners[t][k] = {r(t, k, 0), r(t, k, 1), r(t, k, 2)};
  if (!facet_valid.is_none()) {
    const Ints f = Ints::ensure(facet_valid);
    if (!f || f.ndim() != 2 || f.shape(0) != static_cast<py::ssize_t>(m.tets.size()) || f.shape(1) != 4)
      throw HexgapError("facet_valid: expected an array of shape (tets, 4)");
    auto fr = f.unchecked<2>();
    for (std::size_t t = 0; t < m.tets.size(); ++t)
      for (int k = 0; k < 4; ++k) p.facet_valid[t][k] = fr(t, k) != 0 ? 1 : 0;
  }
  const cli::MeshArgs a = mesh_args_from(options);  // its param is unused: the map is given
  const MeshOptions opt = options_for(a, m.points, false);
  const nlohmann::json info = {{"kind", "tet mesh"}, {"tets", m.tets.size()}, {"vertices", m.points.size()}};
  const ProgressFn quiet = [](const StageRecord&) {};
  Result<MeshRun> run = Error{""};
  {
    py::gil_scoped_release unlocked;
    run = mesh_tet_mesh(std::move(m), "numpy", opt, &p, quiet);
  }
  return result_dict(a, value_or_raise(std::move(run)), "numpy", info, seconds_since(t0));
}

// ---- stages on their own --------------------------------------------------------

TetMesh checked_tets(const py::object& points, const py::object& tets) {
  TetMesh m = tet_mesh_from(points, tets);
  value_or_raise(check_and_normalise_tet_mesh(m, "tets"));
  return m;
}

py::array_t<double> frames_array(const std::vector<Frame>& frames) {
  py::array_t<double> a({static_cast<py::ssize_t>(frames.size()), py::ssize_t{3}, py::ssize_t{3}});
  auto w = a.mutable_unchecked<3>();
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      w(i, k, 0) = frames[i][k].x;
      w(i, k, 1) = frames[i][k].y;
      w(i, k, 2) = frames[i][k].z;
    }
  return a;
}

py::dict frame_field(const py::object& points, const py::object& tets, const std::string& solve, double feature_angle,
                     double free_spread) {
  const TetMesh m = checked_tets(points, tets);
  FrameFieldOptions fo;
  if (solve != "lbfgs" && solve != "sweeps" && solve != "linear")
    throw HexgapError("solve '" + solve + "': expected lbfgs, sweeps or linear");
  fo.nonlinear = solve == "sweeps";
  fo.lbfgs_iterations = solve == "lbfgs" ? 1000 : 0;
  fo.feature_angle_degrees = feature_angle;
  fo.free_spread_degrees = free_spread;
  FrameField f;
  {
    py::gil_scoped_release unlocked;
    f = compute_frame_field(m, fo);
  }
  py::array_t<long long> sing({static_cast<py::ssize_t>(f.singular_edges.size()), py::ssize_t{2}});
  auto w = sing.mutable_unchecked<2>();
  for (std::size_t i = 0; i < f.singular_edges.size(); ++i) {
    w(i, 0) = f.singular_edges[i][0];
    w(i, 1) = f.singular_edges[i][1];
  }
  py::dict out;
  out["vertex_frames"] = frames_array(f.vertex_frames);
  out["tet_frames"] = frames_array(f.tet_frames);
  out["singular_edges"] = sing;
  out["energy"] = f.energy;
  out["singular_length_diagonals"] = f.singular_length_diagonals;
  out["singular_edges_on_boundary"] = f.singular_edges_on_boundary;
  out["boundary_rotation_p90_degrees"] = f.boundary_rotation_p90_degrees;
  return out;
}

py::dict parameterize(const py::object& points, const py::object& tets, const std::string& method,
                      const std::string& size) {
  const TetMesh m = checked_tets(points, tets);
  cli::MeshArgs a;
  a.param = method;
  a.size = size;
  MeshOptions opt = options_for(a, m.points, false);
  using Source = MeshOptions::ParamSource;
  if (opt.param_source == Source::Auto || opt.param_source == Source::None)
    throw HexgapError("method '" + method + "': expected ff, cubecover, pgp, pgp-nocurl, global or axis");
  if (opt.hex_size <= 0) {
    BoundingBox box;
    for (const Vec3& q : m.points) box.add(q);
    opt.hex_size = default_hex_size(tet_mesh_volume(m), box.diagonal());
  }
  MeshRun run;
  const ProgressFn quiet = [](const StageRecord&) {};
  StageClock clock(run, quiet);
  Parameterization p;
  {
    py::gil_scoped_release unlocked;
    clock.start();
    p = computed_parameterization(run, m, opt, clock);
  }
  py::array_t<double> corners({static_cast<py::ssize_t>(p.size()), py::ssize_t{4}, py::ssize_t{3}});
  py::array_t<bool> valid({static_cast<py::ssize_t>(p.size()), py::ssize_t{4}});
  auto wc = corners.mutable_unchecked<3>();
  auto wv = valid.mutable_unchecked<2>();
  for (std::size_t t = 0; t < p.size(); ++t)
    for (int k = 0; k < 4; ++k) {
      for (int c = 0; c < 3; ++c) wc(t, k, c) = p.corners[t][k][c];
      wv(t, k) = p.facet_valid[t][k] != 0;
    }
  py::dict out;
  out["corners"] = corners;
  out["facet_valid"] = valid;
  out["hex_size"] = opt.hex_size;
  return out;
}

// ---- files and validation ---------------------------------------------------------

py::dict read_file(const std::string& path) {
  py::dict out;
  if (io::is_surface_format(path)) {
    PolySurface s;
    {
      py::gil_scoped_release unlocked;
      s = value_or_raise(io::read_surface(path));
    }
    std::vector<std::array<long long, 3>> tri;
    std::vector<std::array<long long, 4>> quad;
    for (const Facet& f : s.facets) {
      if (f.size() == 3) tri.push_back({f.v[0], f.v[1], f.v[2]});
      if (f.size() == 4) quad.push_back({f.v[0], f.v[1], f.v[2], f.v[3]});
    }
    py::dict cells;
    if (!tri.empty()) cells["triangle"] = py::array(py::cast(tri));
    if (!quad.empty()) cells["quad"] = py::array(py::cast(quad));
    out["points"] = points_array(s.points);
    out["cells"] = cells;
    return out;
  }
  CellMesh m;
  {
    py::gil_scoped_release unlocked;
    m = value_or_raise(io::read_cell_mesh(path));
  }
  out["points"] = points_array(m.points);
  out["cells"] = cells_dict(m);
  return out;
}

void write_file(const std::string& path, const py::object& points, const py::dict& cells, const std::string& encoding,
                bool zlib, const std::string& vtu_header) {
  if (vtu_header != "uint64" && vtu_header != "uint32")
    throw HexgapError("vtu_header '" + vtu_header + "': expected uint64 or uint32");
  const io::CellMeshWriteOptions options{value_or_raise(io::encoding_named(encoding)), zlib, vtu_header == "uint32"};
  const CellMesh m = cell_mesh_from(points, cells);
  py::gil_scoped_release unlocked;
  if (Status st = io::write_cell_mesh(m, path, cli::quality_fields(m), options); !st)
    throw HexgapError(st.error().message);
}

py::object validate(const py::object& mesh, const py::object& points, const py::object& cells,
                    const std::string& surface, double hausdorff, bool allow_hybrid, bool strict) {
  cli::ValidateArgs a;
  a.surface = surface;
  a.hausdorff = hausdorff;
  a.allow_hybrid = allow_hybrid;
  a.strict = strict;
  if (a.hausdorff >= 0 && a.surface.empty()) throw HexgapError("hausdorff needs surface (the reference surface)");
  CellMesh m;
  if (!mesh.is_none()) {
    a.mesh = mesh.cast<std::string>();
    io::CellMeshReadOptions read_options;
    read_options.allow_non_finite_points = true;  // an invalid mesh (vertices.finite), not an unreadable one
    py::gil_scoped_release unlocked;
    m = value_or_raise(io::read_cell_mesh(a.mesh, read_options));
  } else {
    a.mesh = "numpy";
    m = cell_mesh_from(points, cells.cast<py::dict>());
  }
  cli::ValidationRun run;
  {
    py::gil_scoped_release unlocked;
    run = value_or_raise(cli::run_validation(a, m));
  }
  return as_python(cli::validation_report(a, m, run));
}

}  // namespace

PYBIND11_MODULE(_hexgap, m) {
  m.doc() = "hexgap's compiled core; use the hexgap package";
  py::register_exception<HexgapError>(m, "Error", PyExc_ValueError);
  m.def("mesh", &mesh, py::arg("points"), py::arg("triangles"), py::arg("tets"), py::arg("options"));
  m.def("hex_dominant", &hex_dominant, py::arg("points"), py::arg("tets"), py::arg("corners"), py::arg("facet_valid"),
        py::arg("options"));
  m.def("frame_field", &frame_field, py::arg("points"), py::arg("tets"), py::arg("solve"), py::arg("feature_angle"),
        py::arg("free_spread"));
  m.def("parameterize", &parameterize, py::arg("points"), py::arg("tets"), py::arg("method"), py::arg("size"));
  m.def("read", &read_file, py::arg("path"));
  m.def("write", &write_file, py::arg("path"), py::arg("points"), py::arg("cells"), py::arg("encoding"),
        py::arg("zlib"), py::arg("vtu_header"));
  m.def("validate", &validate, py::arg("mesh"), py::arg("points"), py::arg("cells"), py::arg("surface"),
        py::arg("hausdorff"), py::arg("allow_hybrid"), py::arg("strict"));
}
