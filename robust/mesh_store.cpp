#include "robust/mesh_store.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "kernel/check.h"

namespace hexgap {

const char* op_kind_name(OpKind k) {
  switch (k) {
    case OpKind::SplitEdge:
      return "split_edge";
    case OpKind::SplitFacet:
      return "split_facet";
    case OpKind::TriangulateFacet:
      return "triangulate_facet";
    case OpKind::RemoveVertex:
      return "remove_vertex";
    case OpKind::FlagFacet:
      return "flag_facet";
    case OpKind::FlipEdge:
      return "flip_edge";
  }
  return "?";
}

const char* refusal_name(OpRefusal r) {
  switch (r) {
    case OpRefusal::None:
      return "none";
    case OpRefusal::DeadElement:
      return "dead element";
    case OpRefusal::NotAnEdge:
      return "not an edge of two facets";
    case OpRefusal::AdjacentCorners:
      return "cut between adjacent corners";
    case OpRefusal::TooFewCorners:
      return "too few corners";
    case OpRefusal::NotATriangulation:
      return "not a triangulation";
    case OpRefusal::LockedVertex:
      return "locked vertex";
    case OpRefusal::NonManifold:
      return "would be non-manifold";
    case OpRefusal::NotFinite:
      return "non-finite position";
  }
  return "?";
}

bool StoreFacet::operator==(const StoreFacet& o) const {
  return corners == o.corners && alive == o.alive && valid_param == o.valid_param &&
         provenance.input_facet == o.provenance.input_facet && provenance.created_by == o.provenance.created_by &&
         provenance.removed_vertex == o.provenance.removed_vertex;
}

MeshStore::MeshStore(const PolySurface& input) {
  vertices_.reserve(input.points.size());
  for (const Vec3& p : input.points) vertices_.push_back({p, true});
  star_.resize(vertices_.size());
  locked_.assign(vertices_.size(), 0);
  for (FacetId f = 0; f < static_cast<FacetId>(input.facets.size()); ++f) {
    const Facet& F = input.facets[f];
    std::vector<VertexId> c(F.v.begin(), F.v.begin() + F.size());
    FacetId id = append_facet(std::move(c), Provenance{f, -1, kNone});
    if (f < static_cast<FacetId>(input.valid_param.size())) facets_[id].valid_param = input.valid_param[f] != 0;
  }
}

FacetId MeshStore::append_facet(std::vector<VertexId> corners, const Provenance& p) {
  FacetId id = static_cast<FacetId>(facets_.size());
  for (VertexId v : corners) star_[v].push_back(id);
  facets_.push_back(StoreFacet{std::move(corners), true, true, p});
  return id;
}

std::vector<FacetId> MeshStore::alive_facets() const {
  std::vector<FacetId> out;
  for (FacetId f = 0; f < static_cast<FacetId>(facets_.size()); ++f)
    if (facets_[f].alive) out.push_back(f);
  return out;
}

std::vector<FacetId> MeshStore::facets_around(VertexId v) const {
  std::vector<FacetId> out;
  for (FacetId f : star_.at(v)) {
    if (f >= static_cast<FacetId>(facets_.size()) || !facets_[f].alive) continue;
    const auto& c = facets_[f].corners;
    if (std::find(c.begin(), c.end(), v) != c.end()) out.push_back(f);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

PolySurface MeshStore::triangle_quad_surface(std::vector<FacetId>* facet_ids) const {
  PolySurface s;
  s.points.reserve(vertices_.size());
  for (const auto& v : vertices_) s.points.push_back(v.position);
  if (facet_ids) facet_ids->clear();
  for (FacetId f = 0; f < static_cast<FacetId>(facets_.size()); ++f) {
    const StoreFacet& F = facets_[f];
    if (!F.alive) continue;
    HEXGAP_CHECK_MSG(F.corners.size() == 3 || F.corners.size() == 4,
                     "triangle_quad_surface: a polygon with more than 4 corners");
    s.facets.push_back(F.corners.size() == 3 ? Facet::triangle(F.corners[0], F.corners[1], F.corners[2])
                                             : Facet::quad(F.corners[0], F.corners[1], F.corners[2], F.corners[3]));
    s.valid_param.push_back(F.valid_param);
    s.origin.push_back(F.provenance.input_facet);
    if (facet_ids) facet_ids->push_back(f);
  }
  return s;
}

std::string MeshStore::manifold_problem() const {
  std::map<std::pair<VertexId, VertexId>, int> directed;
  std::map<VertexId, std::vector<std::pair<VertexId, VertexId>>> fans;  // v -> (prev, next) per corner
  for (FacetId f : alive_facets()) {
    const auto& c = facets_[f].corners;
    const int n = static_cast<int>(c.size());
    if (n < 3) return "facet " + std::to_string(f) + " has fewer than 3 corners";
    for (int k = 0; k < n; ++k) {
      VertexId a = c[k], b = c[(k + 1) % n];
      if (a == b) return "facet " + std::to_string(f) + " repeats a vertex";
      if (++directed[{a, b}] > 1)
        return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") used twice in one direction";
      fans[c[k]].push_back({c[(k + n - 1) % n], b});
    }
  }
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first}))
      return "edge (" + std::to_string(e.first) + ", " + std::to_string(e.second) + ") is a border";
  // Each vertex's corners chain into one cycle: next of one corner is prev of another.
  for (const auto& [v, corners] : fans) {
    std::map<VertexId, VertexId> next_of;  // prev -> next
    for (auto [prev, next] : corners) next_of[prev] = next;
    std::size_t steps = 0;
    VertexId start = corners[0].first, x = start;
    do {
      auto it = next_of.find(x);
      if (it == next_of.end()) return "vertex " + std::to_string(v) + " has an open star";
      x = it->second;
      ++steps;
    } while (x != start && steps <= corners.size());
    if (steps != corners.size()) return "vertex " + std::to_string(v) + " is non-manifold (its star is not one fan)";
  }
  return "";
}

