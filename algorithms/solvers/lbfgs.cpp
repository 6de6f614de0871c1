#include "algorithms/solvers/lbfgs.h"

namespace hexgap {
namespace lbfgs_detail {

std::vector<double> direction(const std::deque<Pair>& memory, const std::vector<double>& g, double first_step) {
  std::vector<double> d(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) d[i] = -g[i];
  std::vector<double> alpha(memory.size());
  for (std::size_t m = memory.size(); m-- > 0;) {
    alpha[m] = memory[m].rho * dot(memory[m].s, d);
    for (std::size_t i = 0; i < d.size(); ++i) d[i] -= alpha[m] * memory[m].y[i];
  }
  double gamma;
  if (!memory.empty()) {
    gamma = dot(memory.back().s, memory.back().y) / dot(memory.back().y, memory.back().y);
  } else {
    const double gn = std::sqrt(dot(g, g));
    gamma = gn > 0 ? first_step / gn : 0;
  }
  for (double& v : d) v *= gamma;
  for (std::size_t m = 0; m < memory.size(); ++m) {
    const double beta = memory[m].rho * dot(memory[m].y, d);
    for (std::size_t i = 0; i < d.size(); ++i) d[i] += (alpha[m] - beta) * memory[m].s[i];
  }
  return d;
}

}  // namespace lbfgs_detail

LbfgsResult minimise_lbfgs(const LbfgsEnergy<std::vector<double>>& f, std::vector<double>& x,
                           const LbfgsOptions& options) {
  const LbfgsMove<std::vector<double>> move = [](const std::vector<double>& from, const std::vector<double>& d,
                                                 double step) {
    std::vector<double> to(from.size());
    for (std::size_t i = 0; i < from.size(); ++i) to[i] = from[i] + step * d[i];
    return to;
  };
  return minimise_lbfgs(f, move, x, options);
}

}  // namespace hexgap
