#include "kernel/contact.h"

#include <CGAL/intersections.h>

#include <algorithm>
#include <atomic>

#include "kernel/check.h"
#include "kernel/kernel.h"

namespace hexgap {
namespace {

using K = cgal::Epick;
using P3 = K::Point_3;

// Rare events are counted with shared atomics; the per-call count is kept per
// thread and flushed in batches (a shared atomic on every call costs more than
// the predicate when two threads classify in parallel).
std::atomic<unsigned long long> g_calls{0}, g_degenerate{0}, g_coplanar{0}, g_crossing{0};
thread_local unsigned long long t_calls = 0;
constexpr unsigned long long kFlushEvery = 4096;
void count_call() {
  if (++t_calls == kFlushEvery) {
    g_calls.fetch_add(t_calls, std::memory_order_relaxed);
    t_calls = 0;
  }
}

bool boxes_disjoint(const P3 (&T)[3], const P3 (&U)[3]) {
  for (int c = 0; c < 3; ++c) {
    double tlo = std::min({T[0][c], T[1][c], T[2][c]}), thi = std::max({T[0][c], T[1][c], T[2][c]});
    double ulo = std::min({U[0][c], U[1][c], U[2][c]}), uhi = std::max({U[0][c], U[1][c], U[2][c]});
    if (thi < ulo || uhi < tlo) return true;  // exact comparisons of input coordinates
  }
  return false;
}

Contact crossing() {
  g_crossing.fetch_add(1, std::memory_order_relaxed);
  return Contact::Crossing;
}

// Two triangles sharing edge (a,b), with third vertices r (of t) and s (of u):
// they overlap beyond the edge exactly when s lies in t's plane on r's side of
// line ab (then the triangles overlap in a neighbourhood of the edge), or one
// triangle's third vertex lies on the other triangle's closure off the edge.
Contact shared_edge(const P3& a, const P3& b, const P3& r, const P3& s) {
  if (CGAL::orientation(a, b, r, s) != CGAL::COPLANAR) return Contact::SharedEdge;
  g_coplanar.fetch_add(1, std::memory_order_relaxed);
  if (CGAL::coplanar_orientation(a, b, r, s) == CGAL::POSITIVE) return crossing();
  return Contact::SharedEdge;  // coplanar, on opposite sides of the edge: meet only on it
}

// Two triangles sharing vertex p, t = (p,a,b), u = (p,c,d): they meet beyond p
// exactly when an opposite edge of one meets the other triangle (the common
// part, a convex set containing p, has a boundary point on an opposite edge).
Contact shared_vertex(const P3& a, const P3& b, const K::Triangle_3& t, const P3& c, const P3& d,
                      const K::Triangle_3& u) {
  if (CGAL::do_intersect(K::Segment_3(a, b), u) || CGAL::do_intersect(K::Segment_3(c, d), t)) return crossing();
  return Contact::SharedVertex;
}

// Precondition: both triangles finite and non-degenerate.
Contact classify_sound(const IndexedTriangle& t, const IndexedTriangle& u) {
  count_call();
  P3 T[3], U[3];
  for (int i = 0; i < 3; ++i) {
    T[i] = cgal::to_cgal(t.p[i]);
    U[i] = cgal::to_cgal(u.p[i]);
  }
  // Shared corners: pairs (i in t, j in u) with equal ids.
  int si[3], sj[3], shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t.id[i] == u.id[j] && t.id[i] != kNone) {
        si[shared] = i;
        sj[shared] = j;
        ++shared;
      }
  if (shared == 0 && boxes_disjoint(T, U)) return Contact::Disjoint;
  const K::Triangle_3 tt(T[0], T[1], T[2]), uu(U[0], U[1], U[2]);
  switch (shared) {
    case 0:
      return CGAL::do_intersect(tt, uu) ? crossing() : Contact::Disjoint;
    case 1: {
      int i = si[0], j = sj[0];
      return shared_vertex(T[(i + 1) % 3], T[(i + 2) % 3], tt, U[(j + 1) % 3], U[(j + 2) % 3], uu);
    }
    case 2: {
      int r = 3 - si[0] - si[1], s = 3 - sj[0] - sj[1];
      return shared_edge(T[si[0]], T[si[1]], T[r], U[s]);
    }
    default:
      return crossing();  // the same triangle twice
  }
}

bool degenerate(const IndexedTriangle& t) {
  for (const Vec3& q : t.p) HEXGAP_CHECK(is_finite(q));
  return CGAL::collinear(cgal::to_cgal(t.p[0]), cgal::to_cgal(t.p[1]), cgal::to_cgal(t.p[2]));
}

}  // namespace

