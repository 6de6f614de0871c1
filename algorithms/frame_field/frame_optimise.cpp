#include "algorithms/frame_field/frame_optimise.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "algorithms/solvers/lbfgs.h"
#include "kernel/progress.h"

namespace hexgap {
namespace {

// The rotation by angle |w| about w applied to v (Rodrigues).
Vec3 rotate(Vec3 v, Vec3 w) {
  const double t = norm(w);
  if (!(t > 0)) return v;
  const Vec3 k = (1 / t) * w;
  return std::cos(t) * v + std::sin(t) * cross(k, v) + ((1 - std::cos(t)) * dot(k, v)) * k;
}

// Back to an orthonormal right-handed frame after rounding drift.
Frame orthonormalised(Frame f) {
  f[0] = unit(f[0]);
  f[1] = unit(f[1] - dot(f[1], f[0]) * f[0]);
  f[2] = cross(f[0], f[1]);
  return f;
}

int dofs_of(FrameFreedom f) { return f == FrameFreedom::Free ? 3 : (f == FrameFreedom::AboutAxis ? 1 : 0); }

class Objective {
 public:
  Objective(const FrameOptimiseProblem& p, const std::vector<SH9>& fixed_sh) : p_(p), fixed_sh_(fixed_sh) {
    offset_.resize(p.freedom.size() + 1, 0);
    for (std::size_t v = 0; v < p.freedom.size(); ++v) offset_[v + 1] = offset_[v] + dofs_of(p.freedom[v]);
  }
  std::size_t size() const { return offset_.back(); }

  // The frames moved by the step x (per vertex, its dofs).
  std::vector<Frame> moved(const std::vector<Frame>& frames, const std::vector<double>& x, double alpha) const {
    std::vector<Frame> out(frames.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, frames.size(), 512),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t v = r.begin(); v != r.end(); ++v) out[v] = moved_one(frames, x, alpha, v);
                      });
    return out;
  }

  // Coefficients (and their Jacobians when `jac`) of every vertex.
  void coefficients(const std::vector<Frame>& frames, std::vector<SH9>& sh,
                    std::vector<std::array<SH9, 3>>* jac) const {
    const std::size_t nv = frames.size();
    sh.resize(nv);
    if (jac) jac->resize(nv);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 512), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t v = r.begin(); v != r.end(); ++v) {
        if (p_.freedom[v] == FrameFreedom::Fixed) {
          sh[v] = fixed_sh_[v];
          if (jac) (*jac)[v] = {};
        } else {
          sh[v] = sh_of_unit_frame(frames[v], jac ? &(*jac)[v] : nullptr);
        }
      }
    });
  }

  // The energy, summed in vertex order (each edge is half of both ends').
  double energy(const std::vector<SH9>& sh) const {
    std::vector<double> part(sh.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sh.size(), 512),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t v = r.begin(); v != r.end(); ++v) {
                          double e = 0;
                          for (Index u : p_.neighbours[v])
                            for (int k = 0; k < 9; ++k) e += 0.5 * (sh[v][k] - sh[u][k]) * (sh[v][k] - sh[u][k]);
                          part[v] = e;
                        }
                      });
    double e = 0;
    for (double x : part) e += x;
    return e;
  }

  std::vector<double> gradient(const std::vector<SH9>& sh, const std::vector<std::array<SH9, 3>>& jac) const {
    std::vector<double> g(size(), 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sh.size(), 512),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t v = r.begin(); v != r.end(); ++v) {
                          if (p_.freedom[v] == FrameFreedom::Fixed) continue;
                          SH9 d{};  // dE / d sh_v
                          for (Index u : p_.neighbours[v])
                            for (int k = 0; k < 9; ++k) d[k] += 2 * (sh[v][k] - sh[u][k]);
                          double c[3] = {0, 0, 0};
                          for (int a = 0; a < 3; ++a)
                            for (int k = 0; k < 9; ++k) c[a] += jac[v][a][k] * d[k];
                          const Vec3 w{c[0], c[1], c[2]};  // dE / d omega_v
                          if (p_.freedom[v] == FrameFreedom::Free) {
                            g[offset_[v]] = w.x;
                            g[offset_[v] + 1] = w.y;
                            g[offset_[v] + 2] = w.z;
                          } else {
                            g[offset_[v]] = dot(w, p_.axis[v]);
                          }
                        }
                      });
    return g;
  }

 private:
  Frame moved_one(const std::vector<Frame>& frames, const std::vector<double>& x, double alpha, std::size_t v) const {
    const FrameFreedom f = p_.freedom[v];
    if (f == FrameFreedom::Fixed) return frames[v];
    const std::size_t o = offset_[v];
    const Vec3 w = f == FrameFreedom::Free ? alpha * Vec3{x[o], x[o + 1], x[o + 2]} : (alpha * x[o]) * p_.axis[v];
    Frame out;
    for (int k = 0; k < 3; ++k) out[k] = rotate(frames[v][k], w);
    return f == FrameFreedom::AboutAxis ? with_axis_along(out, p_.axis[v]) : orthonormalised(out);
  }

  const FrameOptimiseProblem& p_;
  const std::vector<SH9>& fixed_sh_;
  std::vector<std::size_t> offset_;
};

}  // namespace

Frame with_axis_along(Frame f, Vec3 n) {
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (std::fabs(dot(f[j], n)) > std::fabs(dot(f[k], n))) k = j;
  f[k] = dot(f[k], n) >= 0 ? n : -1.0 * n;
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  f[a] = unit(f[a] - dot(f[a], f[k]) * f[k]);
  f[b] = cross(f[k], f[a]);
  return f;
}

// Keeps: the energy of the returned frames is at most that of the given ones
// (every accepted step passes the Armijo test).
FrameOptimiseStats optimise_frames(const FrameOptimiseProblem& problem, const std::vector<SH9>& fixed_sh,
                                   std::vector<Frame>& frames, int max_iterations, double relative_tolerance) {
  FrameOptimiseStats stats;
  const Objective objective(problem, fixed_sh);
  if (objective.size() == 0) {
    std::vector<SH9> sh;
    objective.coefficients(frames, sh, nullptr);
    stats.energy_before = stats.energy_after = objective.energy(sh);
    stats.converged = true;
    return stats;
  }
  const LbfgsEnergy<std::vector<Frame>> energy = [&](const std::vector<Frame>& f, std::vector<double>* gradient) {
    std::vector<SH9> sh;
    std::vector<std::array<SH9, 3>> jac;
    objective.coefficients(f, sh, gradient ? &jac : nullptr);
    if (gradient) *gradient = objective.gradient(sh, jac);
    return objective.energy(sh);
  };
  const LbfgsMove<std::vector<Frame>> move = [&](const std::vector<Frame>& f, const std::vector<double>& d,
                                                 double step) { return objective.moved(f, d, step); };
  ProgressTask progress("frame field (L-BFGS)", max_iterations);
  LbfgsOptions options;
  options.max_iterations = max_iterations;
  options.relative_tolerance = relative_tolerance;
  options.first_step = 0.1;  // radian, in all
  options.on_iteration = [&](int it) { progress.advance_to(it); };
  const LbfgsResult r = minimise_lbfgs(energy, move, frames, options);
  stats.iterations = r.iterations;
  stats.converged = r.converged;
  stats.energy_before = r.energy_before;
  stats.energy_after = r.energy_after;
  return stats;
}

}  // namespace hexgap
