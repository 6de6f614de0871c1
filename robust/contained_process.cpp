#include "robust/contained_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "kernel/progress.h"

namespace hexgap {
namespace {

// Writes all of `data` to `fd`; returns false on error.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// Child side: message framing is [status byte][8-byte length][payload].
#if defined(__SANITIZE_ADDRESS__)
#define HEXGAP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HEXGAP_ASAN 1
#endif
#endif

#ifndef HEXGAP_ASAN
// The process's address space in bytes, from /proc/self/statm (its first
// field, in pages); 0 when it cannot be read. Only open/read/close: the
// child of a multithreaded parent calls it before anything else.
std::size_t inherited_address_space() {
  const int fd = ::open("/proc/self/statm", O_RDONLY);
  if (fd < 0) return 0;
  char text[64];
  const ssize_t n = ::read(fd, text, sizeof text - 1);
  ::close(fd);
  std::size_t pages = 0;
  for (ssize_t i = 0; i < n && text[i] >= '0' && text[i] <= '9'; ++i) pages = 10 * pages + std::size_t(text[i] - '0');
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}
#endif

[[noreturn]] void child_main(int fd, int messages_fd, const ContainedJob& job, const ContainmentLimits& limits) {
  // What the job prints (TetGen's assertion texts, for one) goes to the
  // parent, which keeps the tail for its error message: nothing reaches the
  // user's terminal directly.
  if (messages_fd >= 0) {
    ::dup2(messages_fd, STDOUT_FILENO);
    ::dup2(messages_fd, STDERR_FILENO);
    ::close(messages_fd);
  }
#ifndef HEXGAP_ASAN
  // (Under AddressSanitizer the shadow memory already exceeds any sensible
  // address-space limit: only the time limit applies in sanitizer builds.)
  // The limit counts from the address space inherited from the parent: a
  // parent holding more than it (an 11.6M-tet run holds 13 GB) would
  // otherwise leave the child no allocation at all.
  const std::size_t limit = inherited_address_space() + limits.memory_bytes;
  struct rlimit mem {
    limit, limit
  };
  setrlimit(RLIMIT_AS, &mem);
#endif
  struct rlimit core {
    0, 0
  };
  setrlimit(RLIMIT_CORE, &core);
  std::string output, error;
  try {
    error = job(output);
  } catch (const std::bad_alloc&) {
    error = "out of memory";
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unknown exception";
  }
  const std::string& payload = error.empty() ? output : error;
  char status = error.empty() ? 0 : 1;
  std::uint64_t len = payload.size();
  bool ok = write_all(fd, &status, 1) && write_all(fd, reinterpret_cast<const char*>(&len), sizeof len) &&
            write_all(fd, payload.data(), payload.size());
  ::close(fd);
  ::_exit(ok ? 0 : 3);
}

// The last non-empty line of what the child printed, at most 200 bytes:
// "" when it printed nothing.
std::string last_message(const std::string& text) {
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  std::size_t begin = text.find_last_of('\n', end);
  begin = begin == std::string::npos ? 0 : begin + 1;
  std::string line = text.substr(begin, end + 1 - begin);
  if (line.size() > 200) line = line.substr(0, 197) + "...";
  for (char& c : line)
    if (static_cast<unsigned char>(c) < 32) c = ' ';
  return line;
}

}  // namespace

Result<std::string> run_contained(const ContainedJob& job, const ContainmentLimits& limits, const std::string& what) {
  int fds[2], msg[2];
  if (::pipe(fds) != 0) return Error{what + ": cannot create a pipe: " + std::strerror(errno)};
  if (::pipe(msg) != 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return Error{what + ": cannot create a pipe: " + std::strerror(errno)};
  }
  std::fflush(nullptr);
  pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {fds[0], fds[1], msg[0], msg[1]}) ::close(fd);
    return Error{what + ": cannot fork: " + std::strerror(errno)};
  }
  if (pid == 0) {
    // Only the child's own pipe ends stay open: another thread's pipes,
    // inherited here, would keep that thread's child from reaching EOF.
    const unsigned a = static_cast<unsigned>(std::min(fds[1], msg[1]));
    const unsigned b = static_cast<unsigned>(std::max(fds[1], msg[1]));
    if (a > 3) ::close_range(3, a - 1, 0);
    if (b > a + 1) ::close_range(a + 1, b - 1, 0);
    ::close_range(b + 1, ~0U, 0);
    child_main(fds[1], msg[1], job, limits);
  }
  ::close(fds[1]);
  ::close(msg[1]);

  // Both pipes are read until the child closes them (or the deadline): the
  // result in full, the messages' last 64 KiB.
  constexpr std::size_t kMessageTail = 1 << 16;
  std::string bytes, messages;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(limits.seconds);
  char buf[1 << 16];
  bool open[2] = {true, true};
  ProgressTask progress(what, 0);  // a child cannot say how far it is
  while (open[0] || open[1]) {
    progress.advance_to(0);
    auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    struct pollfd p[2] = {{open[0] ? fds[0] : -1, POLLIN, 0}, {open[1] ? msg[0] : -1, POLLIN, 0}};
    int r = ::poll(p, 2, static_cast<int>(std::min<long long>(left, 1000)));
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    for (int k = 0; k < 2; ++k) {
      if (!open[k] || p[k].revents == 0) continue;
      ssize_t n = ::read(k == 0 ? fds[0] : msg[0], buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        open[k] = false;
        continue;
      }
      std::string& into = k == 0 ? bytes : messages;
      into.append(buf, static_cast<std::size_t>(n));
      if (k == 1 && messages.size() > 2 * kMessageTail) messages.erase(0, messages.size() - kMessageTail);
    }
  }
  ::close(fds[0]);
  ::close(msg[0]);
  const std::string said = last_message(messages);
  const std::string its_message = said.empty() ? "" : " (its last message: \"" + said + "\")";
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (timed_out) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.3g", limits.seconds);
    return Error{what + ": exceeded the time limit of " + limit + " s and was stopped"};
  }
  if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    return Error{what + " crashed (signal " + std::to_string(sig) + ", " + strsignal(sig) + ")" + its_message +
                 "; the input was rejected by the contained process, hexgap itself is unaffected"};
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return Error{what + " failed (exit code " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")" +
                 its_message};
  if (bytes.size() < 9) return Error{what + ": the contained process returned no result"};
  std::uint64_t len = 0;
  std::memcpy(&len, bytes.data() + 1, sizeof len);
  if (bytes.size() != 9 + len) return Error{what + ": the contained process returned a truncated result"};
  std::string payload = bytes.substr(9);
  if (bytes[0] != 0) return Error{what + " failed: " + payload};
  return payload;
}

}  // namespace hexgap