Contact classify_triangles(const IndexedTriangle& t, const IndexedTriangle& u) {
  if (degenerate(t) || degenerate(u)) {
    count_call();
    g_degenerate.fetch_add(1, std::memory_order_relaxed);
    return crossing();
  }
  return classify_sound(t, u);
}

namespace {
// The triangles of a facet over both triangulations: a triangle once, a quad
// (0,1,2,3) as (0,1,2),(0,2,3),(1,2,3),(1,3,0).
int facet_triangles(const IndexedFacet& f, IndexedTriangle out[4]) {
  if (f.size() == 3) {
    out[0] = {{f.p[0], f.p[1], f.p[2]}, {f.id[0], f.id[1], f.id[2]}};
    return 1;
  }
  const int tri[4][3] = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {1, 3, 0}};
  for (int k = 0; k < 4; ++k)
    out[k] = {{f.p[tri[k][0]], f.p[tri[k][1]], f.p[tri[k][2]]}, {f.id[tri[k][0]], f.id[tri[k][1]], f.id[tri[k][2]]}};
  return 4;
}
}  // namespace

bool facets_cross(const IndexedFacet& f, const IndexedFacet& g) {
  IndexedTriangle a[4], b[4];
  int na = facet_triangles(f, a), nb = facet_triangles(g, b);
  for (int i = 0; i < na; ++i)
    if (degenerate(a[i])) return classify_triangles(a[i], b[0]) == Contact::Crossing;  // counted, forbidden
  for (int j = 0; j < nb; ++j)
    if (degenerate(b[j])) return classify_triangles(a[0], b[j]) == Contact::Crossing;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      if (is_forbidden(classify_sound(a[i], b[j]))) return true;
  return false;
}

bool facet_is_sound(const IndexedFacet& f) {
  IndexedTriangle t[4];
  int n = facet_triangles(f, t);
  for (int k = 0; k < n; ++k)
    if (CGAL::collinear(cgal::to_cgal(t[k].p[0]), cgal::to_cgal(t[k].p[1]), cgal::to_cgal(t[k].p[2]))) return false;
  if (n == 1) return true;
  // Each triangulation's two triangles share its diagonal: they must meet only there.
  return classify_triangles(t[0], t[1]) == Contact::SharedEdge && classify_triangles(t[2], t[3]) == Contact::SharedEdge;
}

bool point_on_triangle(Vec3 p, Vec3 a, Vec3 b, Vec3 c) {
  for (const Vec3& q : {p, a, b, c}) HEXGAP_CHECK(is_finite(q));
  const P3 A = cgal::to_cgal(a), B = cgal::to_cgal(b), C = cgal::to_cgal(c);
  if (CGAL::collinear(A, B, C)) return false;
  return K::Triangle_3(A, B, C).has_on(cgal::to_cgal(p));
}

bool convex_flat_polygon(const std::vector<Vec3>& w) {
  const std::size_t n = w.size();
  if (n < 3) return false;
  std::vector<P3> P;
  for (const Vec3& q : w) P.push_back(cgal::to_cgal(q));
  // A reference triangle spanning the plane.
  std::size_t r = n;
  for (std::size_t k = 2; k < n && r == n; ++k)
    if (!CGAL::collinear(P[0], P[1], P[k])) r = k;
  if (r == n) return false;
  for (std::size_t k = 0; k < n; ++k)
    if (CGAL::orientation(P[0], P[1], P[r], P[k]) != CGAL::COPLANAR) return false;
  // Every corner on the inner side of (or on) every edge's line.
  for (std::size_t i = 0; i < n; ++i) {
    const P3 &a = P[i], &b = P[(i + 1) % n];
    if (a == b) return false;
    std::size_t third = n;  // a corner off the edge's line, giving the inner side
    for (std::size_t k = 0; k < n && third == n; ++k)
      if (!CGAL::collinear(a, b, P[k])) third = k;
    if (third == n) return false;
    for (std::size_t k = 0; k < n; ++k)
      if (!CGAL::collinear(a, b, P[k]) && CGAL::coplanar_orientation(a, b, P[third], P[k]) == CGAL::NEGATIVE)
        return false;
  }
  return true;
}

ContactStats contact_stats() {
  // Other threads' unflushed calls (fewer than kFlushEvery each) are not included.
  return {g_calls.load() + t_calls, g_degenerate.load(), g_coplanar.load(), g_crossing.load()};
}
void reset_contact_stats() {
  t_calls = 0;
  g_calls = 0;
  g_degenerate = 0;
  g_coplanar = 0;
  g_crossing = 0;
}

}  // namespace hexgap
