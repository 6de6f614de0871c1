// robust/versioned_intersections: every version's pairs against a full
// recompute (intersecting_facet_pairs) of that version, on random facet
// soups that lose and gain facets from one version to the next, in shuffled
// order, and on the cases that restart the history.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "robust/self_intersection.h"
#include "robust/versioned_intersections.h"

namespace hexgap {
namespace {

struct Soup {
  std::vector<Vec3> points;
  std::vector<Facet> pool;  // facets a version may hold
};

// Random points of the unit cube and random triangles and quads on them
// (many of them crossing, some not sound).
Soup random_soup(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0, 1);
  Soup s;
  for (int i = 0; i < 60; ++i) s.points.push_back({x(rng), x(rng), x(rng)});
  std::uniform_int_distribution<Index> v(0, 59);
  while (s.pool.size() < 240) {
    const Index a = v(rng), b = v(rng), c = v(rng), d = v(rng);
    if (a == b || b == c || a == c) continue;
    if (s.pool.size() % 3 == 0 && d != a && d != b && d != c)
      s.pool.push_back(Facet::quad(a, b, c, d));
    else
      s.pool.push_back(Facet::triangle(a, b, c));
  }
  return s;
}

PolySurface version(const Soup& soup, const std::vector<char>& in, std::mt19937& rng) {
  PolySurface s;
  s.points = soup.points;
  for (std::size_t i = 0; i < soup.pool.size(); ++i)
    if (in[i]) s.facets.push_back(soup.pool[i]);
  std::shuffle(s.facets.begin(), s.facets.end(), rng);
  return s;
}

TEST(VersionedIntersections, EveryVersionMatchesAFullRecompute) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Soup soup = random_soup(seed);
    std::mt19937 rng(seed + 100);
    std::bernoulli_distribution half(0.5), tenth(0.1);
    std::vector<char> in(soup.pool.size());
    for (auto& b : in) b = half(rng);
    VersionedIntersections versions;
    std::size_t nonempty = 0;
    for (int step = 0; step < 25; ++step) {
      const PolySurface s = version(soup, in, rng);
      const auto expected = intersecting_facet_pairs(s);
      EXPECT_EQ(versions.pairs(s), expected) << "seed " << seed << " version " << step;
      nonempty += !expected.empty();
      for (auto& b : in)
        if (tenth(rng)) b = !b;  // facets go and come back
    }
    EXPECT_GT(nonempty, 20u);
  }
}

TEST(VersionedIntersections, OtherPointsOrARepeatedFacetAreCheckedWhole) {
  const Soup soup = random_soup(4);
  std::mt19937 rng(5);
  std::vector<char> in(soup.pool.size(), 1);
  VersionedIntersections versions;
  PolySurface s = version(soup, in, rng);
  EXPECT_EQ(versions.pairs(s), intersecting_facet_pairs(s));
  s.points[7] = s.points[7] + Vec3{0.2, -0.1, 0.3};  // a facet's pairs change with no facet new
  EXPECT_EQ(versions.pairs(s), intersecting_facet_pairs(s));
  s.facets.push_back(s.facets.front());  // the same facet twice
  EXPECT_EQ(versions.pairs(s), intersecting_facet_pairs(s));
  s.facets.pop_back();
  EXPECT_EQ(versions.pairs(s), intersecting_facet_pairs(s));
}

}  // namespace
}  // namespace hexgap
