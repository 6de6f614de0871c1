// --conforming with §6.1: the hexes recombined from the void's tets join the
// extracted ones, so that a second fill of the (smaller) void puts pyramids
// on their faces too and every face of the result matches.
//
// The recombined hexes are unions of void tets, so the void that remains is
// the first void minus them; it may still pinch (two recombined hexes on one
// edge with void tets around it), cross itself where a hex face is split on
// the other diagonal, or leave a flat sliver as the extraction's conflict
// rounds do (extract_hexes.h). Recombined hexes are removed until the new
// void boundary is a closed, oriented 2-manifold without crossings; the
// extracted hexes are never touched (their void was already valid, so
// dropping every recombined hex ends the rounds: rounds <= recombined + 1).
// Combinatorial and exact (analyse_surface_topology, intersecting_facet_pairs).
#pragma once
#include "algorithms/fill/tetgen_fill.h"

namespace hexgap {

struct AbsorbedHexes {
  HexExtraction hexes;      // the extracted hexes, then the recombined ones kept (hex_ref kRecombinedHexRef)
  std::size_t offered = 0;  // recombined hexes of the first fill
  std::size_t kept = 0;
  std::size_t rounds = 0, round_bound = 0;
};

// `v`: the void boundary of the first fill, `filled`: its result (with
// filled.recombined in v's ids), `quad_boundary`: the quad-dominant boundary.
AbsorbedHexes absorb_recombined(const PolySurface& quad_boundary, const HexExtraction& extracted, const VoidBoundary& v,
                                const FilledMesh& filled);

}  // namespace hexgap
