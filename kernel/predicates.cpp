#include "kernel/predicates.h"

#include <atomic>

#include "kernel/check.h"
#include "kernel/kernel.h"

namespace hexgap {
namespace {

struct AtomicCounter {
  std::atomic<std::uint64_t> calls{0}, degenerate{0};
  void count(bool is_degenerate) {
    calls.fetch_add(1, std::memory_order_relaxed);
    if (is_degenerate) degenerate.fetch_add(1, std::memory_order_relaxed);
  }
  PredicateCounter read() const { return {calls.load(), degenerate.load()}; }
  void reset() {
    calls = 0;
    degenerate = 0;
  }
};
AtomicCounter g_orient3d, g_orient2d, g_collinear3d, g_coplanar;
std::atomic<std::uint64_t> g_filter[4];

Sign to_sign(CGAL::Orientation o) {
  return o == CGAL::POSITIVE ? Sign::Positive : (o == CGAL::NEGATIVE ? Sign::Negative : Sign::Zero);
}

}  // namespace

void fail_invariant(const char* expr, const char* file, int line, const char* func, const std::string& detail) {
  std::string text = std::string("internal error: invariant `") + expr + "` failed in " + func + " (" + file + ":" +
                     std::to_string(line) + ")";
  if (!detail.empty()) text += ": " + detail;
  throw InternalError(text);
}

Sign orient3d(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  HEXGAP_CHECK(is_finite(a) && is_finite(b) && is_finite(c) && is_finite(d));
  Sign s = to_sign(CGAL::orientation(cgal::to_cgal(a), cgal::to_cgal(b), cgal::to_cgal(c), cgal::to_cgal(d)));
  g_orient3d.count(s == Sign::Zero);
  return s;
}

Sign orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  HEXGAP_CHECK(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(bx) && std::isfinite(by) && std::isfinite(cx) &&
               std::isfinite(cy));
  Sign s = to_sign(CGAL::orientation(cgal::Point2(ax, ay), cgal::Point2(bx, by), cgal::Point2(cx, cy)));
  g_orient2d.count(s == Sign::Zero);
  return s;
}

bool collinear3d(Vec3 a, Vec3 b, Vec3 c) {
  HEXGAP_CHECK(is_finite(a) && is_finite(b) && is_finite(c));
  bool result = CGAL::collinear(cgal::to_cgal(a), cgal::to_cgal(b), cgal::to_cgal(c));
  g_collinear3d.count(result);
  return result;
}

Sign coplanar_orientation(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  HEXGAP_CHECK(is_finite(a) && is_finite(b) && is_finite(c) && is_finite(d));
  const auto A = cgal::to_cgal(a), B = cgal::to_cgal(b), C = cgal::to_cgal(c), D = cgal::to_cgal(d);
  HEXGAP_CHECK_MSG(!CGAL::collinear(A, B, C) && CGAL::orientation(A, B, C, D) == CGAL::COPLANAR,
                   "coplanar_orientation needs a non-collinear a, b, c and a coplanar d");
  Sign s = to_sign(CGAL::coplanar_orientation(A, B, C, D));
  g_coplanar.count(s == Sign::Zero);
  return s;
}

int compare_lexicographic(Vec3 a, Vec3 b) {
  for (int i = 0; i < 3; ++i) {
    if (a[i] < b[i]) return -1;
    if (a[i] > b[i]) return 1;
  }
  return 0;
}

void note_filter_failure(FilterSite site) { g_filter[static_cast<int>(site)].fetch_add(1, std::memory_order_relaxed); }

PredicateStats predicate_stats() {
  PredicateStats s{g_orient3d.read(), g_orient2d.read(), g_collinear3d.read(), g_coplanar.read()};
  s.filter_failures_det3 = g_filter[0].load();
  s.filter_failures_points_within = g_filter[1].load();
  s.filter_failures_volume_sign = g_filter[2].load();
  s.filter_failures_hex_jacobian = g_filter[3].load();
  return s;
}

void reset_predicate_stats() {
  g_orient3d.reset();
  g_orient2d.reset();
  g_collinear3d.reset();
  g_coplanar.reset();
  for (auto& f : g_filter) f = 0;
}

}  // namespace hexgap
