// Times the pipeline's stages: each finish() records the wall time since the
// last one and the peak memory so far (hexgap's and its TetGen children's)
// into the run, and tells the caller's progress function.
#pragma once
#include <chrono>
#include <functional>
#include <string>

#include "algorithms/pipeline/mesh_run.h"

namespace hexgap {

using ProgressFn = std::function<void(const StageRecord&)>;

class StageClock {
 public:
  StageClock(MeshRun& run, const ProgressFn& progress) : run_(run), progress_(progress) {}
  void start() { t0_ = std::chrono::steady_clock::now(); }
  void finish(const std::string& name);

 private:
  MeshRun& run_;
  const ProgressFn& progress_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace hexgap
