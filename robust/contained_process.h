// Runs a function in a fork()ed child with a time and memory limit, and
// returns the bytes it produced. Used for every call into TetGen, whose Debian
// build segfaults or aborts on bad input instead of throwing: a crash, a
// timeout or an exhausted memory limit in the child becomes an Error here,
// never a crash of the caller.
#pragma once
#include <functional>
#include <string>

#include "kernel/result.h"

namespace hexgap {

struct ContainmentLimits {
  double seconds = 600;                   // wall-clock limit
  std::size_t memory_bytes = 8ull << 30;  // what the child may map beyond the address space it inherits
};

// `job` runs in the child; it fills `output` with its result or returns a
// non-empty error message. The parent receives `output` (any size) or an Error
// saying how the child failed (signal, limit, exit code, message).
using ContainedJob = std::function<std::string(std::string& output)>;
Result<std::string> run_contained(const ContainedJob& job, const ContainmentLimits& limits, const std::string& what);

}  // namespace hexgap
