// The byte-driven damage the map fuzz targets do to one frame: a rotation by
// an arbitrary angle about one of its axes, two axes swapped, one flipped,
// scaled, zeroed or NaN. `next()` gives the fuzzer's next byte (0 past the end).
#pragma once
#include <cmath>
#include <limits>
#include <utility>

#include "algorithms/frame_field/frame_basis.h"

namespace hexgap::fuzz {

template <class NextByte>
void damage_frame(Frame& f, NextByte& next) {
  const int axis = static_cast<int>(next() % 3);
  switch (next() % 6) {
    case 0: {  // a rotation about a random axis
      const double angle = (static_cast<int>(next()) - 128) / 128.0 * M_PI;
      const Vec3 about = f[next() % 3];
      const double c = std::cos(angle), s = std::sin(angle);
      for (Vec3& a : f) a = c * a + s * cross(about, a) + (1 - c) * dot(about, a) * about;
      break;
    }
    case 1:
      std::swap(f[axis], f[(axis + 1) % 3]);
      break;
    case 2:
      f[axis] = -1.0 * f[axis];
      break;
    case 3:
      f[axis] = (1 + next() / 16.0) * f[axis];
      break;
    case 4:
      f[axis] = Vec3{0, 0, 0};
      break;
    default:
      f[axis] = Vec3{std::numeric_limits<double>::quiet_NaN(), 0, 0};
      break;
  }
}

}  // namespace hexgap::fuzz