bool MeshStore::would_duplicate_edge(const std::vector<std::vector<VertexId>>& polys,
                                     const std::vector<FacetId>& replaced) const {
  // A new directed edge must not already exist in a facet that survives.
  std::set<std::pair<VertexId, VertexId>> fresh;
  for (const auto& p : polys)
    for (std::size_t k = 0; k < p.size(); ++k) {
      auto e = std::make_pair(p[k], p[(k + 1) % p.size()]);
      if (!fresh.insert(e).second) return true;
    }
  for (const auto& e : fresh)
    for (FacetId g : facets_around(e.first)) {
      if (std::find(replaced.begin(), replaced.end(), g) != replaced.end()) continue;
      const auto& c = facets_[g].corners;
      for (std::size_t k = 0; k < c.size(); ++k)
        if (c[k] == e.first && c[(k + 1) % c.size()] == e.second) return true;
    }
  return false;
}

OpRefusal MeshStore::split_edge(VertexId a, VertexId b, Vec3 position, VertexId* created) {
  if (a < 0 || b < 0 || a >= static_cast<VertexId>(vertices_.size()) || b >= static_cast<VertexId>(vertices_.size()) ||
      !vertices_[a].alive || !vertices_[b].alive)
    return OpRefusal::DeadElement;
  if (!is_finite(position)) return OpRefusal::NotFinite;
  // The facets holding edge a->b and b->a.
  std::vector<std::pair<FacetId, int>> hits;  // facet, position of the edge start
  for (FacetId f : facets_around(a)) {
    const auto& c = facets_[f].corners;
    for (std::size_t k = 0; k < c.size(); ++k) {
      VertexId x = c[k], y = c[(k + 1) % c.size()];
      if ((x == a && y == b) || (x == b && y == a)) hits.push_back({f, static_cast<int>(k)});
    }
  }
  if (hits.size() != 2) return OpRefusal::NotAnEdge;
  Operation op{OpKind::SplitEdge, {}, {}, {}, {}, {}, {}};
  VertexId v = static_cast<VertexId>(vertices_.size());
  vertices_.push_back({position, true});
  star_.emplace_back();
  locked_.push_back(0);
  op.created_vertices.push_back(v);
  for (auto [f, k] : hits) {
    auto& c = facets_[f].corners;
    op.edited.push_back({f, c});
    c.insert(c.begin() + k + 1, v);
    star_[v].push_back(f);
  }
  log_.push_back(std::move(op));
  if (created) *created = v;
  return OpRefusal::None;
}

