#include "algorithms/hexes/shape_repair.h"

#include <algorithm>
#include <cmath>

#include "algorithms/hexes/hex_shape.h"
#include "kernel/cells.h"

namespace hexgap {
namespace {

constexpr double kFractions[] = {3.0, 2.0, 1.0, 0.5, 0.25};
constexpr double kMinGain = 1e-3;             // of the worst quality: a smaller gain is no progress
constexpr double kHighScaledJacobian = 0.95;  // a good hex this good or better stays so
constexpr double kMaxLoss = 0.05;             // of a good hex's scaled Jacobian below that, per move

std::array<Index, 8> mirrored(const std::array<Index, 8>& h) {
  return {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
}

// A candidate as the shape filter sees it: good when positive and well
// shaped in either order; its quality (floating, for comparisons only) the
// better order's smallest corner scaled Jacobian, capped by the condition
// bound's margin.
struct Verdict {
  bool good = false;
  double quality = -HUGE_VAL;
  double scaled_jacobian = -HUGE_VAL;  // of the positive order, when one is
};

Verdict judge(const std::vector<Vec3>& P, const std::array<Index, 8>& h, double max_condition) {
  Verdict v;
  for (const auto& order : {h, mirrored(h)}) {
    const double sj = min_corner_scaled_jacobian(P, order);
    if (std::isnan(sj)) return v;
    v.quality = std::max(v.quality, sj);
    if (!(sj > 0)) continue;  // inverted at a corner in this order: the other one may be positive
    const double cond = worst_shape(P, order);
    if (std::isnan(cond)) return v;
    v.quality = std::min(sj, std::isfinite(cond) ? max_condition / cond - 1 + kMinHexScaledJacobian : -1.0);
    v.scaled_jacobian = sj;
    v.good = sj >= kMinHexScaledJacobian && cond <= max_condition && positive_hex(P, order);
    return v;
  }
  return v;
}

class Repair {
 public:
  Repair(std::vector<Vec3>& P, const std::vector<std::array<Index, 8>>& cand, const std::vector<char>& anchored,
         double max_condition)
      : P_(P), cand_(cand), anchored_(anchored), max_condition_(max_condition), star_(P.size()), nbrs_(P.size()) {
    const CellTopology& topo = topology(CellType::Hex);
    for (std::size_t c = 0; c < cand.size(); ++c)
      for (int k = 0; k < 8; ++k) {
        star_[cand[c][k]].push_back(static_cast<Index>(c));
        for (int e = 1; e < 4; ++e) nbrs_[cand[c][k]].push_back(cand[c][topo.corner_tets[k][e]]);
      }
    for (auto& n : nbrs_) {
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
    }
    good_.resize(cand.size());
    for (std::size_t c = 0; c < cand.size(); ++c) good_[c] = judge(P, cand[c], max_condition).good;
  }

  std::size_t failing() const { return std::count(good_.begin(), good_.end(), 0); }

  // One pass over the free corners of the failing candidates.
  std::size_t pass() {
    std::vector<Index> verts;
    for (std::size_t c = 0; c < cand_.size(); ++c)
      if (!good_[c])
        for (Index v : cand_[c])
          if (!anchored_[v]) verts.push_back(v);
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    std::size_t kept = 0;
    for (Index v : verts) kept += try_vertex(v);
    return kept;
  }

 private:
  bool try_vertex(Index v) {
    if (nbrs_[v].empty()) return false;
    Vec3 mean{0, 0, 0};
    for (Index n : nbrs_[v]) mean = mean + P_[n];
    mean = (1.0 / static_cast<double>(nbrs_[v].size())) * mean;
    const Vec3 old = P_[v];
    const std::vector<Verdict> before = around(v);
    std::vector<Verdict> best = before;
    Vec3 best_at = old;
    for (double f : kFractions) {
      P_[v] = old + f * (mean - old);
      std::vector<Verdict> after = around(v);
      if (keeps_the_good(before, after) && better(best, after)) {
        best = std::move(after);
        best_at = P_[v];
      }
    }
    P_[v] = best_at;
    if (best_at.x == old.x && best_at.y == old.y && best_at.z == old.z) return false;
    for (std::size_t i = 0; i < star_[v].size(); ++i) good_[star_[v][i]] = best[i].good;
    return true;
  }

  std::vector<Verdict> around(Index v) const {
    std::vector<Verdict> out;
    for (Index c : star_[v]) out.push_back(judge(P_, cand_[c], max_condition_));
    return out;
  }

  // Every candidate that was good stays good; one at kHighScaledJacobian or
  // more stays there, one below loses at most kMaxLoss (the push's rule in
  // short, push_to_boundary.h: the median hex keeps its quality).
  static bool keeps_the_good(const std::vector<Verdict>& before, const std::vector<Verdict>& after) {
    for (std::size_t i = 0; i < before.size(); ++i) {
      if (!before[i].good) continue;
      if (!after[i].good) return false;
      const double floor =
          before[i].scaled_jacobian >= kHighScaledJacobian ? kHighScaledJacobian : before[i].scaled_jacobian - kMaxLoss;
      if (!(after[i].scaled_jacobian >= floor)) return false;
    }
    return true;
  }

  static bool better(const std::vector<Verdict>& before, const std::vector<Verdict>& after) {
    std::size_t good_before = 0, good_after = 0;
    double worst_before = HUGE_VAL, worst_after = HUGE_VAL;
    for (std::size_t i = 0; i < before.size(); ++i) {
      if (before[i].good && !after[i].good) return false;
      good_before += before[i].good;
      good_after += after[i].good;
      worst_before = std::min(worst_before, before[i].quality);
      worst_after = std::min(worst_after, after[i].quality);
    }
    return good_after > good_before || (good_after == good_before && worst_after > worst_before + kMinGain);
  }

  std::vector<Vec3>& P_;
  const std::vector<std::array<Index, 8>>& cand_;
  const std::vector<char>& anchored_;
  double max_condition_;
  std::vector<std::vector<Index>> star_, nbrs_;
  std::vector<char> good_;
};

}  // namespace

ShapeRepairStats repair_hex_shapes(std::vector<Vec3>& points, const std::vector<std::array<Index, 8>>& candidates,
                                   const std::vector<char>& anchored, double max_condition, int passes) {
  ShapeRepairStats st;
  Repair r(points, candidates, anchored, max_condition);
  st.failing = r.failing();
  for (int p = 0; p < passes && st.failing > 0; ++p) {
    const std::size_t kept = r.pass();
    st.moves += kept;
    if (kept == 0) break;
  }
  st.mended = st.failing - r.failing();
  return st;
}

}  // namespace hexgap
