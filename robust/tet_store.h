// The transactional tet store: a tetrahedral region under local moves, with
// the surface store's contract (robust/mesh_store.h) for tets. Every move is
// checked exactly before it mutates anything and is logged with what undoes
// it.
//
//  - Tet ids are stable: a replaced tet is marked dead, new tets are
//    appended; alive_tets() gives the survivors.
//  - replace(old, fresh) re-tiles the cavity of the tets `old` with the tets
//    `fresh`. It is refused unless every fresh tet is strictly positive
//    (exact orient3d) and the oriented boundary faces of `fresh` are those of
//    `old`. Then `fresh` tiles exactly the cavity: for a point off every face
//    the number of fresh tets holding it is the winding number of the common
//    boundary around it, 1 inside the cavity and 0 outside, so the region's
//    tiling stays a valid one and its boundary faces stay as they were.
//  - move(v, p) moves vertex v. It is refused when v is locked, p is not
//    finite, or a tet of v would not be strictly positive at p (exact): with
//    v's link fixed, p then lies in the link's kernel and the star still
//    tiles the same region.
//  - begin() returns a mark; rollback(mark) undoes every move after it, in
//    reverse, and restores the store exactly; commit(mark) accepts them.
//  - Locks live outside transactions and only grow.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "kernel/vec3.h"

namespace hexgap {

using TetId = Index;
using Tet = std::array<Index, 4>;

// Faces of a positive tet, oriented outward: row k is the face opposite corner k.
constexpr int kTetOutwardFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

enum class TetRefusal : std::uint8_t {
  None,
  DeadTet,          // an old tet is not alive, or listed twice
  BadVertex,        // a fresh tet names a vertex the store does not have
  NotPositive,      // a tet would not be strictly positive (exact)
  BoundaryChanged,  // the fresh tets' boundary is not the cavity's
  LockedVertex,     // moving a locked vertex
  NotFinite,        // a non-finite position
};
const char* tet_refusal_name(TetRefusal r);

// The oriented boundary of a set of positive tets: every outward face whose
// reverse is not also in the set, smallest id first, sorted (combinatorial).
std::vector<std::array<Index, 3>> oriented_boundary(const std::vector<Tet>& tets);

class TetStore {
 public:
  // Precondition: every tet is strictly positive (the caller's region).
  TetStore(std::vector<Vec3> points, const std::vector<Tet>& tets);

  // ---- queries ----
  const std::vector<Vec3>& points() const { return points_; }
  std::size_t tet_slots() const { return tets_.size(); }  // alive and dead
  const Tet& tet(TetId t) const { return tets_.at(t); }
  bool alive(TetId t) const { return t >= 0 && t < static_cast<TetId>(tets_.size()) && alive_[t]; }
  std::vector<Tet> alive_tets() const;
  std::vector<TetId> tets_around(Index v) const;           // alive tets using v
  std::vector<TetId> tets_around(Index a, Index b) const;  // alive tets using edge (a, b)
  // The alive tet other than t holding the face of t opposite its corner k,
  // or kNone on the region's boundary.
  TetId across(TetId t, int k) const;
  std::size_t log_size() const { return log_.size(); }
  std::size_t rollbacks() const { return rollbacks_; }
  bool same_state(const TetStore& o) const;

  // ---- moves (TetRefusal::None on success) ----
  TetRefusal replace(const std::vector<TetId>& old, const std::vector<Tet>& fresh,
                     std::vector<TetId>* created = nullptr);
  TetRefusal move(Index v, Vec3 p);

  // ---- transactions ----
  std::size_t begin() const { return log_.size(); }
  void rollback(std::size_t mark);
  void commit(std::size_t mark);

  // ---- locks (outside transactions: only ever grow) ----
  void lock_vertex(Index v);
  bool is_locked(Index v) const { return v >= 0 && v < static_cast<Index>(locked_.size()) && locked_[v]; }

 private:
  struct Move {
    std::vector<TetId> killed;
    std::size_t first_created = 0, created = 0;  // appended ids [first_created, first_created + created)
    Index moved = kNone;
    Vec3 old_position{0, 0, 0};
  };
  TetId append(const Tet& t);
  void undo(const Move& m);

  std::vector<Vec3> points_;
  std::vector<Tet> tets_;
  std::vector<char> alive_;
  std::vector<std::vector<TetId>> star_;  // vertex -> tets ever using it (filter by alive)
  std::vector<Move> log_;
  std::vector<char> locked_;
  std::size_t rollbacks_ = 0;
};

}  // namespace hexgap
