#include "robust/tet_store.h"

#include <algorithm>
#include <cmath>

#include "kernel/check.h"
#include "kernel/predicates.h"

namespace hexgap {

namespace {

using OrientedFace = std::array<Index, 3>;

// The same oriented face whatever corner it starts from (smallest id first).
OrientedFace normalised(OrientedFace f) {
  const int first = static_cast<int>(std::min_element(f.begin(), f.end()) - f.begin());
  return {f[first], f[(first + 1) % 3], f[(first + 2) % 3]};
}

OrientedFace reversed(const OrientedFace& f) { return normalised({f[0], f[2], f[1]}); }

bool positive(const std::vector<Vec3>& p, const Tet& t) {
  return orient3d(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) == Sign::Positive;
}

bool finite(Vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

}  // namespace

// A face and its reverse cancel in pairs.
std::vector<OrientedFace> oriented_boundary(const std::vector<Tet>& tets) {
  std::vector<OrientedFace> faces;
  faces.reserve(4 * tets.size());
  for (const Tet& t : tets)
    for (const auto& f : kTetOutwardFace) faces.push_back(normalised({t[f[0]], t[f[1]], t[f[2]]}));
  std::sort(faces.begin(), faces.end());
  std::vector<char> cancelled(faces.size(), 0);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (cancelled[i]) continue;
    const OrientedFace r = reversed(faces[i]);
    auto [lo, hi] = std::equal_range(faces.begin(), faces.end(), r);
    for (auto it = lo; it != hi; ++it) {
      const std::size_t j = static_cast<std::size_t>(it - faces.begin());
      if (!cancelled[j] && j != i) {
        cancelled[i] = cancelled[j] = 1;
        break;
      }
    }
  }
  std::vector<OrientedFace> out;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (!cancelled[i]) out.push_back(faces[i]);
  return out;
}

const char* tet_refusal_name(TetRefusal r) {
  switch (r) {
    case TetRefusal::None:
      return "none";
    case TetRefusal::DeadTet:
      return "dead or repeated tet";
    case TetRefusal::BadVertex:
      return "unknown vertex";
    case TetRefusal::NotPositive:
      return "not strictly positive";
    case TetRefusal::BoundaryChanged:
      return "boundary changed";
    case TetRefusal::LockedVertex:
      return "locked vertex";
    case TetRefusal::NotFinite:
      return "non-finite position";
  }
  return "?";
}

TetStore::TetStore(std::vector<Vec3> points, const std::vector<Tet>& tets) : points_(std::move(points)) {
  star_.resize(points_.size());
  locked_.assign(points_.size(), 0);
  for (const Tet& t : tets) {
    for (Index v : t) HEXGAP_CHECK(v >= 0 && v < static_cast<Index>(points_.size()));
    append(t);
  }
}

TetId TetStore::append(const Tet& t) {
  const TetId id = static_cast<TetId>(tets_.size());
  tets_.push_back(t);
  alive_.push_back(1);
  for (Index v : t) star_[v].push_back(id);
  return id;
}

std::vector<Tet> TetStore::alive_tets() const {
  std::vector<Tet> out;
  for (std::size_t t = 0; t < tets_.size(); ++t)
    if (alive_[t]) out.push_back(tets_[t]);
  return out;
}

std::vector<TetId> TetStore::tets_around(Index v) const {
  std::vector<TetId> out;
  for (TetId t : star_.at(v))
    if (alive_[t]) out.push_back(t);
  return out;
}

std::vector<TetId> TetStore::tets_around(Index a, Index b) const {
  std::vector<TetId> out;
  for (TetId t : star_.at(a))
    if (alive_[t] && std::find(tets_[t].begin(), tets_[t].end(), b) != tets_[t].end()) out.push_back(t);
  return out;
}

TetId TetStore::across(TetId t, int k) const {
  const Tet& T = tets_.at(t);
  const Index a = T[(k + 1) % 4], b = T[(k + 2) % 4], c = T[(k + 3) % 4];
  for (TetId u : star_[a]) {
    if (u == t || !alive_[u]) continue;
    const Tet& U = tets_[u];
    auto has = [&](Index x) { return std::find(U.begin(), U.end(), x) != U.end(); };
    if (has(b) && has(c)) return u;
  }
  return kNone;
}

bool TetStore::same_state(const TetStore& o) const {
  if (points_.size() != o.points_.size() || tets_ != o.tets_ || alive_ != o.alive_) return false;
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (!same_coordinates(points_[i], o.points_[i])) return false;
  return true;
}

// Checks first (exact), mutates last.
TetRefusal TetStore::replace(const std::vector<TetId>& old, const std::vector<Tet>& fresh,
                             std::vector<TetId>* created) {
  std::vector<Tet> old_tets;
  for (TetId t : old) {
    if (!alive(t) || std::count(old.begin(), old.end(), t) != 1) return TetRefusal::DeadTet;
    old_tets.push_back(tets_[t]);
  }
  for (const Tet& t : fresh)
    for (Index v : t)
      if (v < 0 || v >= static_cast<Index>(points_.size())) return TetRefusal::BadVertex;
  for (const Tet& t : fresh)
    if (!positive(points_, t)) return TetRefusal::NotPositive;
  if (oriented_boundary(old_tets) != oriented_boundary(fresh)) return TetRefusal::BoundaryChanged;
  Move m;
  m.killed = old;
  m.first_created = tets_.size();
  m.created = fresh.size();
  for (TetId t : old) alive_[t] = 0;
  if (created) created->clear();
  for (const Tet& t : fresh) {
    const TetId id = append(t);
    if (created) created->push_back(id);
  }
  log_.push_back(std::move(m));
  return TetRefusal::None;
}

// Checks first (exact), mutates last. A vertex on the region's boundary is
// refused: its star's boundary holds faces through it, which would move.
TetRefusal TetStore::move(Index v, Vec3 p) {
  if (v < 0 || v >= static_cast<Index>(points_.size())) return TetRefusal::BadVertex;
  if (is_locked(v)) return TetRefusal::LockedVertex;
  if (!finite(p)) return TetRefusal::NotFinite;
  const std::vector<TetId> star = tets_around(v);
  std::vector<Tet> tets;
  for (TetId t : star) tets.push_back(tets_[t]);
  for (const OrientedFace& f : oriented_boundary(tets))
    if (std::find(f.begin(), f.end(), v) != f.end()) return TetRefusal::BoundaryChanged;
  const Vec3 before = points_[v];
  points_[v] = p;
  const bool all_positive = std::all_of(tets.begin(), tets.end(), [&](const Tet& t) { return positive(points_, t); });
  points_[v] = before;
  if (!all_positive) return TetRefusal::NotPositive;
  Move m;
  m.first_created = tets_.size();
  m.moved = v;
  m.old_position = before;
  points_[v] = p;
  log_.push_back(m);
  return TetRefusal::None;
}

void TetStore::undo(const Move& m) {
  if (m.moved != kNone) points_[m.moved] = m.old_position;
  // The created tets are the last ones appended: drop them and their star entries.
  for (std::size_t t = m.first_created + m.created; t-- > m.first_created;) {
    for (Index v : tets_[t]) {
      HEXGAP_CHECK(!star_[v].empty() && star_[v].back() == static_cast<TetId>(t));
      star_[v].pop_back();
    }
  }
  tets_.resize(m.first_created);
  alive_.resize(m.first_created);
  for (TetId t : m.killed) alive_[t] = 1;
}

void TetStore::rollback(std::size_t mark) {
  HEXGAP_CHECK(mark <= log_.size());
  while (log_.size() > mark) {
    undo(log_.back());
    log_.pop_back();
    ++rollbacks_;
  }
}

void TetStore::commit(std::size_t mark) { HEXGAP_CHECK(mark <= log_.size()); }

void TetStore::lock_vertex(Index v) {
  HEXGAP_CHECK(v >= 0 && v < static_cast<Index>(locked_.size()));
  locked_[v] = 1;
}

}  // namespace hexgap
