// The transactional mesh store (DESIGN.md): a polygon surface under local
// edits, where every mutation is an operation value appended to a log with
// what is needed to undo it.
//
//  - Handles are stable: vertex and facet ids are never reused; deleting marks
//    an element dead (deferred deletion); compact() renumbers, and only when
//    no transaction is open.
//  - Every facet carries its provenance: the input facet it descends from,
//    the operation that created it and, for vertex removal, the removed vertex.
//  - begin() returns a mark; rollback(mark) undoes every operation after it,
//    in reverse, restoring the store exactly (same vectors, element by
//    element); commit(mark) accepts them.
//  - Operations check first and mutate last: a refused operation returns a
//    reason and leaves the store untouched.
//  - Each operation keeps a closed, oriented 2-manifold closed, oriented and
//    2-manifold (combinatorially); tests check it after every operation.
//  - The lock set and the restart count live outside transactions: rollback
//    never unlocks (the restart loop relies on it, robust/restart_loop.h).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "kernel/surface.h"

namespace hexgap {

using VertexId = Index;
using FacetId = Index;

enum class OpKind : std::uint8_t { SplitEdge, SplitFacet, TriangulateFacet, RemoveVertex, FlagFacet, FlipEdge };
const char* op_kind_name(OpKind k);

enum class OpRefusal : std::uint8_t {
  None,
  DeadElement,        // a facet or vertex that is not alive
  NotAnEdge,          // the two vertices are not an edge of exactly two facets
  AdjacentCorners,    // a facet cut between consecutive corners
  TooFewCorners,      // cutting a triangle
  NotATriangulation,  // the triangles do not tile the facet / the hole
  LockedVertex,       // the operation would change a locked vertex's star
  NonManifold,        // the result would not be a 2-manifold (e.g. an existing edge re-created)
  NotFinite,          // a new vertex with a non-finite coordinate
};
const char* refusal_name(OpRefusal r);

struct Provenance {
  FacetId input_facet = kNone;      // facet of the input surface this one descends from
  std::int64_t created_by = -1;     // log position of the creating operation (-1: input)
  VertexId removed_vertex = kNone;  // for RemoveVertex: the vertex whose hole this fills
};

struct StoreFacet {
  std::vector<VertexId> corners;  // oriented polygon, >= 3 corners
  bool alive = true;
  bool valid_param = true;  // paper: "has a valid parameterization"
  Provenance provenance;
  bool operator==(const StoreFacet& o) const;
};

struct StoreVertex {
  Vec3 position;
  bool alive = true;
  bool operator==(const StoreVertex& o) const { return same_coordinates(position, o.position) && alive == o.alive; }
};

class MeshStore {
 public:
  explicit MeshStore(const PolySurface& input);

  // ---- queries ----
  const std::vector<StoreVertex>& vertices() const { return vertices_; }
  const std::vector<StoreFacet>& facets() const { return facets_; }
  const StoreFacet& facet(FacetId f) const { return facets_.at(f); }
  std::vector<FacetId> alive_facets() const;
  std::vector<FacetId> facets_around(VertexId v) const;  // alive facets using v
  // The oriented loop of v's neighbours around its hole (empty when v's star
  // is not a single fan of facets).
  std::vector<VertexId> link_loop(VertexId v) const;
  // Alive polygons as a PolySurface when every one is a triangle or a quad;
  // `facet_ids` receives the store id of each output facet.
  PolySurface triangle_quad_surface(std::vector<FacetId>* facet_ids = nullptr) const;
  // Combinatorial check: every edge in exactly two alive facets, in opposite
  // directions; every vertex star one fan. Returns "" or the first problem.
  std::string manifold_problem() const;
  std::size_t log_size() const { return log_.size(); }
  OpKind op_kind(std::size_t log_position) const { return log_.at(log_position).kind; }
  std::size_t rollbacks() const { return rollbacks_; }

  // ---- operations (each returns OpRefusal::None on success) ----
  // Inserts a vertex at `position` on edge (a,b) of both facets using it.
  OpRefusal split_edge(VertexId a, VertexId b, Vec3 position, VertexId* created = nullptr);
  // Cuts facet f between its corners i and j (not consecutive) into two facets.
  OpRefusal split_facet(FacetId f, int i, int j, FacetId* first = nullptr, FacetId* second = nullptr);
  // Replaces facet f by triangles given as local corner indices.
  OpRefusal triangulate_facet(FacetId f, const std::vector<std::array<int, 3>>& triangles);
  // Removes vertex v (not locked) and fills its hole with `triangles` over
  // the vertices of its link (global ids), oriented like the surface.
  OpRefusal remove_vertex(VertexId v, const std::vector<std::array<VertexId, 3>>& triangles);
  OpRefusal flag_facet(FacetId f, bool valid_param);
  // Replaces the two triangles on edge (a,b) by the two on the other
  // diagonal of their quadrilateral. Refused when the edge is not shared by
  // exactly two triangles, when one of the four corners is locked (its star
  // changes), or when the other diagonal is already an edge.
  OpRefusal flip_edge(VertexId a, VertexId b, FacetId* first = nullptr);

  // ---- transactions ----
  std::size_t begin() const { return log_.size(); }
  void rollback(std::size_t mark);
  void commit(std::size_t mark);  // accepts the operations after `mark` (no-op on the data)

  // ---- locks (outside transactions: only ever grow) ----
  bool lock_vertex(VertexId v);  // true when newly locked
  bool is_locked(VertexId v) const { return v >= 0 && v < static_cast<VertexId>(locked_.size()) && locked_[v]; }
  std::size_t locked_count() const { return locked_count_; }

  // Drops dead elements and renumbers; returns the old -> new vertex map.
  // Precondition: no mark is still to be rolled back to (the log is cleared).
  std::vector<VertexId> compact();

  bool same_state(const MeshStore& o) const { return vertices_ == o.vertices_ && facets_ == o.facets_; }

 private:
  struct Operation {
    OpKind kind;
    std::vector<FacetId> killed;                                    // facets made dead
    std::vector<FacetId> created;                                   // facets appended (ids at the end)
    std::vector<std::pair<FacetId, std::vector<VertexId>>> edited;  // facets whose corners changed: old corners
    std::vector<VertexId> created_vertices;                         // appended vertices
    std::vector<VertexId> killed_vertices;
    std::vector<std::pair<FacetId, bool>> old_flags;
  };
  FacetId append_facet(std::vector<VertexId> corners, const Provenance& p);
  // Kills `old_facets` (and vertex `removed`, if any), appends `polys`, logs it.
  void replace_facets(OpKind kind, const std::vector<FacetId>& old_facets, std::vector<std::vector<VertexId>> polys,
                      VertexId removed);
  void undo(const Operation& op);
  bool would_duplicate_edge(const std::vector<std::vector<VertexId>>& new_polys,
                            const std::vector<FacetId>& replaced) const;

  std::vector<StoreVertex> vertices_;
  std::vector<StoreFacet> facets_;
  std::vector<std::vector<FacetId>> star_;  // vertex -> facets ever using it (filtered by alive)
  std::vector<Operation> log_;
  std::vector<char> locked_;
  std::size_t locked_count_ = 0;
  std::size_t rollbacks_ = 0;
};

}  // namespace hexgap
