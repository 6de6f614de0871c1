// Benchmarks of the robust core (Google Benchmark). Not timed tests: run
//   build/release/tools/bench/hexgap_bench_robust
// and read the medians; the ratios to CGAL are printed as counters.
//
// Meshes are generated (a torus of n x m quads, split or kept as quads), so
// the benchmark needs nothing outside the repository.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "robust/hausdorff.h"
#include "robust/reference/cgal_hausdorff.h"
#include "robust/reference/cgal_self_intersections.h"
#include "robust/self_intersection.h"

namespace hexgap {
namespace {

// Torus with n x m vertices (R = 1, r = 0.35); quads or two triangles per cell.
PolySurface torus(int n, int m, bool quads) {
  PolySurface s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      s.points.push_back(
          {(1 + 0.35 * std::cos(v)) * std::cos(u), (1 + 0.35 * std::cos(v)) * std::sin(u), 0.35 * std::sin(v)});
    }
  auto id = [&](int i, int j) { return static_cast<Index>((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (quads) {
        s.facets.push_back(Facet::quad(a, b, c, d));
      } else {
        s.facets.push_back(Facet::triangle(a, b, c));
        s.facets.push_back(Facet::triangle(a, c, d));
      }
    }
  return s;
}

// Triangle counts: 100k ~ (224 x 224 x 2), 1.1M ~ (742 x 742 x 2).
const PolySurface& mesh(int which, bool quads = false) {
  static const PolySurface t100k = torus(224, 224, false), t1m = torus(742, 742, false), q100k = torus(224, 224, true);
  if (quads) return q100k;
  return which == 0 ? t100k : t1m;
}

void BM_SelfIntersection_hexgap(benchmark::State& state) {
  const PolySurface& s = mesh(static_cast<int>(state.range(0)));
  std::size_t pairs = 0;
  for (auto _ : state) pairs = intersecting_facet_pairs(s).size();
  state.counters["triangles"] = static_cast<double>(s.facets.size());
  state.counters["pairs"] = static_cast<double>(pairs);
}
BENCHMARK(BM_SelfIntersection_hexgap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SelfIntersection_hexgap_quads(benchmark::State& state) {
  const PolySurface& s = mesh(0, true);
  for (auto _ : state) benchmark::DoNotOptimize(intersecting_facet_pairs(s).size());
  state.counters["quads"] = static_cast<double>(s.facets.size());
}
BENCHMARK(BM_SelfIntersection_hexgap_quads)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SelfIntersection_cgal(benchmark::State& state) {
  const PolySurface& s = mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(reference::cgal_intersecting_facet_pairs(s).size());
  state.counters["triangles"] = static_cast<double>(s.facets.size());
}
BENCHMARK(BM_SelfIntersection_cgal)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DoesSelfIntersect_cgal(benchmark::State& state) {
  const PolySurface& s = mesh(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(reference::cgal_does_self_intersect(s));
}
BENCHMARK(BM_DoesSelfIntersect_cgal)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// A local edit: move one vertex (its 6 triangles) and the vertex next to it
// (10 distinct facets in all), update the index, re-check those facets.
void BM_IncrementalRecheck10(benchmark::State& state) {
  PolySurface s = mesh(static_cast<int>(state.range(0)));
  IncrementalIntersectionIndex index(s);
  std::vector<std::vector<Index>> star(s.points.size());
  for (Index f = 0; f < static_cast<Index>(s.facets.size()); ++f)
    for (int k = 0; k < 3; ++k) star[s.facets[f].v[k]].push_back(f);
  std::mt19937 rng(3);
  std::uniform_int_distribution<Index> pick(0, static_cast<Index>(s.points.size()) - 2);
  std::size_t checked = 0;
  for (auto _ : state) {
    Index v = pick(rng);
    std::vector<Index> touched = star[v];
    for (Index f : star[v + 1])
      if (std::find(touched.begin(), touched.end(), f) == touched.end()) touched.push_back(f);
    touched.resize(std::min<std::size_t>(touched.size(), 10));
    s.points[v] = s.points[v] + Vec3{1e-4, 0, 0};
    index.update(s, touched, touched);
    benchmark::DoNotOptimize(index.intersections_of(s, touched).size());
    checked += touched.size();
  }
  state.counters["facets_per_edit"] =
      benchmark::Counter(static_cast<double>(checked), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_IncrementalRecheck10)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Hausdorff: the 100k torus against a copy with every vertex moved by up to
// 1e-4 (of a unit-size model); certify eps = 1e-3 (hexgap) / compute within
// error 1e-4 (CGAL).
const PolySurface& perturbed_100k() {
  static const PolySurface p = [] {
    PolySurface s = mesh(0);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-1e-4 / std::sqrt(3.0), 1e-4 / std::sqrt(3.0));
    for (Vec3& q : s.points) q = q + Vec3{d(rng), d(rng), d(rng)};
    return s;
  }();
  return p;
}

void BM_Hausdorff_hexgap(benchmark::State& state) {
  const PolySurface &a = mesh(0), &b = perturbed_100k();
  bool certified = false;
  for (auto _ : state) certified = certify_hausdorff(a, b, 1e-3).certified;
  state.counters["certified"] = certified;
}
BENCHMARK(BM_Hausdorff_hexgap)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Hausdorff_cgal_bounded_error(benchmark::State& state) {
  const PolySurface &a = mesh(0), &b = perturbed_100k();
  double d = 0;
  for (auto _ : state) d = reference::cgal_bounded_error_hausdorff(a, b, 1e-4);
  state.counters["distance"] = d;
}
BENCHMARK(BM_Hausdorff_cgal_bounded_error)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace hexgap

BENCHMARK_MAIN();
