// kernel/progress.h: a client hears a task at most once per interval, always
// its end, with fractions in [0, 1] that never go back, and the thread's label.
#include "kernel/progress.h"

#include <gtest/gtest.h>

#include <mutex>
#include <thread>
#include <vector>

namespace hexgap {
namespace {

struct Recorder {
  std::mutex m;
  std::vector<ProgressTick> ticks;
  Recorder() {
    set_progress_client([this](const ProgressTick& t) {
      std::lock_guard<std::mutex> lock(m);
      ticks.push_back(t);
    });
  }
  ~Recorder() { set_progress_client({}); }
};

TEST(Progress, ThrottledMonotoneAndFinished) {
  Recorder r;
  {
    ProgressTask task("work", 20);
    for (int i = 0; i < 20; ++i) {
      task.advance_to(i);
      std::this_thread::sleep_for(kProgressInterval / 4);
    }
  }
  ASSERT_GE(r.ticks.size(), 2u);
  // 20 steps over 5 intervals: about five ticks, never one per step.
  EXPECT_LE(r.ticks.size(), 7u);
  double last = 0;
  for (std::size_t i = 0; i < r.ticks.size(); ++i) {
    const ProgressTick& t = r.ticks[i];
    EXPECT_EQ(t.task, "work");
    EXPECT_GE(t.fraction, last);
    EXPECT_LE(t.fraction, 1.0);
    EXPECT_EQ(t.finished, i + 1 == r.ticks.size());
    last = t.fraction;
  }
  EXPECT_EQ(r.ticks.back().fraction, 1.0);
}

TEST(Progress, UnknownTotalAndLabels) {
  Recorder r;
  std::thread other([] {
    const ProgressLabel label("candidate");
    ProgressTask task("child", 0);
    std::this_thread::sleep_for(kProgressInterval * 2);
    task.advance_to(1);
  });
  other.join();
  ASSERT_EQ(r.ticks.size(), 2u);
  EXPECT_EQ(r.ticks[0].task, "candidate: child");
  EXPECT_LT(r.ticks[0].fraction, 0);
  EXPECT_TRUE(r.ticks[1].finished);
  { ProgressTask unlabelled("main", 1); }
  EXPECT_EQ(r.ticks.back().task, "main");
}

TEST(Progress, SilentOnceTheClientIsRemoved) {
  Recorder r;
  set_progress_client({});
  {
    ProgressTask task("nobody listens", 10);
    std::this_thread::sleep_for(kProgressInterval * 2);
    task.advance_to(5);
  }
  EXPECT_TRUE(r.ticks.empty());
}

}  // namespace
}  // namespace hexgap
