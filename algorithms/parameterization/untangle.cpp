#include "algorithms/parameterization/untangle.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "algorithms/solvers/lbfgs.h"

namespace hexgap {
namespace {

using Rows = std::array<Vec3, 3>;

// K = h J of a tet whose corner values are `terms`, J's row k the gradient of
// coordinate k.
Rows scaled_jacobian(const TetMapTerms& terms, const std::array<Vec3, 4>& gradients, double h,
                     const std::vector<double>& x) {
  Rows K{Vec3{0, 0, 0}, Vec3{0, 0, 0}, Vec3{0, 0, 0}};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      const MapTerm& m = terms[i][k];
      const double value = m.var == kNone ? m.constant : m.sign * x[m.var] + m.constant;
      K[k] = K[k] + (h * value) * gradients[i];
    }
  return K;
}

double det(const Rows& K) { return dot(K[0], cross(K[1], K[2])); }

double chi(double D, double eps) { return 0.5 * (D + std::sqrt(eps * eps + D * D)); }

// Some tets of the problem (ids into its arrays) and their terms over the
// sub-problem's own unknowns.
struct SubProblem {
  const MapUntangleProblem& p;
  std::vector<Index> tets;
  std::vector<TetMapTerms> terms;

  Rows jacobian(std::size_t i, const std::vector<double>& x) const {
    return scaled_jacobian(terms[i], (*p.gradients)[tets[i]], p.hex_edge, x);
  }
  double volume(std::size_t i) const { return (*p.volumes)[tets[i]]; }
};

// The worst determinant of K over the sub-problem, and how many are not positive.
double min_det(const SubProblem& q, const std::vector<double>& x, std::size_t& inverted) {
  double m = HUGE_VAL;
  inverted = 0;
  for (std::size_t i = 0; i < q.tets.size(); ++i) {
    if (!(q.volume(i) > 0)) continue;
    const double D = det(q.jacobian(i, x));
    m = std::min(m, D);
    if (!(D > 0)) ++inverted;
  }
  return m;
}

// The energy of a sub-problem at x for one eps, and its gradient. Each tet's
// share is computed in parallel into its own slot, then summed and scattered
// in tet order: the result does not depend on the thread count.
class Energy {
 public:
  Energy(const SubProblem& q, double align, std::size_t unknowns)
      : q_(q), align_(align), tet_energy_(q.tets.size()), start_(unknowns + 1, 0) {
    tet_gradient_.resize(q.tets.size());
    // Each unknown's uses (tet, coordinate, the corner's barycentric
    // gradient times the term's sign) in the tets with a volume, in tet
    // order: the gradient is gathered per unknown, in parallel and in a
    // fixed order, reading the uses in sequence.
    for (std::size_t i = 0; i < q.terms.size(); ++i) {
      if (!(q.volume(i) > 0)) continue;
      for (const auto& corner : q.terms[i])
        for (const MapTerm& m : corner)
          if (m.var != kNone) ++start_[m.var + 1];
    }
    for (std::size_t v = 0; v < unknowns; ++v) start_[v + 1] += start_[v];
    uses_.resize(start_[unknowns]);
    std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < q.terms.size(); ++i) {
      if (!(q.volume(i) > 0)) continue;
      const std::array<Vec3, 4>& g = (*q.p.gradients)[q.tets[i]];
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k)
          if (const MapTerm& m = q.terms[i][c][k]; m.var != kNone)
            uses_[next[m.var]++] = Use{double(m.sign) * g[c], static_cast<Index>(i), static_cast<std::uint8_t>(k)};
    }
  }
  double eps = 1;

  double operator()(const std::vector<double>& x, std::vector<double>* gradient) const {
    const bool want = gradient != nullptr;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, q_.tets.size(), 256),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i != r.end(); ++i) tet_energy_[i] = tet(x, i, want);
                      });
    double total = 0;
    for (double e : tet_energy_) total += e;
    if (!gradient) return total;
    gradient->assign(x.size(), 0.0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, x.size(), 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t v = r.begin(); v != r.end(); ++v) {
                          double sum = 0;
                          for (std::size_t j = start_[v]; j < start_[v + 1]; ++j) {
                            const Use& u = uses_[j];
                            sum += dot(tet_gradient_[u.tet][u.k], u.gradient);
                          }
                          (*gradient)[v] = sum;
                        }
                      });
    return total;
  }

 private:
  // Tet i's energy; with `gradient`, its derivative by J's rows into tet_gradient_[i].
  double tet(const std::vector<double>& x, std::size_t i, bool gradient) const {
    const double vol = q_.volume(i);
    if (!(vol > 0)) return 0;
    const Frame& A = (*q_.p.targets)[q_.tets[i]];
    const Rows K = q_.jacobian(i, x);
    const Rows cof{cross(K[1], K[2]), cross(K[2], K[0]), cross(K[0], K[1])};
    const double D = dot(K[0], cof[0]);
    const double root = std::sqrt(eps * eps + D * D);
    const double c = 0.5 * (D + root), dc = 0.5 * (1 + D / root);
    const double frob = dot(K[0], K[0]) + dot(K[1], K[1]) + dot(K[2], K[2]);
    const double c23 = std::cbrt(c * c);
    double align_term = 0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 r = K[k] - A[k];
      align_term += dot(r, r);
    }
    if (gradient) {
      // d/dK of each term; dD/dK = cof.
      const double dD = -(2.0 / 3.0) * frob / (c23 * c) * dc + 2 * D / c - (D * D + 1) / (c * c) * dc;
      for (int k = 0; k < 3; ++k)
        tet_gradient_[i][k] = (vol * q_.p.hex_edge) * ((2 / c23) * K[k] + dD * cof[k] + (2 * align_) * (K[k] - A[k]));
    }
    return vol * (frob / c23 + (D * D + 1) / c + align_ * align_term);
  }

  struct Use {
    Vec3 gradient;  // the corner's barycentric gradient, signed as the term
    Index tet;
    std::uint8_t k;
  };
  const SubProblem& q_;
  double align_;
  mutable std::vector<double> tet_energy_;
  mutable std::vector<Rows> tet_gradient_;
  std::vector<std::size_t> start_;
  std::vector<Use> uses_;
};

