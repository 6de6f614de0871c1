#include "tools/cli/progress_line.h"

#include <unistd.h>

#include <cstdarg>
#include <map>
#include <mutex>
#include <string>

#include "kernel/progress.h"

namespace hexgap::cli {
namespace {

std::mutex g_mutex;
bool g_line_shown = false;  // a line in place is on the terminal (guarded by g_mutex)

void wipe_locked() {
  if (g_line_shown) std::fputs("\r\033[K", stderr);
  g_line_shown = false;
}

std::string describe(const ProgressTick& t) {
  char buf[64];
  if (t.fraction >= 0)
    std::snprintf(buf, sizeof buf, "%5.1f%%  %7.1f s", 100 * t.fraction, t.seconds);
  else
    std::snprintf(buf, sizeof buf, "running %7.1f s", t.seconds);
  return buf;
}

void on_terminal(const ProgressTick& t) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (t.finished) {
    wipe_locked();
    return;
  }
  std::fprintf(stderr, "\r[hexgap] %-40.40s %s\033[K", t.task.c_str(), describe(t).c_str());
  std::fflush(stderr);
  g_line_shown = true;
}

void in_a_log(const ProgressTick& t) {
  static std::map<std::string, double> last_printed;  // task -> its seconds when last printed
  std::lock_guard<std::mutex> lock(g_mutex);
  if (t.finished) {
    last_printed.erase(t.task);
    return;
  }
  const double after = std::chrono::duration<double>(kPlainAfter).count();
  const double every = std::chrono::duration<double>(kPlainEvery).count();
  auto it = last_printed.find(t.task);
  if (it == last_printed.end() ? t.seconds < after : t.seconds - it->second < every) return;
  last_printed[t.task] = t.seconds;
  std::fprintf(stderr, "[hexgap] progress: %s %s\n", t.task.c_str(), describe(t).c_str());
}

}  // namespace

void install_progress_line(bool quiet) {
  if (quiet) return;
  set_progress_client(::isatty(STDERR_FILENO) ? ProgressClient(on_terminal) : ProgressClient(in_a_log));
}

void print_line(const char* format, ...) {
  std::lock_guard<std::mutex> lock(g_mutex);
  wipe_locked();
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
}

}  // namespace hexgap::cli