OpRefusal MeshStore::split_facet(FacetId f, int i, int j, FacetId* first, FacetId* second) {
  if (f < 0 || f >= static_cast<FacetId>(facets_.size()) || !facets_[f].alive) return OpRefusal::DeadElement;
  const auto c = facets_[f].corners;
  const int n = static_cast<int>(c.size());
  if (n < 4) return OpRefusal::TooFewCorners;
  if (i < 0 || j < 0 || i >= n || j >= n || i == j) return OpRefusal::AdjacentCorners;
  if (i > j) std::swap(i, j);
  if (j - i == 1 || (i == 0 && j == n - 1)) return OpRefusal::AdjacentCorners;
  std::vector<VertexId> p1(c.begin() + i, c.begin() + j + 1), p2(c.begin() + j, c.end());
  p2.insert(p2.end(), c.begin(), c.begin() + i + 1);
  if (would_duplicate_edge({p1, p2}, {f})) return OpRefusal::NonManifold;
  Operation op{OpKind::SplitFacet, {f}, {}, {}, {}, {}, {}};
  Provenance prov{facets_[f].provenance.input_facet, static_cast<std::int64_t>(log_.size()), kNone};
  const bool flag = facets_[f].valid_param;
  facets_[f].alive = false;
  FacetId a = append_facet(std::move(p1), prov), b = append_facet(std::move(p2), prov);
  facets_[a].valid_param = facets_[b].valid_param = flag;
  op.created = {a, b};
  log_.push_back(std::move(op));
  if (first) *first = a;
  if (second) *second = b;
  return OpRefusal::None;
}

namespace {
// True when the triangles tile the oriented boundary loop exactly: every loop
// edge is used once in its direction, every other edge twice in opposite
// directions, and Euler's count matches a disc (T = V - 2 + interior vertices... here
// no interior vertex: T = n - 2).
bool tiles_polygon(const std::vector<VertexId>& loop, const std::vector<std::array<VertexId, 3>>& tris) {
  if (tris.size() + 2 != loop.size()) return false;
  std::map<std::pair<VertexId, VertexId>, int> directed;
  std::set<VertexId> allowed(loop.begin(), loop.end());
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) {
      if (!allowed.count(t[k]) || t[k] == t[(k + 1) % 3]) return false;
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (std::size_t k = 0; k < loop.size(); ++k) {
    auto e = std::make_pair(loop[k], loop[(k + 1) % loop.size()]);
    if (!directed.count(e) || directed.count({e.second, e.first})) return false;
    directed.erase(e);
  }
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) return false;
  return true;
}
}  // namespace

OpRefusal MeshStore::triangulate_facet(FacetId f, const std::vector<std::array<int, 3>>& triangles) {
  if (f < 0 || f >= static_cast<FacetId>(facets_.size()) || !facets_[f].alive) return OpRefusal::DeadElement;
  const auto c = facets_[f].corners;
  std::vector<std::array<VertexId, 3>> tris;
  for (const auto& t : triangles) {
    for (int k : t)
      if (k < 0 || k >= static_cast<int>(c.size())) return OpRefusal::NotATriangulation;
    tris.push_back({c[t[0]], c[t[1]], c[t[2]]});
  }
  if (!tiles_polygon(c, tris)) return OpRefusal::NotATriangulation;
  std::vector<std::vector<VertexId>> polys;
  for (const auto& t : tris) polys.push_back({t[0], t[1], t[2]});
  if (would_duplicate_edge(polys, {f})) return OpRefusal::NonManifold;
  replace_facets(OpKind::TriangulateFacet, {f}, std::move(polys), kNone);
  return OpRefusal::None;
}

