#include "algorithms/boundary/simplify.h"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "algorithms/boundary/hausdorff_screen.h"
#include "kernel/check.h"
#include "kernel/contact.h"
#include "kernel/predicates.h"
#include "robust/hausdorff.h"
#include "robust/self_intersection.h"

namespace hexgap {
namespace {

constexpr double kRoundingScale = 1e-9;  // of the diagonal: "below the imprint's rounding"
constexpr int kSweeps = 4;               // sweeps of one pass (the first over every vertex)
constexpr int kFlipRounds = 8;           // rounds of edge flips after the removals (the termination bound)

bool has_edge(const MeshStore& s, VertexId a, VertexId b) {
  for (FacetId f : s.facets_around(a)) {
    const auto& c = s.facet(f).corners;
    if (std::find(c.begin(), c.end(), b) != c.end()) {
      const int n = static_cast<int>(c.size());
      for (int k = 0; k < n; ++k)
        if ((c[k] == a && c[(k + 1) % n] == b) || (c[k] == b && c[(k + 1) % n] == a)) return true;
    }
  }
  return false;
}

// A triangle whose height is below kMinRelativeHeight of its longest edge
// (three vertices on one line but for rounding, as imprinted points along
// one isoline are): any tet on it would be as flat. Floating point, a choice
// only: such a triangle is never proposed, so the removal needing it is not
// made (exact collinearity is still refused exactly below). Measured on the
// built-in part: the output's flattest tet went from a scaled Jacobian of
// -1.2e-17 in floating point (exactly positive) to 2.5e-4, the hexes
// unchanged; 1e-3 also refused useful removals (95.5 -> 95.1% in hexes).
constexpr double kMinRelativeHeight = 1e-5;

bool nearly_flat(Vec3 a, Vec3 b, Vec3 c) {
  const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
  return norm(cross(b - a, c - a)) < kMinRelativeHeight * longest * longest;  // 2 area / longest = height
}

// The smallest angle of a triangle, in radians (floating point, a rating).
double smallest_angle(Vec3 a, Vec3 b, Vec3 c) {
  auto angle = [](Vec3 o, Vec3 p, Vec3 q) { return std::atan2(norm(cross(p - o, q - o)), dot(p - o, q - o)); };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

// An edge flip is proposed when it raises the pair's smallest angle by at
// least kFlipGain (radians; no flip back and forth on rounding) and the two
// new triangles fold by at most kMaxFlipFoldDegrees (a crease is not cut
// across). Floating point, a choice only: every flip still passes the
// screen, the exact crossing check and the restart loop's certified checks.
constexpr double kFlipGain = 1e-3;
constexpr double kMaxFlipFoldDegrees = 40;
// Nor an edge along a sharp edge of the input: one between two input facets
// whose normals are more than this apart. Measured (decision 029): on the
// built-in part, flips of the hole's rim edges moved the surface by slivers
// of 5e-6 and the push then left the whole layer of hexes around the hole
// short (99.0 -> 98.6% in hexes); at 60 degrees the coarse decimated knight
// and octopus lost 0.7 and 0.9 points of hexes, at 30 they do not.
constexpr double kFlipFeatureDegrees = 30;

// p on the closed segment [a, b] (exact).
bool on_closed_segment(Vec3 p, Vec3 a, Vec3 b) {
  if (!collinear3d(a, b, p)) return false;
  for (int c = 0; c < 3; ++c)
    if (p[c] < std::min(a[c], b[c]) || p[c] > std::max(a[c], b[c])) return false;
  return true;
}

// Per input facet, bit k set when its edge (v[k], v[k+1]) is sharp: the
// facet across it has a normal more than kFlipFeatureDegrees away
// (floating point, a classification), or there is none.
std::vector<std::uint8_t> sharp_input_edges(const PolySurface& input) {
  std::vector<Vec3> normal(input.facets.size(), Vec3{0, 0, 0});  // Newell's, unnormalised
  std::map<std::pair<Index, Index>, Index> facet_of_edge;        // directed edge -> facet
  for (Index f = 0; f < static_cast<Index>(input.facets.size()); ++f) {
    const Facet& F = input.facets[f];
    for (int k = 0; k < F.size(); ++k) {
      const Index a = F.v[k], b = F.v[(k + 1) % F.size()];
      normal[f] = normal[f] + cross(input.points[a], input.points[b]);
      facet_of_edge[{a, b}] = f;
    }
  }
  const double limit = std::cos(kFlipFeatureDegrees * M_PI / 180);
  std::vector<std::uint8_t> sharp(input.facets.size(), 0);
  for (Index f = 0; f < static_cast<Index>(input.facets.size()); ++f) {
    const Facet& F = input.facets[f];
    for (int k = 0; k < F.size(); ++k) {
      const auto twin = facet_of_edge.find({F.v[(k + 1) % F.size()], F.v[k]});
      const bool smooth = twin != facet_of_edge.end() && [&] {
        const Vec3 n = normal[f], m = normal[twin->second];
        return dot(n, m) >= limit * norm(n) * norm(m);
      }();
      if (!smooth) sharp[f] |= static_cast<std::uint8_t>(1u << k);
    }
  }
  return sharp;
}

// The chords loop[i] - loop[j] that are not already edges of the surface
// (the store would refuse them); a table n x n.
std::vector<char> chords_not_in_surface(const MeshStore& s, const std::vector<VertexId>& loop) {
  const int n = static_cast<int>(loop.size());
  std::vector<char> chord_ok(static_cast<std::size_t>(n * n), 1);
  // The existing neighbours of each loop vertex, gathered once.
  std::vector<std::vector<VertexId>> adjacent(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (FacetId f : s.facets_around(loop[i])) {
      const auto& c = s.facet(f).corners;
      const int m = static_cast<int>(c.size());
      for (int k = 0; k < m; ++k)
        if (c[k] == loop[i]) {
          adjacent[i].push_back(c[(k + 1) % m]);
          adjacent[i].push_back(c[(k + m - 1) % m]);
        }
    }
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // a loop edge
      chord_ok[static_cast<std::size_t>(i * n + j)] =
          std::find(adjacent[i].begin(), adjacent[i].end(), loop[j]) == adjacent[i].end();
    }
  return chord_ok;
}

// Chords outside the loop, seen along the loop's mean normal (Newell), are
// excluded too: a minimum-weight triangulation of a non-convex hole would
// otherwise fold over its neighbours (measured: most of the removals the
// exact check rejected). Floating point: it only chooses; the exact
// intersection check decides.
void exclude_outside_chords(const std::vector<Vec3>& P, const std::vector<VertexId>& loop,
                            std::vector<char>& chord_ok) {
  const int n = static_cast<int>(loop.size());
  Vec3 normal{0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const Vec3 a = P[loop[i]], b = P[loop[(i + 1) % n]];
    normal = normal + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  const double normal_length = norm(normal);
  if (!(normal_length > 0)) return;
  normal = (1 / normal_length) * normal;
  const Vec3 helper = std::fabs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = (1 / norm(cross(normal, helper))) * cross(normal, helper), e2 = cross(normal, e1);
  std::vector<std::array<double, 2>> q(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) q[i] = {dot(P[loop[i]], e1), dot(P[loop[i]], e2)};
  auto cross2 = [](std::array<double, 2> o, std::array<double, 2> a, std::array<double, 2> b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  auto inside = [&](std::array<double, 2> m) {  // even-odd rule
    bool in = false;
    for (int k = 0; k < n; ++k) {
      const auto a = q[k], b = q[(k + 1) % n];
      if ((a[1] > m[1]) != (b[1] > m[1]) && m[0] < a[0] + (m[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in = !in;
    }
    return in;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      const std::size_t ij = static_cast<std::size_t>(i * n + j);
      if ((i == 0 && j == n - 1) || !chord_ok[ij]) continue;
      bool ok = inside({(q[i][0] + q[j][0]) / 2, (q[i][1] + q[j][1]) / 2});
      for (int k = 0; k < n && ok; ++k) {
        const int l = (k + 1) % n;
        if (k == i || k == j || l == i || l == j) continue;
        const double d1 = cross2(q[i], q[j], q[k]), d2 = cross2(q[i], q[j], q[l]);
        const double d3 = cross2(q[k], q[l], q[i]), d4 = cross2(q[k], q[l], q[j]);
        if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) ok = false;
      }
      chord_ok[ij] = ok;
    }
}

// MWT of loop[i..j] (a sub-polygon, indices into loop), chords that already
// exist as edges of the surface excluded (the store would refuse them).
std::vector<std::array<VertexId, 3>> mwt(const MeshStore* s, const std::vector<Vec3>& P,
                                         const std::vector<VertexId>& loop, bool avoid_flat = true) {
  const int n = static_cast<int>(loop.size());
  if (n < 3) return {};
  const double inf = HUGE_VAL;
  std::vector<double> W(static_cast<std::size_t>(n * n), inf);
  std::vector<int> split(static_cast<std::size_t>(n * n), -1);
  auto at = [n](int i, int j) { return static_cast<std::size_t>(i * n + j); };
  auto len = [&](int i, int j) { return norm(P[loop[j]] - P[loop[i]]); };
  std::vector<char> chord_ok =
      s ? chords_not_in_surface(*s, loop) : std::vector<char>(static_cast<std::size_t>(n * n), 1);
  exclude_outside_chords(P, loop, chord_ok);
  for (int i = 0; i + 1 < n; ++i) W[at(i, i + 1)] = 0;
  for (int gap = 2; gap < n; ++gap)
    for (int i = 0; i + gap < n; ++i) {
      const int j = i + gap;
      if (!chord_ok[at(i, j)]) continue;
      for (int k = i + 1; k < j; ++k) {
        if (W[at(i, k)] == inf || W[at(k, j)] == inf) continue;
        const double w = W[at(i, k)] + W[at(k, j)] + len(i, k) + len(k, j) + len(i, j);
        // The exact test only for a candidate that would win (it is the costly part).
        if (w < W[at(i, j)] && !(avoid_flat && nearly_flat(P[loop[i]], P[loop[k]], P[loop[j]])) &&
            !collinear3d(P[loop[i]], P[loop[k]], P[loop[j]])) {
          W[at(i, j)] = w;
          split[at(i, j)] = k;
        }
      }
    }
  if (W[at(0, n - 1)] == inf) return {};
  std::vector<std::array<VertexId, 3>> out;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = split[at(i, j)];
    out.push_back({loop[i], loop[k], loop[j]});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
  return out;
}

std::vector<Vec3> positions(const MeshStore& s) {
  std::vector<Vec3> P;
  P.reserve(s.vertices().size());
  for (const auto& v : s.vertices()) P.push_back(v.position);
  return P;
}

// The screen's check of the quads a removal completes (a quad chart left as
// two triangles, necessarily on its four corners).
bool completed_quads_stay_near(const RemovalScreen& screen, const ChartPainting& charts,
                               const std::vector<std::vector<FacetId>>& quad_facets, const std::vector<FacetId>& star,
                               const std::vector<std::array<VertexId, 3>>& tris, const std::vector<Index>& tri_chart) {
  std::vector<Index> touched(tri_chart.begin(), tri_chart.end());
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (Index c : touched) {
    if (c == kNone || c >= static_cast<Index>(quad_facets.size())) continue;
    std::vector<int> in_chart;
    for (std::size_t i = 0; i < tris.size(); ++i)
      if (tri_chart[i] == c) in_chart.push_back(static_cast<int>(i));
    std::vector<FacetId> others;
    for (FacetId f : quad_facets[c])
      if (std::find(star.begin(), star.end(), f) == star.end()) others.push_back(f);
    if (in_chart.size() + others.size() != 2) continue;
    if (!screen.quad_stays_near(charts.quads[c].corners, in_chart, others)) return false;
  }
  return true;
}

// One pass over the vertices; `chart_of` is extended with the new facets.
// Each removal is checked at once against the facets around it (exact,
// incremental index) and rolled back in the store when a new triangle would
// cross or touch the rest of the surface: the global rounds are left with the
// conflicts only the whole surface shows (a quad's other diagonal, the
// Hausdorff bound). Measured on fandisk with the frame field: without this,
// locks moved the crossings around for 24 rounds until every removal was
// undone. `rejected` counts the removals rolled back here.
class SimplifyPass {
 public:
  SimplifyPass(MeshStore& s, const ChartPainting& charts, std::vector<Index>& chart_of,
               const InputProximity* input_near, const std::vector<std::uint8_t>* sharp, double eps)
      : s_(s), charts_(charts), chart_of_(chart_of), P_(positions(s)), index_(mirror_of_store()), sharp_(sharp) {
    std::vector<Index> dead;
    for (FacetId f = 0; f < static_cast<FacetId>(s.facets().size()); ++f)
      if (!s.facet(f).alive) dead.push_back(f);
    index_.update(mirror_, dead, {});
    quad_facets_.resize(charts.quads.size());
    if (input_near) {
      input_ = &input_near->surface();
      start_screen(*input_near, eps);
    }
  }

  // Sweeps: every vertex once, then the rejected ones again while the
  // previous sweep removed something (their holes have changed since).
  std::size_t run(std::size_t& rejected, std::size_t& screened) {
    const auto nv = static_cast<VertexId>(charts_.quad_corner.size());
    std::vector<VertexId> todo(static_cast<std::size_t>(nv));
    std::iota(todo.begin(), todo.end(), VertexId{0});
    std::size_t removed = 0;
    for (int sweep = 0; sweep < kSweeps && !todo.empty(); ++sweep) {
      std::vector<VertexId> retry;
      const std::size_t removed_before = removed;
      for (VertexId v : todo) {
        switch (try_vertex(v)) {
          case Outcome::Removed:
            ++removed;
            break;
          case Outcome::Screened:
            ++screened;
            retry.push_back(v);
            break;
          case Outcome::Rejected:
            ++rejected;
            retry.push_back(v);
            break;
          case Outcome::Skipped:
            break;
        }
      }
      if (removed == removed_before) break;
      todo = std::move(retry);
    }
    return removed;
  }

  // Max-min-angle (Lawson) flips between facets that stay triangles, once
  // the removals are done: a minimum-weight hole triangulation leaves caps (an
  // angle near 180 degrees at a vertex on a chart's border), and every tet
  // that later stands on a cap is flat. Rounds over the triangles alive at
  // the round's start, at most kFlipRounds of them. Not run without a
  // Hausdorff bound (a flip moves the surface).
  std::size_t flip_edges(std::size_t& rejected, std::size_t& screened) {
    if (!screen_) return 0;
    std::size_t flipped = 0;
    for (int round = 0; round < kFlipRounds; ++round) {
      const std::size_t flipped_before = flipped;
      const auto end = static_cast<FacetId>(s_.facets().size());
      for (FacetId f = 0; f < end; ++f)
        for (int k = 0; k < 3 && s_.facet(f).alive; ++k) switch (try_flip(f, k)) {
            case Outcome::Removed:
              ++flipped;
              break;
            case Outcome::Screened:
              ++screened;
              break;
            case Outcome::Rejected:
              ++rejected;
              break;
            case Outcome::Skipped:
              break;
          }
      if (flipped == flipped_before) break;
    }
    return flipped;
  }

 private:
  enum class Outcome { Removed, Screened, Rejected, Skipped };
  using Triangles = std::vector<std::array<VertexId, 3>>;

  // A mirror of the store's facets (ids = store facet ids; dead ones unindexed).
  const PolySurface& mirror_of_store() {
    mirror_.points = P_;
    for (const auto& f : s_.facets()) {
      const auto& c = f.corners;
      mirror_.facets.push_back(c.size() == 3 ? Facet::triangle(c[0], c[1], c[2]) : Facet::quad(c[0], c[1], c[2], c[3]));
    }
    return mirror_;
  }

  void start_screen(const InputProximity& input_near, double eps) {
    for (FacetId f = 0; f < static_cast<FacetId>(s_.facets().size()); ++f) {
      const Index c = chart(f);
      if (s_.facet(f).alive && c != kNone && c < static_cast<Index>(quad_facets_.size())) quad_facets_[c].push_back(f);
    }
    std::vector<std::vector<VertexId>> alive_facets(s_.facets().size());
    for (FacetId f = 0; f < static_cast<FacetId>(s_.facets().size()); ++f)
      if (s_.facet(f).alive) alive_facets[f] = s_.facet(f).corners;
    screen_.emplace(input_near, 0.9 * eps, alive_facets, P_);
  }

  Index chart(FacetId f) const { return f < static_cast<FacetId>(chart_of_.size()) ? chart_of_[f] : kNone; }

  // The triangles that fill v's hole, each with its chart; false when v
  // cannot go (not a triangle star, a chart-less facet, more than two charts
  // around it, or no triangulation). One chart: its MWT; two: the chord
  // loop[p] - loop[q] follows the chart boundary.
  bool hole_triangles(VertexId v, const std::vector<FacetId>& star, Triangles& tris, std::vector<Index>& tri_chart) {
    std::map<VertexId, Index> chart_after;  // loop vertex -> chart of the facet that follows it
    for (FacetId f : star) {
      const auto& c = s_.facet(f).corners;
      if (c.size() != 3) return false;
      const int k = static_cast<int>(std::find(c.begin(), c.end(), v) - c.begin());
      chart_after[c[(k + 1) % 3]] = chart(f);
    }
    const std::vector<VertexId> loop = s_.link_loop(v);
    if (loop.size() != star.size()) return false;
    std::vector<Index> ch;
    for (VertexId a : loop) ch.push_back(chart_after.at(a));
    if (std::find(ch.begin(), ch.end(), kNone) != ch.end()) return false;
    const int n = static_cast<int>(loop.size());
    std::vector<int> changes;
    for (int i = 0; i < n; ++i)
      if (ch[i] != ch[(i + n - 1) % n]) changes.push_back(i);
    // Flat triangles are avoided where they would stay: in triangle charts
    // (inside a quad chart they are a step towards its quad, and refusing
    // them there left PGP's boxes with triangles).
    auto final_chart = [&](Index c) { return c >= static_cast<Index>(charts_.quads.size()); };
    if (changes.empty()) {
      tris = mwt(&s_, P_, loop, final_chart(ch[0]));
      tri_chart.assign(tris.size(), ch[0]);
      return !tris.empty();
    }
    if (changes.size() != 2) return false;
    const int p = changes[0], q = changes[1];
    std::vector<VertexId> side_a, side_b;
    for (int i = p; i != q; i = (i + 1) % n) side_a.push_back(loop[i]);
    side_a.push_back(loop[q]);
    for (int i = q; i != p; i = (i + 1) % n) side_b.push_back(loop[i]);
    side_b.push_back(loop[p]);
    if (side_a.size() < 2 || side_b.size() < 2 ||
        (side_a.size() > 2 && side_b.size() > 2 && has_edge(s_, loop[p], loop[q])))
      return false;
    auto ta = side_a.size() > 2 ? mwt(&s_, P_, side_a, final_chart(ch[p])) : Triangles{};
    auto tb = side_b.size() > 2 ? mwt(&s_, P_, side_b, final_chart(ch[q])) : Triangles{};
    if ((side_a.size() > 2 && ta.empty()) || (side_b.size() > 2 && tb.empty())) return false;
    tris = ta;
    tri_chart.assign(ta.size(), ch[p]);
    tris.insert(tris.end(), tb.begin(), tb.end());
    tri_chart.resize(tris.size(), ch[q]);
    return !tris.empty();
  }

  Outcome try_vertex(VertexId v) {
    if (!s_.vertices()[v].alive || charts_.quad_corner[v] || s_.is_locked(v)) return Outcome::Skipped;
    const std::vector<FacetId> star = s_.facets_around(v);
    if (star.empty()) return Outcome::Skipped;
    Triangles tris;
    std::vector<Index> tri_chart;
    if (!hole_triangles(v, star, tris, tri_chart)) return Outcome::Skipped;
    if (screen_ && !(screen_->accepts(v, star, tris) &&
                     completed_quads_stay_near(*screen_, charts_, quad_facets_, star, tris, tri_chart)))
      return Outcome::Screened;
    return remove(v, star, tris, tri_chart);
  }

  // A facet that stays a triangle of the output whatever its diagonals: of
  // a triangle chart, or of a quad chart that is not two triangles on its
  // four corners once the removals are done.
  bool stays_triangle(FacetId f) const {
    const Index c = chart(f);
    if (c == kNone) return false;
    if (c >= static_cast<Index>(charts_.quads.size())) return true;
    const auto& pieces = quad_facets_[c];
    if (pieces.size() != 2) return true;
    const auto& q = charts_.quads[c].corners;
    for (FacetId p : pieces)
      for (VertexId v : s_.facet(p).corners)
        if (std::find(q.begin(), q.end(), v) == q.end()) return true;
    return false;
  }

  // Whether a and b both lie on one sharp edge of the input (exact; the
  // edges' sharpness is floating point, a classification). The input
  // facets to try are those the facets around a descend from.
  bool along_input_feature(VertexId a, VertexId b) const {
    if (!sharp_) return false;
    const Vec3 pa = P_[a], pb = P_[b];
    for (FacetId h : s_.facets_around(a)) {
      const Index F = s_.facet(h).provenance.input_facet;
      if (F == kNone || !(*sharp_)[F]) continue;
      const Facet& input_facet = input_->facets[F];
      for (int k = 0; k < input_facet.size(); ++k) {
        if (!((*sharp_)[F] >> k & 1)) continue;
        const Vec3 e0 = input_->points[input_facet.v[k]],
                   e1 = input_->points[input_facet.v[(k + 1) % input_facet.size()]];
        if (on_closed_segment(pa, e0, e1) && on_closed_segment(pb, e0, e1)) return true;
      }
    }
    return false;
  }

  // The flip of facet f's edge k (corners k, k+1) when both triangles on it
  // stay triangles (then the edge is no quad's edge or diagonal) and the
  // flip pays (see kFlipGain).
  Outcome try_flip(FacetId f, int k) {
    const std::vector<VertexId> fc = s_.facet(f).corners;
    if (fc.size() != 3 || !stays_triangle(f)) return Outcome::Skipped;
    const VertexId a = fc[k], b = fc[(k + 1) % 3], c = fc[(k + 2) % 3];
    FacetId g = kNone;
    VertexId d = kNone;
    for (FacetId h : s_.facets_around(b)) {
      const auto& hc = s_.facet(h).corners;
      for (std::size_t i = 0; i < hc.size(); ++i)
        if (hc[i] == b && hc[(i + 1) % hc.size()] == a && hc.size() == 3) {
          g = h;
          d = hc[(i + 2) % 3];
        }
    }
    if (g == kNone || !stays_triangle(g) || c == d) return Outcome::Skipped;
    for (VertexId v : {a, b, c, d})
      if (s_.is_locked(v)) return Outcome::Skipped;
    const Vec3 pa = P_[a], pb = P_[b], pc = P_[c], pd = P_[d];
    const double now = std::min(smallest_angle(pa, pb, pc), smallest_angle(pb, pa, pd));
    const double then = std::min(smallest_angle(pb, pc, pd), smallest_angle(pc, pa, pd));
    if (!(then > now + kFlipGain) || nearly_flat(pb, pc, pd) || nearly_flat(pc, pa, pd)) return Outcome::Skipped;
    const Vec3 n1 = cross(pc - pb, pd - pb), n2 = cross(pa - pc, pd - pc);
    if (!(dot(n1, n2) >= std::cos(kMaxFlipFoldDegrees * M_PI / 180) * norm(n1) * norm(n2)) || along_input_feature(a, b))
      return Outcome::Skipped;
    const std::vector<FacetId> pair{f, g};
    const Triangles tris{{b, c, d}, {c, a, d}};  // the store's order (MeshStore::flip_edge)
    if (!screen_->accepts_replacement(pair, tris)) return Outcome::Screened;
    return replace(pair, tris, {chart(f), chart(g)}, [&] { return s_.flip_edge(a, b); });
  }

  // The removal in the store, checked at once against the facets around it;
  // rolled back when a new triangle crosses or touches the rest.
  Outcome remove(VertexId v, const std::vector<FacetId>& star, const Triangles& tris,
                 const std::vector<Index>& tri_chart) {
    return replace(star, tris, tri_chart, [&] { return s_.remove_vertex(v, tris); });
  }

  // `apply` replaces the facets `star` by `tris` in the store (appended in
  // that order); kept when no new triangle crosses or touches the rest.
  template <class Apply>
  Outcome replace(const std::vector<FacetId>& star, const Triangles& tris, const std::vector<Index>& tri_chart,
                  Apply apply) {
    const std::size_t before = s_.facets().size();
    const std::size_t mark = s_.begin();
    if (apply() != OpRefusal::None) return Outcome::Skipped;
    HEXGAP_CHECK(s_.facets().size() == before + tris.size());
    std::vector<Index> added;
    for (std::size_t i = 0; i < tris.size(); ++i) {
      added.push_back(static_cast<Index>(before + i));
      mirror_.facets.push_back(Facet::triangle(tris[i][0], tris[i][1], tris[i][2]));
    }
    const std::vector<Index> old_star(star.begin(), star.end());
    index_.update(mirror_, old_star, added);
    if (!index_.intersections_of(mirror_, added).empty()) {
      index_.update(mirror_, added, old_star);
      mirror_.facets.resize(before);
      s_.rollback(mark);
      return Outcome::Rejected;
    }
    s_.commit(mark);
    chart_of_.resize(s_.facets().size(), kNone);
    for (std::size_t i = 0; i < tris.size(); ++i) chart_of_[before + i] = tri_chart[i];
    if (screen_) update_screen(star, before, tris, tri_chart);
    return Outcome::Removed;
  }

  void update_screen(const std::vector<FacetId>& star, std::size_t before, const Triangles& tris,
                     const std::vector<Index>& tri_chart) {
    screen_->commit(star, static_cast<FacetId>(before), tris.size());
    for (FacetId f : star) {
      const Index c = chart(f);
      if (c != kNone && c < static_cast<Index>(quad_facets_.size())) {
        auto& list = quad_facets_[c];
        list.erase(std::remove(list.begin(), list.end(), f), list.end());
      }
    }
    for (std::size_t i = 0; i < tris.size(); ++i)
      if (tri_chart[i] != kNone && tri_chart[i] < static_cast<Index>(quad_facets_.size()))
        quad_facets_[tri_chart[i]].push_back(static_cast<FacetId>(before + i));
  }

  MeshStore& s_;
  const ChartPainting& charts_;
  std::vector<Index>& chart_of_;
  const std::vector<Vec3> P_;  // no vertex moves or is created here
  PolySurface mirror_;
  IncrementalIntersectionIndex index_;
  std::optional<RemovalScreen> screen_;            // none when eps = 0
  const PolySurface* input_ = nullptr;             // the input boundary, with the screen
  const std::vector<std::uint8_t>* sharp_;         // sharp_input_edges(*input_), with the screen
  std::vector<std::vector<FacetId>> quad_facets_;  // alive facets of each quad chart
};

// One pass over the vertices; `chart_of` is extended with the new facets.
// Each removal is checked at once against the facets around it (exact,
// incremental index) and rolled back in the store when a new triangle would
// cross or touch the rest of the surface: the global rounds are left with the
// conflicts only the whole surface shows (a quad's other diagonal, the
// Hausdorff bound). Measured on fandisk with the frame field: without this,
// locks moved the crossings around for 24 rounds until every removal was
// undone. `rejected` counts the removals rolled back here.
// Then the edge flips between facets that stay triangles; `flipped` counts them.
std::size_t simplify_pass(MeshStore& s, const ChartPainting& charts, std::vector<Index>& chart_of,
                          const InputProximity* input_near, const std::vector<std::uint8_t>* sharp, double eps,
                          std::size_t& rejected, std::size_t& screened, std::size_t& flipped) {
  SimplifyPass pass(s, charts, chart_of, input_near, sharp, eps);
  const std::size_t removed = pass.run(rejected, screened);
  flipped = pass.flip_edges(rejected, screened);
  return removed;
}

// The quad-dominant surface of the store's current state: quad charts that
// are two triangles on their four corners (and not demoted) become quads.
struct Assembled {
  PolySurface surface;                       // points: every store vertex (ids kept)
  std::vector<std::vector<FacetId>> pieces;  // store facets of each output facet
  std::vector<Index> quad_chart;             // per output facet: the quad chart, or kNone
};

Assembled assemble(const MeshStore& s, const ChartPainting& charts, const std::vector<Index>& chart_of,
                   const std::vector<char>& demoted) {
  Assembled out;
  out.surface.points = positions(s);
  std::map<Index, std::vector<FacetId>> by_quad;
  for (FacetId f : s.alive_facets()) {
    const Index c = f < static_cast<FacetId>(chart_of.size()) ? chart_of[f] : kNone;
    if (c != kNone && c < static_cast<Index>(charts.quads.size()) && !demoted[c]) by_quad[c].push_back(f);
  }
  std::set<FacetId> merged;
  for (const auto& [q, facets] : by_quad) {
    if (facets.size() != 2) continue;
    std::set<VertexId> vs;
    for (FacetId f : facets)
      for (VertexId v : s.facet(f).corners) vs.insert(v);
    const auto& c = charts.quads[q].corners;
    if (vs != std::set<VertexId>(c.begin(), c.end())) continue;
    out.surface.facets.push_back(Facet::quad(c[0], c[1], c[2], c[3]));
    out.surface.origin.push_back(s.facet(facets.front()).provenance.input_facet);
    out.pieces.push_back(facets);
    out.quad_chart.push_back(q);
    merged.insert(facets.begin(), facets.end());
  }
  for (FacetId f : s.alive_facets()) {
    if (merged.count(f)) continue;
    const auto& c = s.facet(f).corners;
    HEXGAP_CHECK(c.size() == 3);
    out.surface.facets.push_back(Facet::triangle(c[0], c[1], c[2]));
    out.surface.origin.push_back(s.facet(f).provenance.input_facet);
    out.pieces.push_back({f});
    out.quad_chart.push_back(kNone);
  }
  return out;
}

BoundingBox facet_box(const PolySurface& s, const Facet& f, double grow) {
  BoundingBox b;
  for (int k = 0; k < f.size(); ++k) b.add(s.points[f.v[k]]);
  b.min = b.min - Vec3{grow, grow, grow};
  b.max = b.max + Vec3{grow, grow, grow};
  return b;
}

bool overlap(const BoundingBox& a, const BoundingBox& b) {
  for (int c = 0; c < 3; ++c)
    if (a.max[c] < b.min[c] || b.max[c] < a.min[c]) return false;
  return true;
}

// The certified Hausdorff test of the loop, with memory across rounds (every
// answer is still the certifier's): a facet of Q proven within eps of the
// input stays proven (store vertices never move, so the same corner ids are
// the same triangle or quad); an input facet proven within eps of Q stays
// proven while the facets of Q near it (those whose box meets its box grown
// by eps: exactly the certifier's candidates) are the same ones.
class CachedHausdorff {
 public:
  CachedHausdorff(const PolySurface& input, double eps) : input_(input), eps_(eps), input_near_(input.facets.size()) {}

  void check(const PolySurface& q, std::vector<Index>& far_q, std::vector<Index>& far_input) {
    far_q.clear();
    far_input.clear();
    std::vector<Key> key(q.facets.size());
    PolySurface sub;
    sub.points = q.points;
    std::vector<Index> sub_of;
    for (Index f = 0; f < static_cast<Index>(q.facets.size()); ++f) {
      key[f] = key_of(q.facets[f]);
      if (!q_ok_.count(key[f])) {
        sub.facets.push_back(q.facets[f]);
        sub_of.push_back(f);
      }
    }
    if (!sub.facets.empty()) {
      std::vector<char> far(sub.facets.size(), 0);
      for (Index i : facets_not_within(sub, input_, eps_).far_facets) far[i] = 1;
      for (std::size_t i = 0; i < far.size(); ++i) {
        if (far[i])
          far_q.push_back(sub_of[i]);
        else
          q_ok_.insert(key[sub_of[i]]);
      }
    }
    // The facets of Q near each input facet.
    std::vector<std::vector<Key>> near(input_.facets.size());
    {
      using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
      auto box = [](const PolySurface& s, const Facet& f, double grow, std::size_t info) {
        double lo[3], hi[3];
        for (int c = 0; c < 3; ++c) lo[c] = hi[c] = s.points[f.v[0]][c];
        for (int k = 1; k < f.size(); ++k)
          for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], s.points[f.v[k]][c]);
            hi[c] = std::max(hi[c], s.points[f.v[k]][c]);
          }
        for (int c = 0; c < 3; ++c) {
          lo[c] -= grow;  // a little more than eps: a superset of the certifier's candidates
          hi[c] += grow;
        }
        return Box(lo, hi, info);
      };
      std::vector<Box> bi, bq;
      const double grow = eps_ * (1 + 1e-9) + 1e-300;
      for (std::size_t f = 0; f < input_.facets.size(); ++f) bi.push_back(box(input_, input_.facets[f], grow, f));
      for (std::size_t f = 0; f < q.facets.size(); ++f) bq.push_back(box(q, q.facets[f], 0, f));
      CGAL::box_intersection_d(bi.begin(), bi.end(), bq.begin(), bq.end(),
                               [&](const Box& a, const Box& b) { near[a.info()].push_back(key[b.info()]); });
      for (auto& n : near) std::sort(n.begin(), n.end());
    }
    PolySurface sub_in;
    sub_in.points = input_.points;
    std::vector<Index> in_of;
    for (Index f = 0; f < static_cast<Index>(input_.facets.size()); ++f)
      if (!(input_proven_.size() > static_cast<std::size_t>(f) && input_proven_[f] && input_near_[f] == near[f])) {
        sub_in.facets.push_back(input_.facets[f]);
        in_of.push_back(f);
      }
    input_proven_.resize(input_.facets.size(), 0);
    if (!sub_in.facets.empty()) {
      std::vector<char> far(sub_in.facets.size(), 0);
      for (Index i : facets_not_within(sub_in, q, eps_).far_facets) far[i] = 1;
      for (std::size_t i = 0; i < far.size(); ++i) {
        const Index f = in_of[i];
        if (far[i]) {
          far_input.push_back(f);
          input_proven_[f] = 0;
        } else {
          input_proven_[f] = 1;
          input_near_[f] = std::move(near[f]);
        }
      }
    }
  }

 private:
  using Key = std::array<Index, 4>;  // corners from the smallest id, in order (kNone-padded)
  static Key key_of(const Facet& f) {
    Key k{kNone, kNone, kNone, kNone};
    int m = 0;
    for (int i = 1; i < f.size(); ++i)
      if (f.v[i] < f.v[m]) m = i;
    for (int i = 0; i < f.size(); ++i) k[i] = f.v[(m + i) % f.size()];
    return k;
  }
  const PolySurface& input_;
  double eps_;
  std::set<Key> q_ok_;
  std::vector<std::vector<Key>> input_near_;
  std::vector<char> input_proven_;
};

// Below the imprint's rounding, no proof can succeed unless every imprinted
// vertex lies exactly on its input triangle (decided exactly): the reason
// when one does not, else "".
std::string below_imprint_rounding(const MeshStore& store, const PolySurface& input, double hausdorff) {
  BoundingBox box;
  for (const Vec3& p : input.points) box.add(p);
  if (!(hausdorff < kRoundingScale * box.diagonal())) return "";
  const auto nv = static_cast<VertexId>(store.vertices().size());
  for (VertexId v = static_cast<VertexId>(input.points.size()); v < nv; ++v) {
    if (!store.vertices()[v].alive) continue;
    const auto around = store.facets_around(v);
    if (around.empty()) continue;
    const Facet& F = input.facets.at(store.facet(around.front()).provenance.input_facet);
    if (!point_on_triangle(store.vertices()[v].position, input.points[F.v[0]], input.points[F.v[1]],
                           input.points[F.v[2]]))
      return "the Hausdorff bound is below the rounding of the imprinted vertices (vertex " + std::to_string(v) +
             " is not exactly on its input triangle)";
  }
  return "";
}

// What the restart loop locks after a pass: the removals (and quads) behind
// each conflict of the assembled surface, a self-intersection first, else a
// facet beyond the Hausdorff bound. Items: vertex ids below nv, then quad
// charts (nv + chart: demoted).
class ConflictBlame {
 public:
  ConflictBlame(const PolySurface& input, double hausdorff, std::size_t nv)
      : input_(input), hausdorff_(hausdorff), nv_(nv), cached_hausdorff_(input, hausdorff) {}

  // The items to lock; `conflict` says whether the surface had one.
  std::set<Index> items(const MeshStore& s, const Assembled& a, bool& conflict) {
    s_ = &s;
    a_ = &a;
    items_.clear();
    conflict = false;
    // From the third conflicting round on, the blame widens to the facets
    // around each offending one (faster convergence where many removals
    // interact; still only items the conflict involves).
    widen_ = conflict_rounds_ >= 2;
    facets_at_.clear();
    if (widen_) {
      facets_at_.resize(a.surface.points.size());
      for (Index f = 0; f < static_cast<Index>(a.surface.facets.size()); ++f)
        for (int k = 0; k < a.surface.facets[f].size(); ++k) facets_at_[a.surface.facets[f].v[k]].push_back(f);
    }
    for (auto [f, g] : intersecting_facet_pairs(a.surface)) {
      blame_facet(f, conflict);
      blame_facet(g, conflict);
    }
    if (!conflict) blame_hausdorff(conflict);
    if (conflict) ++conflict_rounds_;
    return std::move(items_);
  }
  int conflict_rounds() const { return conflict_rounds_; }

 private:
  // The removed vertex behind each piece of output facet f; for a piece
  // made by an edge flip, its corners (a flip touching a locked vertex is
  // refused, so the flip is not made again).
  void blame_removals(Index f) {
    for (FacetId g : a_->pieces[f]) {
      const Provenance& p = s_->facet(g).provenance;
      if (p.removed_vertex != kNone) items_.insert(p.removed_vertex);
      if (p.created_by >= 0 && s_->op_kind(static_cast<std::size_t>(p.created_by)) == OpKind::FlipEdge)
        for (VertexId v : s_->facet(g).corners)
          if (!s_->is_locked(v)) items_.insert(v);
    }
  }
  // A quad is demoted only when it is itself an offending facet (its other
  // diagonal is what a quad adds); the widened blame locks removals only,
  // else the 1-rings of a few conflicts demote every quad around them
  // (measured: fandisk with the frame field lost all its quads that way).
  void blame_facet(Index f, bool& conflict) {
    conflict = true;
    blame_removals(f);
    if (a_->quad_chart[f] != kNone) items_.insert(static_cast<Index>(nv_) + a_->quad_chart[f]);
    if (widen_)
      for (int k = 0; k < a_->surface.facets[f].size(); ++k)
        for (Index g : facets_at_[a_->surface.facets[f].v[k]]) blame_removals(g);
  }
  void blame_hausdorff(bool& conflict) {
    std::vector<Index> far_q, far_input;
    cached_hausdorff_.check(a_->surface, far_q, far_input);
    for (Index f : far_q) blame_facet(f, conflict);
    for (Index f : far_input) {
      conflict = true;
      const Facet& F = input_.facets[f];
      for (int k = 0; k < F.size(); ++k) items_.insert(F.v[k]);
      const BoundingBox box = facet_box(input_, F, hausdorff_);
      for (std::size_t g = 0; g < a_->surface.facets.size(); ++g)
        if (overlap(box, facet_box(a_->surface, a_->surface.facets[g], 0))) blame_removals(static_cast<Index>(g));
    }
  }

  const PolySurface& input_;
  double hausdorff_;
  std::size_t nv_;
  CachedHausdorff cached_hausdorff_;
  int conflict_rounds_ = 0;
  const MeshStore* s_ = nullptr;
  const Assembled* a_ = nullptr;
  std::set<Index> items_;
  bool widen_ = false;
  std::vector<std::vector<Index>> facets_at_;
};

// The accepted state, compacted to the vertices used, with the quads'
// corners as anchors for §4.
void compact_output(const Assembled& a, const ChartPainting& charts, QuadDominantBoundary& out) {
  std::vector<Index> remap(a.surface.points.size(), kNone);
  PolySurface& q = out.surface;
  for (Facet f : a.surface.facets) {
    for (int k = 0; k < f.size(); ++k) {
      Index& r = remap[f.v[k]];
      if (r == kNone) {
        r = static_cast<Index>(q.points.size());
        q.points.push_back(a.surface.points[f.v[k]]);
      }
      f.v[k] = r;
    }
    q.facets.push_back(f);
  }
  q.origin = a.surface.origin;
  for (std::size_t f = 0; f < a.surface.facets.size(); ++f) {
    const Index c = a.quad_chart[f];
    if (c == kNone) continue;
    ++out.quads;
    const QuadChart& chart = charts.quads[c];
    for (int k = 0; k < 4; ++k) out.anchors.push_back({remap[chart.corners[k]], chart.corner_tet[k], chart.grid[k]});
  }
}

}  // namespace

std::vector<std::array<VertexId, 3>> min_weight_triangulation(const std::vector<Vec3>& points,
                                                              const std::vector<VertexId>& loop) {
  return mwt(nullptr, points, loop);
}

QuadDominantBoundary simplify_charts(MeshStore& store, const ChartPainting& charts, const PolySurface& input,
                                     double hausdorff) {
  QuadDominantBoundary out;
  out.hausdorff = hausdorff;
  const std::size_t nv = store.vertices().size(), nq = charts.quads.size();
  out.unresolved_reason = below_imprint_rounding(store, input, hausdorff);
  if (!out.unresolved_reason.empty()) {
    out.unresolved = true;
    return out;
  }
  std::vector<char> demoted(nq, 0);
  std::vector<Index> chart_of;
  constexpr int kLocalRounds = 24;
  ConflictBlame blame(input, hausdorff, nv);
  const InputProximity input_near(input, 0.9 * hausdorff);
  const std::vector<std::uint8_t> sharp = hausdorff > 0 ? sharp_input_edges(input) : std::vector<std::uint8_t>{};
  RestartLoop loop;
  loop.lockable_items = nv + nq;
  loop.is_locked = [&](Index i) {
    return static_cast<std::size_t>(i) < nv ? store.is_locked(i) : demoted[static_cast<std::size_t>(i) - nv] != 0;
  };
  loop.lock = [&](Index i) {
    if (static_cast<std::size_t>(i) < nv)
      store.lock_vertex(i);
    else
      demoted[static_cast<std::size_t>(i) - nv] = 1;
  };
  loop.step = [&](MeshStore& s) {
    chart_of = charts.chart_of;
    out.removed_vertices =
        simplify_pass(s, charts, chart_of, hausdorff > 0 ? &input_near : nullptr, hausdorff > 0 ? &sharp : nullptr,
                      hausdorff, out.rejected_removals, out.screened_removals, out.flipped_edges);
  };
  loop.blame = [&](const MeshStore& s) {
    bool conflict = false;
    std::set<Index> items = blame.items(s, assemble(s, charts, chart_of, demoted), conflict);
    if (conflict && blame.conflict_rounds() > kLocalRounds) {
      // Escalation bounds the work: after kLocalRounds local restarts, every
      // removal of this pass is undone for good (the imprinted surface, whose
      // quads are merged only where they already were two triangles).
      for (VertexId v = 0; v < static_cast<VertexId>(charts.quad_corner.size()); ++v)
        if (!s.vertices()[v].alive) items.insert(v);
    }
    std::vector<Index> fresh;
    for (Index i : items)
      if (!loop.is_locked(i)) fresh.push_back(i);
    if (conflict && fresh.empty()) {
      out.unresolved = true;
      out.unresolved_reason =
          "a conflict that no vertex lock can mend (the imprinted surface itself is not within the "
          "Hausdorff bound, or crosses itself)";
    }
    return fresh;
  };
  out.restarts = run_restart_loop(store, loop);
  compact_output(assemble(store, charts, chart_of, demoted), charts, out);
  out.demoted_quads = static_cast<std::size_t>(std::count(demoted.begin(), demoted.end(), 1));
  return out;
}

}  // namespace hexgap
