// Where one inner vertex of a tet region does best: the place that
// maximises the worst rating of its star (its smallest dihedral angle), the
// rest of the star fixed.
//
// Floating point throughout, deliberately: a place found here is only
// proposed; the tet store (robust/tet_store.h) decides exactly whether every
// tet of the star stays strictly positive there.
#pragma once
#include <cstddef>
#include <vector>

#include "kernel/quality.h"  // before the tet store: its CellType::Tet would shadow hexgap::Tet
#include "robust/tet_store.h"

namespace hexgap {

constexpr double kInvertedRating = -1;  // the rating of a tet that floating point finds not positive

// A tet's smallest dihedral angle in degrees, or kInvertedRating.
double tet_rating(Vec3 a, Vec3 b, Vec3 c, Vec3 d);
double tet_rating(const std::vector<Vec3>& points, const Tet& t);

// The worst rating of the tets `star` of `store` (those using v) with v at x.
double star_rating(const TetStore& store, Index v, const std::vector<TetId>& star, Vec3 x);

// The same, or a rating of one tet that is at most `floor`, as soon as one is
// (for a caller that only asks whether x beats `floor`). The star is rated
// from its position `first` on, and `first` becomes the tet that stopped it.
double star_rating_above(const TetStore& store, Index v, const std::vector<TetId>& star, Vec3 x, double floor,
                         std::size_t& first);

// A pattern search (the six axis steps, halved when none helps; at most
// `rounds` rounds) from the best of v's place, its neighbours' centroid and
// `samples` random places in the box of its star, so that the search does
// not start on a ridge where two tets trade off. The samples are seeded by v
// alone: the same places on every run. Returns the place, its rating in `best`.
Vec3 best_star_position(const TetStore& store, Index v, const std::vector<TetId>& star, int samples, int rounds,
                        double& best);

// Places for several vertices at once (an inner vertex and its inner
// neighbours, whose stars overlap): a pattern search over all their
// coordinates (each vertex's six axis steps in turn, halved when none helps;
// at most `rounds` rounds) from where they are, lowering the shortfall of
// `tets` (the union of their stars) below `target`, the sum of
// max(0, target - rating), ties broken by the higher worst rating. Returns
// the places, in the order of `vertices`.
std::vector<Vec3> best_joint_positions(const TetStore& store, const std::vector<Index>& vertices,
                                       const std::vector<TetId>& tets, double target, int rounds);

}  // namespace hexgap