bool same_term(const MapTerm& a, const MapTerm& b) {
  return a.var == b.var && a.constant == b.constant && (a.var == kNone || a.sign == b.sign);
}

// Whether the relations alone make the tet flat whatever the unknowns: one
// coordinate the same term at all four corners, or two corners the same
// terms in all three. Such a tet would only pull its neighbours as eps falls.
bool always_flat(const TetMapTerms& t) {
  for (int k = 0; k < 3; ++k)
    if (same_term(t[0][k], t[1][k]) && same_term(t[0][k], t[2][k]) && same_term(t[0][k], t[3][k])) return true;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      if (same_term(t[a][0], t[b][0]) && same_term(t[a][1], t[b][1]) && same_term(t[a][2], t[b][2])) return true;
  return false;
}

// Tets by unknown, compressed rows: tets_of(v) = ids[start[v] .. start[v+1]).
struct TetsOfUnknown {
  std::vector<std::size_t> start;
  std::vector<Index> ids;
};

TetsOfUnknown tets_of_unknowns(const MapUntangleProblem& p, std::size_t unknowns) {
  TetsOfUnknown out{std::vector<std::size_t>(unknowns + 1, 0), {}};
  auto each = [&](auto&& visit) {
    for (std::size_t t = 0; t < p.tets(); ++t) {
      if (!((*p.volumes)[t] > 0)) continue;
      for (const auto& corner : p.terms(static_cast<Index>(t)))
        for (const MapTerm& m : corner)
          if (m.var != kNone) visit(m.var, static_cast<Index>(t));
    }
  };
  each([&](Index v, Index) { ++out.start[v + 1]; });
  for (std::size_t v = 0; v < unknowns; ++v) out.start[v + 1] += out.start[v];
  out.ids.resize(out.start[unknowns]);
  std::vector<std::size_t> next(out.start.begin(), out.start.end() - 1);
  each([&](Index v, Index t) { out.ids[next[v]++] = t; });
  return out;
}

// The tets within `rings` steps of the inverted ones, a step joining two
// tets that share an unknown: their unknowns are the sub-problem's (listed
// in `globals`), and its tets every tet that uses one of them, where the
// other unknowns are held as constants.
SubProblem local_problem(const MapUntangleProblem& p, const std::vector<double>& x, int rings,
                         std::vector<Index>& globals) {
  const std::size_t nt = p.tets();
  const TetsOfUnknown by_unknown = tets_of_unknowns(p, x.size());
  std::vector<Index> frontier;
  std::vector<char> in_region(nt, 0), active(x.size(), 0), flat(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const TetMapTerms terms = p.terms(static_cast<Index>(t));
    flat[t] = always_flat(terms);
    if ((*p.volumes)[t] > 0 && !flat[t] && !(det(scaled_jacobian(terms, (*p.gradients)[t], p.hex_edge, x)) > 0)) {
      frontier.push_back(static_cast<Index>(t));
      in_region[t] = 1;
    }
  }
  for (int ring = 0; ring <= rings; ++ring) {
    std::vector<Index> next;
    for (Index t : frontier)
      for (const auto& corner : p.terms(t))
        for (const MapTerm& m : corner) {
          if (m.var == kNone || active[m.var]) continue;
          active[m.var] = 1;
          if (ring == rings) continue;
          for (std::size_t j = by_unknown.start[m.var]; j < by_unknown.start[m.var + 1]; ++j)
            if (const Index u = by_unknown.ids[j]; !in_region[u]) {
              in_region[u] = 1;
              next.push_back(u);
            }
        }
    frontier.swap(next);
  }
  std::vector<Index> local(x.size(), kNone);
  globals.clear();
  std::vector<char> uses(nt, 0);
  for (std::size_t v = 0; v < x.size(); ++v) {
    if (!active[v]) continue;
    local[v] = static_cast<Index>(globals.size());
    globals.push_back(static_cast<Index>(v));
    for (std::size_t j = by_unknown.start[v]; j < by_unknown.start[v + 1]; ++j) uses[by_unknown.ids[j]] = 1;
  }
  SubProblem q{p, {}, {}};
  for (std::size_t t = 0; t < nt; ++t) {
    if (!uses[t] || flat[t]) continue;
    q.tets.push_back(static_cast<Index>(t));
    TetMapTerms terms = p.terms(static_cast<Index>(t));
    for (auto& corner : terms)
      for (MapTerm& m : corner) {
        if (m.var == kNone) continue;
        if (local[m.var] == kNone) m.constant += m.sign * x[m.var];
        m.var = local[m.var];
      }
    q.terms.push_back(terms);
  }
  return q;
}

