#include "tools/cli/html_report.h"

#include <array>
#include <unordered_map>

#include "kernel/cells.h"
#include "kernel/face_key.h"

namespace hexgap::cli {
namespace {

// The page: the data go in as two JSON literals; the script draws the
// charts as SVG and the mesh on a canvas (painter's algorithm: faces sorted
// back to front, each filled with its cell type's colour and shaded by its
// normal). #status reads "ok" once everything is drawn, or the first error:
// the browser test reads it.
constexpr const char* kPage = R"PAGE(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>hexgap report</title>
<style>
body{font-family:sans-serif;margin:16px;color:#222;max-width:1100px}
h1{font-size:20px;margin:4px 0}h2{font-size:16px;margin:18px 0 6px}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}
th{background:#f2f2f2}td:first-child,th:first-child{text-align:left}
#view{border:1px solid #aaa;cursor:grab;background:#fafafa}
.legend span{display:inline-block;width:12px;height:12px;margin:0 4px 0 12px;vertical-align:middle}
.charts svg{margin-right:18px}
#status{font-size:11px;color:#888}
</style></head><body>
<h1>hexgap report</h1><div id="status">loading</div>
<div id="summary"></div>
<h2>The mesh</h2>
<div id="viewbox"><canvas id="view" width="900" height="560"></canvas><br>
<label>clipping plane <select id="axis"><option value="0">x</option><option value="1">y</option><option value="2">z</option></select>
<input id="clip" type="range" min="0" max="1000" value="1000" style="width:360px"></label>
<span class="legend" id="legend"></span></div>
<h2>Stage times (seconds)</h2><div id="stages"></div>
<h2>Quality per cell type</h2><div class="charts" id="quality"></div>
<h2><code>--param auto</code>: candidates</h2><div id="candidates"></div>
<script>
const REPORT = /*REPORT*/;
const VIEW = /*VIEW*/;
const COLOURS = {hex: "#3b6fd6", prism: "#38a169", pyramid: "#e0b400", tet: "#d9534f"};
const TYPES = ["tet", "pyramid", "prism", "hex"];
const status = document.getElementById("status");
window.onerror = (m) => { status.textContent = "error: " + m; };
function el(tag, attrs, text) {
  const e = document.createElementNS(tag === "svg" || attrs.svg ? "http://www.w3.org/2000/svg" : "http://www.w3.org/1999/xhtml", tag);
  for (const k in attrs) if (k !== "svg") e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  return e;
}
function pct(x) { return (100 * x).toFixed(1) + "%"; }
function table(rows, head) {
  const t = el("table", {});
  const tr = el("tr", {}); head.forEach(h => tr.appendChild(el("th", {}, h))); t.appendChild(tr);
  rows.forEach(r => { const row = el("tr", {}); r.forEach(c => row.appendChild(el("td", {}, String(c)))); t.appendChild(row); });
  return t;
}
function summary() {
  const s = REPORT.summary || {}, c = s.cells || {}, q = REPORT.quad_dominant_boundary || {};
  const rows = [["input", REPORT.input], ["cells", TYPES.map(t => (c[t] || 0) + " " + t).join(", ")],
    ["volume in hexes", pct(REPORT.hex_volume_share || 0)], ["boundary area in quads", pct(REPORT.boundary_quad_area_share || 0)],
    ["hexes on the boundary", REPORT.hexes_on_boundary], ["certified Hausdorff bound", q.used ? q.hausdorff_certified : "the input boundary (0)"],
    ["valid (exact checks)", "yes: every mesh hexgap returns passed them"], ["total time", (REPORT.total_seconds || 0).toFixed(1) + " s"]];
  document.getElementById("summary").appendChild(table(rows, ["", ""]));
}
function bars(items, width) {
  const h = 18, max = Math.max(...items.map(i => i[1]), 1e-9), svg = el("svg", {width: width, height: h * items.length + 4});
  items.forEach(([name, v], k) => {
    svg.appendChild(el("rect", {svg: 1, x: 330, y: k * h + 2, width: Math.max(1, (width - 400) * v / max), height: h - 4, fill: "#3b6fd6"}));
    svg.appendChild(el("text", {svg: 1, x: 0, y: k * h + 14, "font-size": 12}, name.slice(0, 52)));
    svg.appendChild(el("text", {svg: 1, x: 334 + (width - 400) * v / max, y: k * h + 14, "font-size": 12}, v.toFixed(2)));
  });
  return svg;
}
function stages() {
  const total = {};
  (REPORT.stages || []).forEach(s => { total[s.name] = (total[s.name] || 0) + s.seconds; });
  document.getElementById("stages").appendChild(bars(Object.entries(total), 900));
}
function histogram(title, counts, labels, colour) {
  const w = 250, h = 120, svg = el("svg", {width: w, height: h + 40}), max = Math.max(...counts, 1), bw = w / counts.length;
  svg.appendChild(el("text", {svg: 1, x: 0, y: 12, "font-size": 12}, title));
  counts.forEach((c, k) => {
    const bh = h * c / max;
    svg.appendChild(el("rect", {svg: 1, x: k * bw + 1, y: 16 + h - bh, width: bw - 2, height: bh, fill: colour}));
  });
  svg.appendChild(el("text", {svg: 1, x: 0, y: h + 32, "font-size": 10}, labels));
  return svg;
}
function quality() {
  const q = REPORT.quality || {}, box = document.getElementById("quality");
  TYPES.slice().reverse().forEach(t => {
    if (!q[t]) return;
    const div = el("div", {});
    div.appendChild(histogram(t + ": scaled Jacobian", q[t].scaled_jacobian_histogram || [], "-1 ... 1, bins of 0.2", COLOURS[t]));
    if (q[t].min_dihedral_histogram)
      div.appendChild(histogram(t + ": minimum dihedral angle", q[t].min_dihedral_histogram, "0 5 10 20 ... 90 180 degrees", COLOURS[t]));
    box.appendChild(div);
  });
}
function candidates() {
  const a = REPORT.auto, box = document.getElementById("candidates");
  if (!a || !a.candidates) { box.textContent = "not run (the parameterization was named)"; return; }
  box.appendChild(table(a.candidates.map(c => [c.name + (c.name === a.kept ? " (kept)" : ""),
    pct(c.hex_volume_share), pct(c.boundary_quad_area_share)]),
    ["candidate", "volume in hexes", "boundary area in quads"]));
}
// ---- the 3D view
let yaw = 0.6, pitch = 0.5;
function draw() {
  const canvas = document.getElementById("view"), g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  if (!VIEW) { g.fillText("no mesh in this report (hexgap report RUN.json --mesh MESH adds one)", 20, 30); return; }
  const P = VIEW.points, axis = +document.getElementById("axis").value, t = +document.getElementById("clip").value / 1000;
  const lo = VIEW.box[0], hi = VIEW.box[1], cut = lo[axis] + t * (hi[axis] - lo[axis]) + 1e-12 * (hi[axis] - lo[axis]);
  const kept = VIEW.centroids.map(c => c[axis] <= cut);
  const c = [0, 1, 2].map(k => (lo[k] + hi[k]) / 2), r = Math.max(...[0, 1, 2].map(k => hi[k] - lo[k])) || 1;
  const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
  const q = P.map(p => {
    const x = p[0] - c[0], y = p[1] - c[1], z = p[2] - c[2];
    const x1 = cy * x + sy * y, y1 = -sy * x + cy * y;
    return [x1, cp * z - sp * y1, sp * z + cp * y1];
  });
  const s = 0.8 * Math.min(canvas.width, canvas.height) / r, ox = canvas.width / 2, oy = canvas.height / 2;
  const visible = [];
  VIEW.faces.forEach((f, i) => {
    const [a, b] = VIEW.face_cells[i];
    const ka = a >= 0 && kept[a], kb = b >= 0 && kept[b];
    if (ka === kb) return;
    const owner = ka ? a : b;
    let depth = 0; f.forEach(v => { depth += q[v][2]; });
    visible.push([depth / f.length, i, owner, ka]);
  });
  visible.sort((u, v) => v[0] - u[0]);
  visible.forEach(([d, i, owner, firstSide]) => {
    const f = VIEW.faces[i], pts = f.map(v => q[v]);
    const e1 = [0, 1, 2].map(k => pts[1][k] - pts[0][k]), e2 = [0, 1, 2].map(k => pts[2][k] - pts[0][k]);
    let nz = e1[0] * e2[1] - e1[1] * e2[0];
    const len = Math.hypot(e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], nz) || 1;
    const shade = 0.45 + 0.55 * Math.abs(nz / len);
    g.beginPath();
    pts.forEach((p, k) => { const X = ox + s * p[0], Y = oy - s * p[1]; k ? g.lineTo(X, Y) : g.moveTo(X, Y); });
    g.closePath();
    const col = COLOURS[TYPES[VIEW.cell_types[owner]]], n = parseInt(col.slice(1), 16);
    g.fillStyle = "rgb(" + [(n >> 16) & 255, (n >> 8) & 255, n & 255].map(x => Math.round(x * shade)).join(",") + ")";
    g.fill();
    g.strokeStyle = "rgba(0,0,0,0.25)"; g.lineWidth = 0.5; g.stroke();
  });
}
function view() {
  const canvas = document.getElementById("view");
  let drag = null;
  canvas.onmousedown = (e) => { drag = [e.clientX, e.clientY]; };
  window.onmouseup = () => { drag = null; };
  window.onmousemove = (e) => {
    if (!drag) return;
    yaw += 0.01 * (e.clientX - drag[0]); pitch = Math.max(-1.5, Math.min(1.5, pitch + 0.01 * (e.clientY - drag[1])));
    drag = [e.clientX, e.clientY]; draw();
  };
  const hash = new URLSearchParams(location.hash.slice(1));  // e.g. page.html#clip=0.5&axis=1
  if (hash.has("clip")) document.getElementById("clip").value = String(1000 * +hash.get("clip"));
  if (hash.has("axis")) document.getElementById("axis").value = hash.get("axis");
  document.getElementById("clip").oninput = draw;
  document.getElementById("axis").onchange = draw;
  const legend = document.getElementById("legend");
  TYPES.forEach(t => { const s = el("span", {style: "background:" + COLOURS[t]}); legend.appendChild(s); legend.appendChild(document.createTextNode(t)); });
  draw();
}
summary(); view(); stages(); quality(); candidates();
if (status.textContent === "loading") status.textContent = "ok";
</script></body></html>
)PAGE";

// JSON inside a <script>: "</" would end the element.
std::string script_safe(const nlohmann::json& j) {
  std::string s = j.dump();
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

void replace_once(std::string& page, const std::string& marker, const std::string& text) {
  const auto at = page.find(marker);
  if (at != std::string::npos) page.replace(at, marker.size(), text);
}

}  // namespace

nlohmann::json view_of(const CellMesh& mesh) {
  nlohmann::json faces = nlohmann::json::array(), owners = nlohmann::json::array(), types = nlohmann::json::array(),
                 centroids = nlohmann::json::array();
  std::unordered_map<FaceKey, std::size_t, FaceKeyHash> index;  // sorted corners -> face
  long cell = 0;
  for (int ti = 0; ti < kCellTypeCount; ++ti) {
    const CellType t = static_cast<CellType>(ti);
    const CellTopology& topo = topology(t);
    for (std::size_t i = 0; i < mesh.block(t).size(); ++i, ++cell) {
      const Index* v = mesh.cell(t, i);
      Vec3 c{0, 0, 0};
      for (int k = 0; k < vertex_count(t); ++k) c = c + mesh.points[v[k]];
      c = (1.0 / vertex_count(t)) * c;
      types.push_back(ti);
      centroids.push_back({c.x, c.y, c.z});
      for (int f = 0; f < topo.face_count; ++f) {
        const LocalFace& lf = topo.faces[f];
        std::array<Index, 4> ids{};
        nlohmann::json corners = nlohmann::json::array();
        for (int k = 0; k < lf.size; ++k) {
          ids[k] = v[lf.v[k]];
          corners.push_back(ids[k]);
        }
        auto [it, fresh] = index.emplace(make_key(ids, lf.size), faces.size());
        if (fresh) {
          faces.push_back(corners);
          owners.push_back({cell, -1});
        } else {
          owners[it->second][1] = cell;
        }
      }
    }
  }
  BoundingBox box;
  for (const Vec3& p : mesh.points) box.add(p);
  nlohmann::json points = nlohmann::json::array();
  for (const Vec3& p : mesh.points) points.push_back({p.x, p.y, p.z});
  return {{"points", points},       {"faces", faces},
          {"face_cells", owners},   {"cell_types", types},
          {"centroids", centroids}, {"box", {{box.min.x, box.min.y, box.min.z}, {box.max.x, box.max.y, box.max.z}}}};
}

std::string html_report(const nlohmann::json& report, const nlohmann::json& view) {
  std::string page = kPage;
  replace_once(page, "/*REPORT*/", script_safe(report));
  replace_once(page, "/*VIEW*/", view.is_null() ? std::string("null") : script_safe(view));
  return page;
}

}  // namespace hexgap::cli
