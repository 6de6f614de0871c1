// The restart loop of DESIGN.md: run a step inside a transaction, ask the
// checks what conflicts, blame lockable items, roll back, lock, run again.
//
// Termination argument (docs/guarantees.md): the lock set only grows (locks
// live outside transactions), every restart must add at least one *new* item
// to it (checked: a blame made only of already-locked items is a contract
// violation of the step, which must not touch locked items), and there are
// `lockable_items` items. So there are at most `lockable_items` restarts; the
// loop asserts that bound.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "robust/mesh_store.h"

namespace hexgap {

struct RestartStats {
  std::size_t runs = 0;      // executions of the step
  std::size_t restarts = 0;  // rollbacks
  std::size_t bound = 0;     // the proven maximum number of restarts
  std::size_t locked = 0;    // items locked by this loop
};

// Lockable items are plain integers in [0, lockable_items): vertices,
// facets, ... as the caller decides.
struct RestartLoop {
  // Runs the step on the store (inside a transaction opened by the loop); it
  // must skip items for which is_locked(item) is true.
  std::function<void(MeshStore&)> step;
  // Returns the items to blame for the conflicts of the current state (empty:
  // no conflict, the step's result is accepted).
  std::function<std::vector<Index>(const MeshStore&)> blame;
  std::function<bool(Index)> is_locked;
  std::function<void(Index)> lock;
  std::size_t lockable_items = 0;
};

// Runs the loop to its fixed point. Throws InternalError when a restart adds
// nothing new or the bound is exceeded (a bug in the step or the checks, never
// a property of the input).
RestartStats run_restart_loop(MeshStore& store, const RestartLoop& loop);

}  // namespace hexgap