// The paper's loop: minimise, then let eps follow the worst determinant,
// shrinking faster when the energy falls slowly.
void untangle_rounds(const SubProblem& q, std::vector<double>& x, const MapUntangleOptions& options,
                     MapUntangleStats& st) {
  Energy energy(q, options.align_weight, x.size());
  energy.eps = options.initial_eps;
  LbfgsOptions lo;
  lo.max_iterations = options.iterations_per_round;
  lo.memory = options.lbfgs_memory;
  lo.relative_tolerance = 1e-7;
  double previous = energy(x, nullptr);
  std::vector<std::size_t> inverted_by_round;
  for (int round = 0; round < options.max_rounds; ++round) {
    const LbfgsResult r = minimise_lbfgs(energy, x, lo);
    ++st.rounds;
    st.iterations += r.iterations;
    std::size_t inverted = 0;
    const double D = std::min(min_det(q, x, inverted), 0.0);
    const double now = energy(x, nullptr);
    const double sigma = std::max(1 - now / previous, options.min_sigma);
    const double mu = (1 - sigma) * chi(D, energy.eps);
    energy.eps = D < mu ? 2 * std::sqrt(mu * (mu - D)) : 1e-10;
    if (inverted == 0 && std::fabs(previous - now) <= 1e-6 * std::fabs(now)) break;
    // Stalled (less than a twentieth gone in three rounds): what is left
    // inverted is held by the relations (measured on the bunny: 415 -> 93 in
    // 8 rounds, 83 after 15). Stopping after two rounds without a tenth gone
    // cost the rocker arm's global map 0.6 point of hexes.
    inverted_by_round.push_back(inverted);
    const std::size_t done = inverted_by_round.size();
    if (done > 3 && 20 * inverted >= 19 * inverted_by_round[done - 4]) break;
    previous = energy(x, nullptr);
  }
}

}  // namespace

double untangle_energy(const MapUntangleProblem& problem, const std::vector<double>& x, double eps, double align_weight,
                       std::vector<double>* gradient) {
  SubProblem all{problem, std::vector<Index>(problem.tets()), std::vector<TetMapTerms>(problem.tets())};
  for (std::size_t t = 0; t < all.tets.size(); ++t) {
    all.tets[t] = static_cast<Index>(t);
    all.terms[t] = problem.terms(static_cast<Index>(t));
  }
  Energy energy(all, align_weight, x.size());
  energy.eps = eps;
  return energy(x, gradient);
}

void untangle_map(const MapUntangleProblem& problem, std::vector<double>& x, const MapUntangleOptions& options,
                  MapUntangleStats* stats) {
  MapUntangleStats st;
  std::vector<Index> globals;
  const SubProblem q = local_problem(problem, x, options.region_rings, globals);
  std::vector<double> y(globals.size());
  for (std::size_t i = 0; i < globals.size(); ++i) y[i] = x[globals[i]];
  st.region_tets = q.tets.size();
  min_det(q, y, st.inverted_before);
  st.inverted_after = st.inverted_before;
  if (st.inverted_before > 0) {
    const std::vector<double> start = y;
    untangle_rounds(q, y, options, st);
    min_det(q, y, st.inverted_after);
    if (st.inverted_after > st.inverted_before) {  // never kept: the fit's values stay
      y = start;
      st.inverted_after = st.inverted_before;
    }
    for (std::size_t i = 0; i < globals.size(); ++i) x[globals[i]] = y[i];
  }
  if (stats) *stats = st;
}

}  // namespace hexgap
