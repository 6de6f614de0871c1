#include "algorithms/fill/star_placement.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <random>

namespace hexgap {

namespace {

template <class Rate>
Vec3 pattern_search(Vec3 start, double step, int rounds, const Rate& rate, double& rated) {
  Vec3 x = start;
  rated = rate(x, -std::numeric_limits<double>::infinity());
  const double smallest = 1e-3 * step;
  const Vec3 directions[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int round = 0; round < rounds && step > smallest; ++round) {
    Vec3 better = x;
    double best = rated;
    for (const Vec3& d : directions) {
      const Vec3 y = x + step * d;
      if (const double q = rate(y, best); q > best) {
        best = q;
        better = y;
      }
    }
    if (best > rated) {
      rated = best;
      x = better;
    } else {
      step *= 0.5;
    }
  }
  return x;
}

}  // namespace

double tet_rating(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  if (!(dot(cross(b - a, c - a), d - a) > 0)) return kInvertedRating;
  return tet_min_dihedral_degrees(a, b, c, d);
}

double tet_rating(const std::vector<Vec3>& points, const Tet& t) {
  return tet_rating(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
}

double star_rating(const TetStore& store, Index v, const std::vector<TetId>& star, Vec3 x) {
  std::size_t first = 0;
  return star_rating_above(store, v, star, x, -std::numeric_limits<double>::infinity(), first);
}

double star_rating_above(const TetStore& store, Index v, const std::vector<TetId>& star, Vec3 x, double floor,
                         std::size_t& first) {
  const auto& p = store.points();
  double w = std::numeric_limits<double>::infinity();
  const std::size_t n = star.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (first + k) % n;
    const Tet& t = store.tet(star[i]);
    Vec3 c[4];
    for (int j = 0; j < 4; ++j) c[j] = t[j] == v ? x : p[t[j]];
    w = std::min(w, tet_rating(c[0], c[1], c[2], c[3]));
    if (w <= floor) {
      first = i;
      return w;
    }
  }
  return w;
}

Vec3 best_star_position(const TetStore& store, Index v, const std::vector<TetId>& star, int samples, int rounds,
                        double& best) {
  const auto& p = store.points();
  Vec3 centroid{0, 0, 0}, lo = p[v], hi = p[v];
  double spacing = 0;
  int n = 0;
  for (TetId t : star)
    for (Index w : store.tet(t))
      if (w != v) {
        centroid = centroid + p[w];
        spacing += norm(p[w] - p[v]);
        ++n;
        lo = {std::min(lo.x, p[w].x), std::min(lo.y, p[w].y), std::min(lo.z, p[w].z)};
        hi = {std::max(hi.x, p[w].x), std::max(hi.y, p[w].y), std::max(hi.z, p[w].z)};
      }
  if (n == 0) {
    best = star_rating(store, v, star, p[v]);
    return p[v];
  }
  centroid = (1.0 / n) * centroid;
  std::size_t first = 0;  // the tet that last ruled a place out is rated first
  auto rate = [&](Vec3 y, double floor) { return star_rating_above(store, v, star, y, floor, first); };
  Vec3 from = p[v];
  double from_rating = rate(from, -std::numeric_limits<double>::infinity());
  auto consider = [&](Vec3 x) {
    if (const double q = rate(x, from_rating); q > from_rating) {
      from_rating = q;
      from = x;
    }
  };
  consider(centroid);
  std::mt19937 generator(static_cast<std::uint32_t>(v));
  auto unit = [&] { return static_cast<double>(generator() >> 8) * 0x1p-24; };
  for (int i = 0; i < samples; ++i)
    consider({lo.x + (hi.x - lo.x) * unit(), lo.y + (hi.y - lo.y) * unit(), lo.z + (hi.z - lo.z) * unit()});
  return pattern_search(from, 0.1 * spacing / n, rounds, rate, best);
}

std::vector<Vec3> best_joint_positions(const TetStore& store, const std::vector<Index>& vertices,
                                       const std::vector<TetId>& tets, double target, int rounds) {
  const auto& p = store.points();
  std::vector<Vec3> x;
  for (Index v : vertices) x.push_back(p[v]);
  // The place of a corner: moved when it is one of `vertices`.
  auto place = [&](Index w) {
    const auto it = std::find(vertices.begin(), vertices.end(), w);
    return it == vertices.end() ? p[w] : x[static_cast<std::size_t>(it - vertices.begin())];
  };
  auto rating = [&](std::size_t k) {
    const Tet& c = store.tet(tets[k]);
    return tet_rating(place(c[0]), place(c[1]), place(c[2]), place(c[3]));
  };
  auto shortfall = [&](double r) { return std::max(0.0, target - r); };
  std::vector<double> rated(tets.size());
  std::vector<std::vector<std::size_t>> star(vertices.size());  // positions in `tets` of each vertex's tets
  double total = 0, spacing = 0;
  int edges = 0;
  for (std::size_t k = 0; k < tets.size(); ++k) {
    const Tet& c = store.tet(tets[k]);
    rated[k] = rating(k);
    total += shortfall(rated[k]);
    for (std::size_t i = 0; i < vertices.size(); ++i)
      if (std::find(c.begin(), c.end(), vertices[i]) != c.end()) star[i].push_back(k);
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b, ++edges) spacing += norm(p[c[a]] - p[c[b]]);
  }
  double step = edges > 0 ? 0.1 * spacing / edges : 0;
  const double smallest = 1e-3 * step;
  const Vec3 directions[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<char> in_star(tets.size(), 0);
  std::vector<double> trial, kept;
  for (int round = 0; round < rounds && step > smallest; ++round) {
    bool moved = false;
    for (std::size_t i = 0; i < vertices.size(); ++i) {  // each vertex in turn, the others where the search put them
      // Only vertex i's tets change: the rest's shortfall and worst are fixed.
      double rest = total, rest_worst = std::numeric_limits<double>::infinity(), worst_now = rest_worst;
      for (std::size_t k : star[i]) {
        in_star[k] = 1;
        rest -= shortfall(rated[k]);
      }
      for (std::size_t k = 0; k < tets.size(); ++k) {
        worst_now = std::min(worst_now, rated[k]);
        if (!in_star[k]) rest_worst = std::min(rest_worst, rated[k]);
      }
      double best_total = total, best_worst = worst_now;
      const Vec3 at = x[i];
      Vec3 better = at;
      for (const Vec3& d : directions) {
        x[i] = at + step * d;
        trial.clear();
        double sum = rest, worst = rest_worst;
        for (std::size_t k : star[i]) {
          trial.push_back(rating(k));
          sum += shortfall(trial.back());
          worst = std::min(worst, trial.back());
        }
        if (sum < best_total || (sum == best_total && worst > best_worst)) {
          best_total = sum;
          best_worst = worst;
          better = x[i];
          kept = trial;
        }
      }
      x[i] = better;
      for (std::size_t k : star[i]) in_star[k] = 0;
      if (same_coordinates(better, at)) continue;
      moved = true;
      total = best_total;
      for (std::size_t j = 0; j < star[i].size(); ++j) rated[star[i][j]] = kept[j];
    }
    if (!moved) step *= 0.5;
  }
  return x;
}

}  // namespace hexgap