void MeshStore::replace_facets(OpKind kind, const std::vector<FacetId>& old_facets,
                               std::vector<std::vector<VertexId>> polys, VertexId removed) {
  Operation op{kind, old_facets, {}, {}, {}, {}, {}};
  if (removed != kNone) op.killed_vertices.push_back(removed);
  Provenance prov{facets_[old_facets[0]].provenance.input_facet, static_cast<std::int64_t>(log_.size()), removed};
  bool flag = true;  // a new facet is valid when every facet it replaces was
  for (FacetId f : old_facets) {
    flag = flag && facets_[f].valid_param;
    facets_[f].alive = false;
  }
  if (removed != kNone) vertices_[removed].alive = false;
  for (auto& p : polys) {
    FacetId id = append_facet(std::move(p), prov);
    facets_[id].valid_param = flag;
    op.created.push_back(id);
  }
  log_.push_back(std::move(op));
}

OpRefusal MeshStore::remove_vertex(VertexId v, const std::vector<std::array<VertexId, 3>>& triangles) {
  if (v < 0 || v >= static_cast<VertexId>(vertices_.size()) || !vertices_[v].alive) return OpRefusal::DeadElement;
  if (is_locked(v)) return OpRefusal::LockedVertex;
  std::vector<FacetId> star = facets_around(v);
  if (star.empty()) return OpRefusal::NotATriangulation;
  std::vector<VertexId> loop = link_loop(v);
  if (loop.empty()) return OpRefusal::NonManifold;
  if (!tiles_polygon(loop, triangles)) return OpRefusal::NotATriangulation;
  std::vector<std::vector<VertexId>> polys;
  for (const auto& t : triangles) polys.push_back({t[0], t[1], t[2]});
  if (would_duplicate_edge(polys, star)) return OpRefusal::NonManifold;
  replace_facets(OpKind::RemoveVertex, star, std::move(polys), v);
  return OpRefusal::None;
}

OpRefusal MeshStore::flip_edge(VertexId a, VertexId b, FacetId* first) {
  const auto nv = static_cast<VertexId>(vertices_.size());
  if (a < 0 || b < 0 || a >= nv || b >= nv || !vertices_[a].alive || !vertices_[b].alive) return OpRefusal::DeadElement;
  // The triangle holding a->b (apex c) and the one holding b->a (apex d).
  FacetId f = kNone, g = kNone;
  VertexId c = kNone, d = kNone;
  int holders = 0;
  for (FacetId h : facets_around(a)) {
    const auto& k = facets_[h].corners;
    const int n = static_cast<int>(k.size());
    for (int i = 0; i < n; ++i) {
      const VertexId from = k[i], to = k[(i + 1) % n];
      if (!((from == a && to == b) || (from == b && to == a))) continue;
      ++holders;
      if (n != 3) return OpRefusal::NotATriangulation;
      (from == a ? f : g) = h;
      (from == a ? c : d) = k[(i + 2) % 3];
    }
  }
  if (holders != 2 || f == kNone || g == kNone) return OpRefusal::NotAnEdge;
  if (c == d) return OpRefusal::NonManifold;
  for (VertexId v : {a, b, c, d})
    if (is_locked(v)) return OpRefusal::LockedVertex;
  // The quadrilateral's loop is b, c, a, d; its other diagonal is c-d.
  std::vector<std::vector<VertexId>> polys{{b, c, d}, {c, a, d}};
  if (would_duplicate_edge(polys, {f, g})) return OpRefusal::NonManifold;
  replace_facets(OpKind::FlipEdge, {f, g}, std::move(polys), kNone);
  if (first) *first = static_cast<FacetId>(facets_.size() - 2);
  return OpRefusal::None;
}

std::vector<VertexId> MeshStore::link_loop(VertexId v) const {
  // In each star facet, the corners after v up to the one before it; chained.
  std::vector<FacetId> star = facets_around(v);
  if (star.empty()) return {};
  std::map<VertexId, std::vector<VertexId>> chain;  // first vertex after v -> path to the last before v
  for (FacetId f : star) {
    const auto& c = facets_[f].corners;
    const int n = static_cast<int>(c.size());
    int k = static_cast<int>(std::find(c.begin(), c.end(), v) - c.begin());
    std::vector<VertexId> path;
    for (int s = 1; s < n; ++s) path.push_back(c[(k + s) % n]);
    if (!chain.emplace(path.front(), path).second) return {};
  }
  std::vector<VertexId> loop;
  VertexId start = chain.begin()->first, x = start;
  std::size_t used = 0;
  for (std::size_t guard = 0; guard <= star.size(); ++guard) {
    auto it = chain.find(x);
    if (it == chain.end()) return {};
    loop.insert(loop.end(), it->second.begin(), it->second.end() - 1);
    x = it->second.back();
    ++used;
    if (x == start) break;
  }
  if (x != start || used != star.size() || loop.size() < 3) return {};
  std::set<VertexId> unique_loop(loop.begin(), loop.end());
  if (unique_loop.size() != loop.size()) return {};
  return loop;
}

