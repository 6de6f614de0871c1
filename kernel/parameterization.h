// A volume parameterization as the paper's §3 input: (u,v,w) per tet corner
// and a validity flag per tet facet (facet k is opposite corner k). Values may
// be anything a solver produced, NaN and infinities included: the stages that
// consume it treat a non-finite tet as invalid, they never assume finiteness.
#pragma once
#include <array>
#include <vector>

namespace hexgap {

using UVW = std::array<double, 3>;

struct Parameterization {
  std::vector<std::array<UVW, 4>> corners;                // per tet, per corner
  std::vector<std::array<unsigned char, 4>> facet_valid;  // per tet, per facet: 1 valid
  std::size_t size() const { return corners.size(); }
};

}  // namespace hexgap
