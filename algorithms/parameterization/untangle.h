// Foldover-free refinement of a volume map (after Garanzha, Kaporin,
// Kudryavtseva, Protais, Ray and Sokolov 2021, "Foldover-free maps in 50
// lines of code"): the map's Jacobians are pushed towards orientation by
// minimising, over the free unknowns, the sum over tets of
//   vol * [ |K|^2 / chi(det K)^(2/3) + (det^2 K + 1) / chi(det K) ]
//       + vol * align * |K - A|^2,       K = h J,
// where J is the tet's Jacobian of (u,v,w), A its target frame (rows), h the
// hex edge, and chi(D) = (D + sqrt(eps^2 + D^2)) / 2 a regularised
// determinant whose eps falls as the inverted tets go (the paper's rule), so
// that the energy becomes a barrier once every tet is positive. The second
// term keeps the map on its frames.
//
// Floating point, a construction: the unknowns' relations (glued seams,
// boundary patches at fixed integers) hold by the form of the problem, and
// every consumer of the map checks orientation exactly (corner_values).
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <vector>

#include "algorithms/frame_field/frame_basis.h"
#include "kernel/vec3.h"

namespace hexgap {

// The value of one coordinate at one tet corner: sign * x[var] + constant,
// or the constant alone when var is kNone.
struct MapTerm {
  Index var = kNone;
  float sign = 1;
  double constant = 0;
};
using TetMapTerms = std::array<std::array<MapTerm, 3>, 4>;  // per corner, per coordinate

// The arrays are the caller's (not copied), one entry per tet; a tet's terms
// are asked for when needed (a few passes over every tet, then once per tet
// of the region), so that no copy of them for the whole mesh is held.
struct MapUntangleProblem {
  double hex_edge = 1;
  const std::vector<std::array<Vec3, 4>>* gradients = nullptr;  // of the tet's barycentric coordinates
  const std::vector<double>* volumes = nullptr;                 // 0 leaves the tet out
  const std::vector<Frame>* targets = nullptr;                  // the axes the map's gradients should follow
  std::function<TetMapTerms(Index)> terms;                      // of tet t, always the same
  std::size_t tets() const { return volumes->size(); }
};

// Measured on the shared models (docs/decisions/007-integer-grid-map.md):
// three rings, 15 rounds of 20 steps and sigma at least 0.5 left as many
// tets inverted as 60 rounds of 30 steps, in a fifth of the time; an
// alignment weight of 0.1 let fandisk's coarse global-frame map (6% of the
// diagonal) drift off its frame, 66.4% -> 21.5% of the volume in hexes,
// where 1 gives 68.4%.
struct MapUntangleOptions {
  int max_rounds = 15;            // eps updates
  int iterations_per_round = 20;  // L-BFGS steps per round
  double align_weight = 1;        // of |K - A|^2 against the shape and volume terms
  double initial_eps = 1;
  double min_sigma = 0.5;  // floor of the rule's sigma (the paper's 0.1 shrank eps too slowly here)
  int region_rings = 3;
  std::size_t lbfgs_memory = 10;
};

struct MapUntangleStats {
  // Tets with det J <= 0 (floating point, for the report), apart from those flat by relations.
  std::size_t inverted_before = 0, inverted_after = 0;
  int rounds = 0, iterations = 0;
  std::size_t region_tets = 0;  // tets of the local problem around the inverted ones
};

// The energy above over every tet of the problem at x, for one eps; fills
// `gradient` (by unknown) when it is not null.
double untangle_energy(const MapUntangleProblem& problem, const std::vector<double>& x, double eps, double align_weight,
                       std::vector<double>* gradient = nullptr);

// x: the free unknowns, improved in place; never left with more inverted
// tets (floating-point determinants) than given. Only the tets within
// options.region_rings of the inverted ones, and the unknowns they use, take
// part; a map with no inverted tet is returned unchanged.
void untangle_map(const MapUntangleProblem& problem, std::vector<double>& x, const MapUntangleOptions& options,
                  MapUntangleStats* stats = nullptr);

}  // namespace hexgap
