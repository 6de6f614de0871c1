// Progress of long stages, for a person watching a terminal. A stage opens a
// ProgressTask and advances it; the one client a program installs (the CLI's
// line on stderr; none by default, so libraries and tests stay silent) is
// told at most every kProgressInterval, and once when the task ends. Tasks
// may run on several threads at once; the client must be thread-safe. The
// name of a task is prefixed with the thread's ProgressLabel (auto's
// candidates run side by side). Progress never changes a result.
#pragma once
#include <chrono>
#include <functional>
#include <string>

namespace hexgap {

struct ProgressTick {
  std::string task;       // "global: frame field"
  double fraction = 0;    // in [0, 1]; < 0 when the task cannot tell (a TetGen child)
  double seconds = 0;     // since the task began
  bool finished = false;  // the task's last tick
};
using ProgressClient = std::function<void(const ProgressTick&)>;

// Installs the client (an empty function removes it). Not thread-safe: call
// it before any task runs.
void set_progress_client(ProgressClient client);

constexpr std::chrono::milliseconds kProgressInterval{250};

class ProgressTask {
 public:
  // `total` steps make the whole (<= 0: fraction unknown).
  ProgressTask(const std::string& name, double total);
  ~ProgressTask();
  ProgressTask(const ProgressTask&) = delete;
  ProgressTask& operator=(const ProgressTask&) = delete;
  // `done` of the total steps are done; cheap when no client is installed.
  void advance_to(double done);

 private:
  void tell(double fraction, bool finished);
  std::string name_;
  double total_;
  bool active_;
  std::chrono::steady_clock::time_point start_, last_;
};

// While one lives, tasks on this thread are named "LABEL: task".
class ProgressLabel {
 public:
  explicit ProgressLabel(const std::string& label);
  ~ProgressLabel();
  ProgressLabel(const ProgressLabel&) = delete;
  ProgressLabel& operator=(const ProgressLabel&) = delete;

 private:
  std::string previous_;
};

}  // namespace hexgap
