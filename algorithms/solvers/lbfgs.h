// Limited-memory BFGS: the two-loop recursion over the last `memory` pairs,
// Armijo backtracking from the unit step, a restart from the scaled gradient
// when the direction does not descend. The state is a vector of doubles, or
// any state with its own move (frames turned by small rotations: a step is
// then taken in the tangent space at the current state). A construction:
// what it returns decides nothing exactly.
#pragma once
#include <cmath>
#include <cstddef>
#include <deque>
#include <functional>
#include <vector>

namespace hexgap {

struct LbfgsOptions {
  int max_iterations = 100;
  std::size_t memory = 10;
  // Converged after `calm_iterations` accepted steps in a row that each
  // lower the energy by less than relative_tolerance times it.
  double relative_tolerance = 1e-6;
  int calm_iterations = 5;
  // The length of the first step (and of every restart), along the gradient.
  double first_step = 1;
  std::function<void(int iteration)> on_iteration;  // called before each iteration, when set
};

struct LbfgsResult {
  int iterations = 0;  // accepted steps
  bool converged = false;
  double energy_before = 0, energy_after = 0;
};

// Returns the energy at x; fills `gradient` (resized by the callee) when it
// is not null. An infinite or NaN energy is a rejected point: the line
// search backs off from it.
template <class State>
using LbfgsEnergy = std::function<double(const State& x, std::vector<double>* gradient)>;
// The state x moved by step * d.
template <class State>
using LbfgsMove = std::function<State(const State& x, const std::vector<double>& d, double step)>;

namespace lbfgs_detail {

inline double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

struct Pair {
  std::vector<double> s, y;
  double rho;
};

// d = -H g by the two-loop recursion; the first step is `first_step` long.
std::vector<double> direction(const std::deque<Pair>& memory, const std::vector<double>& g, double first_step);

}  // namespace lbfgs_detail

// Keeps: the energy at the returned x is at most the energy at the given x
// (every accepted step passes the Armijo test).
template <class State>
LbfgsResult minimise_lbfgs(const LbfgsEnergy<State>& f, const LbfgsMove<State>& move, State& x,
                           const LbfgsOptions& options = {}) {
  using lbfgs_detail::dot;
  LbfgsResult result;
  std::vector<double> g, g_new;
  double energy = f(x, &g);
  result.energy_before = result.energy_after = energy;
  if (g.empty() || !std::isfinite(energy)) {
    result.converged = g.empty();
    return result;
  }
  std::deque<lbfgs_detail::Pair> memory;
  int calm = 0;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (options.on_iteration) options.on_iteration(it);
    std::vector<double> d = lbfgs_detail::direction(memory, g, options.first_step);
    double slope = dot(g, d);
    if (!(slope < 0)) {  // not a descent direction: restart from the gradient
      memory.clear();
      d = lbfgs_detail::direction(memory, g, options.first_step);
      slope = dot(g, d);
      if (!(slope < 0)) break;
    }
    // The gradient comes with every trial: most first steps are accepted,
    // and it is then not computed a second time.
    double step = 1, trial_energy = energy;
    State trial;
    bool accepted = false;
    for (int back = 0; back < 30 && !accepted; ++back, step *= 0.5) {
      trial = move(x, d, step);
      trial_energy = f(trial, &g_new);
      accepted = trial_energy <= energy + 1e-4 * step * slope;
    }
    if (!accepted) {
      if (memory.empty()) break;
      memory.clear();  // try once more from the gradient alone
      continue;
    }
    step *= 2;  // undo the loop's last halving
    ++result.iterations;
    x = std::move(trial);
    lbfgs_detail::Pair pair{std::vector<double>(d.size()), std::vector<double>(d.size()), 0};
    for (std::size_t i = 0; i < d.size(); ++i) {
      pair.s[i] = step * d[i];
      pair.y[i] = g_new[i] - g[i];
    }
    const double sy = dot(pair.s, pair.y);
    if (sy > 1e-12 * std::sqrt(dot(pair.s, pair.s) * dot(pair.y, pair.y))) {
      pair.rho = 1 / sy;
      memory.push_back(std::move(pair));
      if (memory.size() > options.memory) memory.pop_front();
    }
    g.swap(g_new);
    const double decrease = energy - trial_energy;
    energy = trial_energy;
    calm = decrease < options.relative_tolerance * std::fabs(energy) ? calm + 1 : 0;
    if (calm >= options.calm_iterations) {
      result.converged = true;
      break;
    }
  }
  result.energy_after = energy;
  return result;
}

// A vector of doubles, moved by x + step * d.
LbfgsResult minimise_lbfgs(const LbfgsEnergy<std::vector<double>>& f, std::vector<double>& x,
                           const LbfgsOptions& options = {});

}  // namespace hexgap
