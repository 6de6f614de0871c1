// The outer layer of extracted hexes stretched towards the boundary they
// must stay inside. Where the map leaves a gap between the last whole cells
// and the boundary (inset patches, boundary regions no patch follows), the
// vertices of the hex union's boundary that are not anchored move outward
// along the union's normal, in `passes` small steps of at most `step` cells
// each, while the boundary is within `reach` cells along that normal and
// until they are `margin` cells from it (along the normal and to the nearest
// boundary point). The void left is thinner; the hexes hold that volume.
//
// After each step, every hex with a moved corner must still be what
// extraction promises (exact positivity, well_shaped, no contact with the
// boundary but those it had), and its corners' scaled Jacobians must stay
// above its floor:
//  - a hex at high_scaled_jacobian or more stays there, except that up to a
//    budget of them may fall to min_scaled_jacobian: as many as keep at
//    least keep_high_share of all the hexes at high_scaled_jacobian or more
//    (none when fewer were there to begin with). So the median hex stays at
//    or above high_scaled_jacobian whenever it was, and the share of such
//    hexes never falls below min(its own value, keep_high_share);
//  - a hex below high_scaled_jacobian may lose at most below_floor_slack
//    (never falling below 0.5).
// A min_scaled_jacobian above high_scaled_jacobian raises the band to it, so
// no hex may leave it (`--push 0.95` and above: the rule before the budget).
// The moves of a failing hex's corners are halved, at most three times,
// then undone, until every hex passes (each round lowers some move, so a
// step ends within 4 rounds per moved vertex plus one: a checked bound).
// The ray casts and distances that propose moves are floating point; the
// acceptance checks are exact but for the shape measures.
#pragma once
#include <array>
#include <vector>

#include "kernel/surface.h"

namespace hexgap {

struct PushOptions {
  int passes = 30;
  double step = 0.07;                  // cells: the largest move of one pass
  double margin = 0.1;                 // cells left between a moved vertex and the boundary
  double reach = 3;                    // cells: a vertex whose normal meets the boundary farther away stays
  double high_scaled_jacobian = 0.95;  // the band whose share the budget keeps
  double keep_high_share = 0.6;        // of all the hexes, kept at high_scaled_jacobian or more
  double min_scaled_jacobian = 0.7;    // the floor of a hex from that band while the budget lasts
  double below_floor_slack = 0.15;     // a hex below the band may lose this much (never below kMinHexScaledJacobian)
  double max_condition = 10;           // as HexExtractionOptions::max_condition
};

struct PushStats {
  std::size_t moved = 0;      // vertices moved in some pass (fully or in part)
  std::size_t undone = 0;     // moves undone (summed over the passes)
  std::size_t rounds = 0;     // check rounds, over all passes
  std::size_t left_band = 0;  // hexes that started at high_scaled_jacobian or more and end below it
  double volume_gained = 0;   // the hexes' volume after minus before (floating point)
};

// Moves points of `hexes` in place; `anchored[v]` true: v stays. `id_of` as
// touching_boundary takes it. Precondition: every hex passes extraction's
// checks before the call; it passes them after.
PushStats push_hexes_to_boundary(std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& hexes,
                                 const std::vector<char>& anchored, const PolySurface& boundary,
                                 const std::vector<Index>& id_of, const PushOptions& options = {});

}  // namespace hexgap
