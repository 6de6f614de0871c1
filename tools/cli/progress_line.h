// The CLI's progress client (kernel/progress.h) on stderr. On a terminal: one
// line rewritten in place, "[hexgap] TASK  PCT  ELAPSED", wiped when the task
// ends. Otherwise (a log, a pipe): a plain line for a task that has run
// kPlainAfter, then one every kPlainEvery, so short runs print nothing extra.
// Nothing at all with -q: the client is not installed.
#pragma once
#include <chrono>
#include <cstdio>

namespace hexgap::cli {

constexpr std::chrono::seconds kPlainAfter{2}, kPlainEvery{5};

// Installs the client unless `quiet`.
void install_progress_line(bool quiet);

// Prints one line on stderr as printf does, first wiping a progress line in
// place (so stage lines and progress do not mix).
void print_line(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace hexgap::cli