OpRefusal MeshStore::flag_facet(FacetId f, bool valid_param) {
  if (f < 0 || f >= static_cast<FacetId>(facets_.size()) || !facets_[f].alive) return OpRefusal::DeadElement;
  Operation op{OpKind::FlagFacet, {}, {}, {}, {}, {}, {{f, facets_[f].valid_param}}};
  facets_[f].valid_param = valid_param;
  log_.push_back(std::move(op));
  return OpRefusal::None;
}

void MeshStore::undo(const Operation& op) {
  for (auto it = op.created.rbegin(); it != op.created.rend(); ++it) {
    HEXGAP_CHECK(*it == static_cast<FacetId>(facets_.size()) - 1);
    // Its star entries were the last ones pushed (operations are undone in
    // reverse order): dropped, so that stars do not grow with every
    // rolled-back attempt (an entry left behind would only be filtered).
    for (VertexId c : facets_.back().corners)
      if (c >= 0 && c < static_cast<VertexId>(star_.size()) && !star_[c].empty() && star_[c].back() == *it)
        star_[c].pop_back();
    facets_.pop_back();
  }
  for (FacetId f : op.killed) facets_[f].alive = true;
  for (auto it = op.edited.rbegin(); it != op.edited.rend(); ++it) facets_[it->first].corners = it->second;
  for (auto it = op.created_vertices.rbegin(); it != op.created_vertices.rend(); ++it) {
    HEXGAP_CHECK(*it == static_cast<VertexId>(vertices_.size()) - 1);
    HEXGAP_CHECK_MSG(!locked_.back(), "a vertex created inside a rolled-back transaction was locked");
    vertices_.pop_back();
    star_.pop_back();
    locked_.pop_back();
  }
  for (VertexId v : op.killed_vertices) vertices_[v].alive = true;
  for (auto [f, flag] : op.old_flags) facets_[f].valid_param = flag;
}

void MeshStore::rollback(std::size_t mark) {
  HEXGAP_CHECK(mark <= log_.size());
  while (log_.size() > mark) {
    undo(log_.back());
    log_.pop_back();
  }
  ++rollbacks_;
}

void MeshStore::commit(std::size_t mark) { HEXGAP_CHECK(mark <= log_.size()); }

bool MeshStore::lock_vertex(VertexId v) {
  HEXGAP_CHECK(v >= 0 && v < static_cast<VertexId>(vertices_.size()));
  if (locked_[v]) return false;
  locked_[v] = 1;
  ++locked_count_;
  return true;
}

std::vector<VertexId> MeshStore::compact() {
  std::vector<VertexId> vmap(vertices_.size(), kNone);
  std::vector<StoreVertex> nv;
  std::vector<char> nl;
  for (VertexId v = 0; v < static_cast<VertexId>(vertices_.size()); ++v)
    if (vertices_[v].alive) {
      vmap[v] = static_cast<VertexId>(nv.size());
      nv.push_back(vertices_[v]);
      nl.push_back(locked_[v]);
    }
  std::vector<StoreFacet> nf;
  for (StoreFacet& f : facets_)
    if (f.alive) {
      for (VertexId& c : f.corners) c = vmap[c];
      f.provenance.created_by = -1;
      nf.push_back(std::move(f));
    }
  vertices_ = std::move(nv);
  locked_ = std::move(nl);
  facets_ = std::move(nf);
  star_.assign(vertices_.size(), {});
  for (FacetId f = 0; f < static_cast<FacetId>(facets_.size()); ++f)
    for (VertexId c : facets_[f].corners) star_[c].push_back(f);
  log_.clear();
  return vmap;
}

}  // namespace hexgap
