#include "algorithms/frame_field/frame_basis.h"

#include <cmath>
#include <vector>

namespace hexgap {
namespace {

// The nine harmonic quartic polynomials (unnormalised real spherical
// harmonics of degree 4, m = -4..4), at a point.
std::array<double, 9> harmonic_quartics(Vec3 p) {
  const double x = p.x, y = p.y, z = p.z, r2 = x * x + y * y + z * z, z2 = z * z;
  return {x * y * (x * x - y * y),
          y * z * (3 * x * x - y * y),
          x * y * (7 * z2 - r2),
          y * z * (7 * z2 - 3 * r2),
          35 * z2 * z2 - 30 * z2 * r2 + 3 * r2 * r2,
          x * z * (7 * z2 - 3 * r2),
          (x * x - y * y) * (7 * z2 - r2),
          x * z * (x * x - 3 * y * y),
          x * x * x * x - 6 * x * x * y * y + y * y * y * y};
}

// Their gradients, term by term (exact derivatives of the polynomials above).
std::array<Vec3, 9> harmonic_quartic_gradients(Vec3 p) {
  const double x = p.x, y = p.y, z = p.z, x2 = x * x, y2 = y * y, z2 = z * z, r2 = x2 + y2 + z2;
  return {Vec3{3 * x2 * y - y2 * y, x2 * x - 3 * x * y2, 0},
          Vec3{6 * x * y * z, 3 * x2 * z - 3 * y2 * z, 3 * x2 * y - y2 * y},
          Vec3{6 * y * z2 - 3 * x2 * y - y2 * y, 6 * x * z2 - x2 * x - 3 * x * y2, 12 * x * y * z},
          Vec3{-6 * x * y * z, 4 * z2 * z - 3 * x2 * z - 9 * y2 * z, 12 * y * z2 - 3 * x2 * y - 3 * y2 * y},
          Vec3{-60 * x * z2 + 12 * x * r2, -60 * y * z2 + 12 * y * r2, 80 * z2 * z - 48 * z * r2},
          Vec3{4 * z2 * z - 9 * x2 * z - 3 * y2 * z, -6 * x * y * z, 12 * x * z2 - 3 * x2 * x - 3 * x * y2},
          Vec3{12 * x * z2 - 4 * x2 * x, -12 * y * z2 + 4 * y2 * y, 12 * z * (x2 - y2)},
          Vec3{3 * x2 * z - 3 * y2 * z, -6 * x * y * z, x2 * x - 3 * x * y2},
          Vec3{4 * x2 * x - 12 * x * y2, -12 * x2 * y + 4 * y2 * y, 0}};
}

// A product quadrature on the sphere: Gauss-Legendre in z (10 nodes, exact to
// degree 19) times 20 equally spaced longitudes (exact for trigonometric
// degree < 20): exact for every product of two quartics.
struct Quadrature {
  std::vector<Vec3> x;
  std::vector<double> w;
  std::array<double, 9> norm{};  // 1 / L2 norm of each harmonic quartic
  Quadrature() {
    const int nz = 10, nphi = 20;
    std::vector<double> nodes, weights;
    for (int i = 1; i <= nz; ++i) {  // Newton on the Legendre polynomial P_nz
      double t = std::cos(M_PI * (i - 0.25) / (nz + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = t;
        for (int k = 2; k <= nz; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = nz * (t * p1 - p0) / (t * t - 1);
        const double step = p1 / dp;
        t -= step;
        if (std::fabs(step) < 1e-15) break;
      }
      nodes.push_back(t);
      weights.push_back(2 / ((1 - t * t) * dp * dp));
    }
    for (int i = 0; i < nz; ++i)
      for (int j = 0; j < nphi; ++j) {
        const double phi = 2 * M_PI * j / nphi, s = std::sqrt(1 - nodes[i] * nodes[i]);
        x.push_back({s * std::cos(phi), s * std::sin(phi), nodes[i]});
        w.push_back(weights[i] * 2 * M_PI / nphi);
      }
    std::array<double, 9> n2{};
    for (std::size_t q = 0; q < x.size(); ++q) {
      const auto h = harmonic_quartics(x[q]);
      for (int k = 0; k < 9; ++k) n2[k] += w[q] * h[k] * h[k];
    }
    for (int k = 0; k < 9; ++k) norm[k] = 1 / std::sqrt(n2[k]);
  }
};

const Quadrature& quadrature() {
  static const Quadrature q;
  return q;
}

std::array<double, 9> basis(Vec3 p) {
  auto h = harmonic_quartics(p);
  const auto& q = quadrature();
  for (int k = 0; k < 9; ++k) h[k] *= q.norm[k];
  return h;
}

double frame_function(const Frame& f, Vec3 x) {
  double s = 0;
  for (const Vec3& a : f) {
    const double d = dot(a, x);
    s += d * d * d * d;
  }
  return s;
}

Vec3 normalized(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? (1 / n) * v : Vec3{1, 0, 0};
}

// Gradient of the band-4 function (as a quartic polynomial) at x.
Vec3 sh_gradient(const SH9& f, Vec3 x) {
  const auto g = harmonic_quartic_gradients(x);
  const auto& q = quadrature();
  Vec3 out{0, 0, 0};
  for (int k = 0; k < 9; ++k) out = out + (f[k] * q.norm[k]) * g[k];
  return out;
}

// Local maximum of the function on the unit sphere from `x` (projected gradient ascent).
Vec3 ascend(const SH9& f, Vec3 x, Vec3 keep_orthogonal_to = {0, 0, 0}) {
  double step = 0.2;
  double value = evaluate_sh(f, x);
  // The tangent gradient is recomputed only when x moved (a refused step
  // leaves it as it was).
  auto tangent_gradient = [&](Vec3 at) {
    Vec3 g = sh_gradient(f, at);
    g = g - dot(g, at) * at;
    return g - dot(g, keep_orthogonal_to) * keep_orthogonal_to;
  };
  Vec3 g = tangent_gradient(x);
  for (int it = 0; it < 60 && step > 1e-9; ++it) {
    const double gn = norm(g);
    if (!(gn > 1e-14)) break;
    Vec3 y = x + (step / gn) * g;
    y = normalized(y - dot(y, keep_orthogonal_to) * keep_orthogonal_to);
    const double vy = evaluate_sh(f, y);
    if (vy > value) {
      x = y;
      value = vy;
      step *= 1.2;
      g = tangent_gradient(x);
    } else {
      step *= 0.5;
    }
  }
  return x;
}

const std::vector<Vec3>& search_directions() {
  static const std::vector<Vec3> dirs = [] {
    std::vector<Vec3> d;
    const int n = 200;  // a Fibonacci sphere; antipodes are equivalent
    for (int i = 0; i < n; ++i) {
      const double z = 1 - (2.0 * i + 1) / n, r = std::sqrt(1 - z * z), phi = i * M_PI * (3 - std::sqrt(5.0));
      if (z >= 0) d.push_back({r * std::cos(phi), r * std::sin(phi), z});
    }
    return d;
  }();
  return dirs;
}

}  // namespace

Vec3 sh_function_gradient(const SH9& f, Vec3 x) { return sh_gradient(f, x); }

double evaluate_sh(const SH9& f, Vec3 x) {
  const auto b = basis(x);
  double s = 0;
  for (int k = 0; k < 9; ++k) s += f[k] * b[k];
  return s;
}

SH9 sh_of_frame(const Frame& f) {
  const auto& q = quadrature();
  SH9 out{};
  for (std::size_t i = 0; i < q.x.size(); ++i) {
    const double F = q.w[i] * frame_function(f, q.x[i]);
    const auto b = basis(q.x[i]);
    for (int k = 0; k < 9; ++k) out[k] += F * b[k];
  }
  return out;
}

namespace {
// lambda of sh_of_unit_frame, fitted once against the quadrature (any unit
// axis gives it: the ratio of the coefficient vectors).
double addition_constant() {
  static const double lambda = [] {
    const Frame id{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    const SH9 exact = sh_of_frame(id);
    SH9 sum{};
    for (const Vec3& a : id) {
      const auto b = basis(a);
      for (int k = 0; k < 9; ++k) sum[k] += b[k];
    }
    double num = 0, den = 0;
    for (int k = 0; k < 9; ++k) {
      num += exact[k] * sum[k];
      den += sum[k] * sum[k];
    }
    return num / den;
  }();
  return lambda;
}
}  // namespace

SH9 sh_of_unit_frame(const Frame& f, std::array<SH9, 3>* jacobian) {
  const double lambda = addition_constant();
  const auto& q = quadrature();
  SH9 out{};
  if (jacobian) *jacobian = {};
  for (const Vec3& a : f) {
    const auto b = basis(a);
    for (int k = 0; k < 9; ++k) out[k] += lambda * b[k];
    if (!jacobian) continue;
    // d Y_k(a) = grad Y_k(a) . (omega x a) = omega . (a x grad Y_k(a)).
    const auto g = harmonic_quartic_gradients(a);
    for (int k = 0; k < 9; ++k) {
      const Vec3 d = (lambda * q.norm[k]) * cross(a, g[k]);
      (*jacobian)[0][k] += d.x;
      (*jacobian)[1][k] += d.y;
      (*jacobian)[2][k] += d.z;
    }
  }
  return out;
}

NormalFrameFamily frames_around(Vec3 n) {
  n = normalized(n);
  const Vec3 helper = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 a = normalized(cross(n, helper)), b = cross(n, a);
  auto at = [&](double t) {
    const Vec3 t1 = std::cos(t) * a + std::sin(t) * b, t2 = -std::sin(t) * a + std::cos(t) * b;
    return sh_of_frame({n, t1, t2});
  };
  const SH9 f0 = at(0), f45 = at(M_PI / 4), f22 = at(M_PI / 8);
  NormalFrameFamily out;
  for (int k = 0; k < 9; ++k) {
    out.s0[k] = 0.5 * (f0[k] + f45[k]);  // cos(4t) = 1 at 0, -1 at pi/4
    out.s1[k] = 0.5 * (f0[k] - f45[k]);
    out.s2[k] = f22[k] - out.s0[k];  // sin(4t) = 1 at pi/8
  }
  return out;
}

Frame nearest_frame(const SH9& f, const Frame* hint) {
  double n2 = 0;
  for (double c : f) n2 += c * c;
  if (!(n2 > 1e-24) || !std::isfinite(n2)) return {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  // The direction of highest value among those considered.
  struct Best {
    const SH9& f;
    Vec3 direction{0, 0, 1};
    double value = -HUGE_VAL;
    void consider(Vec3 d) {
      const double v = evaluate_sh(f, d);
      if (v > value) {
        value = v;
        direction = d;
      }
    }
  };
  // First axis: the best sampled direction (or the best axis of the hint),
  // refined by ascent.
  Best first{f};
  if (hint) {
    for (const Vec3& a : *hint) first.consider(normalized(a));
  } else {
    for (const Vec3& d : search_directions()) first.consider(d);
  }
  const Vec3 a1 = ascend(f, first.direction);
  // Second axis: the best direction orthogonal to the first.
  Best second{f};
  if (hint) {
    for (const Vec3& a : *hint) {
      const Vec3 d = a - dot(a, a1) * a1;
      if (norm(d) > 1e-6) second.consider(normalized(d));
    }
  }
  if (second.value == -HUGE_VAL) {
    const Vec3 helper = std::fabs(a1.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 p = normalized(cross(a1, helper)), q = cross(a1, p);
    for (int i = 0; i < 45; ++i) {  // 0..90 degrees suffices by symmetry
      const double t = M_PI / 2 * i / 45;
      second.consider(std::cos(t) * p + std::sin(t) * q);
    }
  }
  const Vec3 a2 = normalized(ascend(f, second.direction, a1));
  return {a1, a2, normalized(cross(a1, a2))};
}

}  // namespace hexgap
