#include "algorithms/pipeline/auto_parameterization.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "algorithms/pipeline/hex_dominant.h"
#include "algorithms/pipeline/output_measures.h"
#include "algorithms/pipeline/parameterization_sources.h"
#include "kernel/progress.h"

namespace hexgap {
namespace {

struct Candidate {
  MeshOptions::ParamSource source;
  double patch_angle, patch_inset;  // as in MeshOptions (0, -1: the map's defaults)
  const char* name;
};

// The frame field's map and the global frame, with the patches as set (the
// maps' defaults otherwise). Not the axis-aligned map: the global frame is
// the same grid turned to the boundary, with patches, and the axes never won
// (docs/decisions/010-global-frame-and-auto.md). Not the global frame with
// inset patches either: on the 27 shared models it never came within 7
// points of the better of these two (decision 030).
std::vector<Candidate> auto_candidates(const MeshOptions& options) {
  const double angle = options.patch_angle_degrees, inset = options.patch_inset;
  using Source = MeshOptions::ParamSource;
  return {{Source::FrameField, angle, inset, "frame-field"}, {Source::Global, angle, inset, "global-frame"}};
}

// One candidate from `start` (the baseline run): its own run, clocked.
MeshRun run_candidate(const MeshRun& start, const TetMesh& tets, const MeshOptions& options, const Candidate& c,
                      const ProgressFn& progress) {
  MeshOptions o = options;
  o.param_source = c.source;
  o.patch_angle_degrees = c.patch_angle;
  o.patch_inset = c.patch_inset;
  MeshRun current = start;
  const ProgressLabel label(c.name);
  StageClock clock(current, progress);
  clock.start();
  current.parameterization = computed_parameterization(current, tets, o, clock);
  hex_dominant(current, tets, current.parameterization, o, clock);
  return current;
}

// Side by side below options.side_by_side_tet_limit: each candidate peaks in
// its map, and side by side the peaks add up. Measured at 200k tets
// (decision 025): fandisk (211k) 24.0 s and 627 MiB side by side, 31.9 s and
// 434 MiB one after the other; the rocker arm (210k) 33.7 s / 639 MiB against
// 42.6 s / 429 MiB; the bunny (161k) 19.2 s / 500 MiB against 24.7 s /
// 370 MiB. Below it the time matters more (the shared models at the default
// size take 3-16 s).
bool side_by_side(const MeshOptions& options, const TetMesh& tets) {
  return options.parallel_candidates && tets.tets.size() < options.side_by_side_tet_limit;
}

// The candidates, two at a time when the machine has two cores: they are
// independent (each from its own copy of `start`),
// so the runs, and the choice made from them in order, are the same as one
// after another. The progress calls are serialised.
std::vector<MeshRun> run_candidates(const MeshRun& start, const TetMesh& tets, const MeshOptions& options,
                                    const std::vector<Candidate>& candidates, const ProgressFn& progress) {
  const std::size_t count = candidates.size();
  std::vector<MeshRun> runs(count);
  std::mutex progress_mutex;
  ProgressFn serialised;
  if (progress)
    serialised = [&](const StageRecord& r) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      progress(r);
    };
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> failures(count);
  auto worker = [&] {
    for (std::size_t k; (k = next++) < count;) {
      try {
        runs[k] = run_candidate(start, tets, options, candidates[k], serialised);
      } catch (...) {
        failures[k] = std::current_exception();
      }
    }
  };
  if (side_by_side(options, tets) && std::thread::hardware_concurrency() >= 2 && count >= 2) {
    std::thread other(worker);
    worker();
    other.join();
  } else {
    worker();
  }
  for (const std::exception_ptr& e : failures)
    if (e) std::rethrow_exception(e);
  return runs;
}

void auto_hex_dominant(MeshRun& run, const TetMesh& tets, const MeshOptions& options, const ProgressFn& progress) {
  const std::vector<Candidate> candidates = auto_candidates(options);
  if (options.parallel_candidates && !side_by_side(options, tets))
    run.events.push_back({EventKind::CandidatesInSequence,
                          {{"tets", double(tets.tets.size())}, {"limit", double(options.side_by_side_tet_limit)}}});
  std::vector<MeshRun> runs = run_candidates(run, tets, options, candidates, progress);
  std::vector<MeshRun::AutoCandidate> measured;
  std::size_t keep = 0;
  MeshRun best;
  const auto score = [&](std::size_t i) {
    return output_score(measured[i].hex_volume_share, measured[i].boundary_quad_area_share);
  };
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    MeshRun current = std::move(runs[k]);
    measured.push_back({candidates[k].name, current.shares.hex_volume, current.shares.boundary_quad_area});
    if (k == 0 || score(k) > score(keep)) {  // ties: the earlier
      keep = k;
      best = std::move(current);
    }
  }
  run = std::move(best);
  run.auto_candidates = measured;
  run.auto_kept = candidates[keep].name;
  Event choice{EventKind::AutoChoice};
  for (const auto& m : measured) {
    choice.texts.push_back(m.name);
    choice.numbers.push_back({"hex_volume_share", m.hex_volume_share});
    choice.numbers.push_back({"boundary_quad_area_share", m.boundary_quad_area_share});
  }
  choice.texts.push_back(run.auto_kept);
  run.events.push_back(std::move(choice));
}

}  // namespace

void computed_hex_dominant(MeshRun& run, const TetMesh& tets, const MeshOptions& options, const ProgressFn& progress,
                           StageClock& clock) {
  if (options.param_source != MeshOptions::ParamSource::Auto) {
    run.parameterization = computed_parameterization(run, tets, options, clock);
    hex_dominant(run, tets, run.parameterization, options, clock);
    return;
  }
  auto_hex_dominant(run, tets, options, progress);
  clock.start();
}

}  // namespace hexgap
