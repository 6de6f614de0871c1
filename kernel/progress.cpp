#include "kernel/progress.h"

#include <algorithm>

namespace hexgap {
namespace {
ProgressClient& client() {
  static ProgressClient c;
  return c;
}
thread_local std::string t_label;
}  // namespace

void set_progress_client(ProgressClient c) { client() = std::move(c); }

ProgressTask::ProgressTask(const std::string& name, double total)
    : name_(t_label.empty() ? name : t_label + ": " + name),
      total_(total),
      active_(static_cast<bool>(client())),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

ProgressTask::~ProgressTask() {
  if (active_) tell(1, true);
}

void ProgressTask::advance_to(double done) {
  if (!active_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < kProgressInterval) return;
  last_ = now;
  tell(total_ > 0 ? std::clamp(done / total_, 0.0, 1.0) : -1.0, false);
}

void ProgressTask::tell(double fraction, bool finished) {
  ProgressTick t;
  t.task = name_;
  t.fraction = fraction;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  t.finished = finished;
  client()(t);
}

ProgressLabel::ProgressLabel(const std::string& label) : previous_(t_label) {
  t_label = previous_.empty() ? label : previous_ + ": " + label;
}
ProgressLabel::~ProgressLabel() { t_label = previous_; }

}  // namespace hexgap
