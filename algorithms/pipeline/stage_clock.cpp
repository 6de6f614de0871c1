#include "algorithms/pipeline/stage_clock.h"

#include <sys/resource.h>

namespace hexgap {

void StageClock::finish(const std::string& name) {
  StageRecord r;
  r.name = name;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  struct rusage self {};
  struct rusage children {};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  r.peak_rss_kib = self.ru_maxrss;
  r.peak_child_rss_kib = children.ru_maxrss;
  run_.stages.push_back(r);
  if (progress_) progress_(r);
  start();
}

}  // namespace hexgap
