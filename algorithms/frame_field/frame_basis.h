// Frames as band-4 spherical harmonics (Huang et al. 2011; Ray et al. 2016):
// a frame {a1, a2, a3} is the function F(x) = sum_i (a_i . x)^4 on the unit
// sphere, and its 9 band-4 coefficients (an orthonormal real basis, built
// here from the nine harmonic quartic polynomials and normalised by an exact
// quadrature) represent it up to the 24 symmetries of the cube. Distances
// between coefficient vectors are rotation invariant, which makes smoothness
// a linear least-squares problem. All of this is floating point: it decides
// no topology (the stages that use the frames check their results exactly).
#pragma once
#include <array>

#include "kernel/vec3.h"

namespace hexgap {

using SH9 = std::array<double, 9>;
using Frame = std::array<Vec3, 3>;  // orthonormal axes

// The band-4 coefficients of a frame (its axes need not be normalised to 1
// exactly; they are used as given).
SH9 sh_of_frame(const Frame& f);

// The same coefficients in closed form: the band-4 part of (a . x)^4 is
// lambda * sum_k Y_k(a) Y_k(x) (the addition theorem), so a frame's are
// lambda * sum_i Y(a_i), three basis evaluations instead of a quadrature.
// With `jacobian`, also d/d omega of the coefficients of the frame rotated
// by the small rotation omega (a_i -> a_i + omega x a_i): (*jacobian)[c] is
// the derivative along axis c. The axes must be unit vectors.
SH9 sh_of_unit_frame(const Frame& f, std::array<SH9, 3>* jacobian = nullptr);

// The frames with one axis along the unit vector n: s0 + cos(4t) s1 + sin(4t) s2
// for the rotation t about n (Ray et al.'s boundary constraint).
struct NormalFrameFamily {
  SH9 s0{}, s1{}, s2{};
};
NormalFrameFamily frames_around(Vec3 n);

// The frame whose coefficients are closest to `f` in direction (the three
// maxima of the quartic on the sphere, found by a sampled search refined by
// gradient ascent). A zero vector gives the identity frame. With `hint` (a
// frame known to be close, e.g. a neighbour's), the search starts from its
// axes instead of sampling the sphere (much faster; the same maxima when the
// hint is within their basins).
Frame nearest_frame(const SH9& f, const Frame* hint = nullptr);

// The band-4 function with coefficients f at the unit vector x.
double evaluate_sh(const SH9& f, Vec3 x);
// The gradient in R^3 of that quartic polynomial at x (analytic).
Vec3 sh_function_gradient(const SH9& f, Vec3 x);

}  // namespace hexgap
