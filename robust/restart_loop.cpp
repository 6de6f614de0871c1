#include "robust/restart_loop.h"

#include <algorithm>

#include "kernel/check.h"

namespace hexgap {

RestartStats run_restart_loop(MeshStore& store, const RestartLoop& loop) {
  HEXGAP_CHECK(loop.step && loop.blame && loop.is_locked && loop.lock);
  RestartStats stats;
  stats.bound = loop.lockable_items;
  for (;;) {
    const std::size_t mark = store.begin();
    loop.step(store);
    ++stats.runs;
    std::vector<Index> blamed = loop.blame(store);
    if (blamed.empty()) {
      store.commit(mark);
      return stats;
    }
    store.rollback(mark);
    std::sort(blamed.begin(), blamed.end());
    blamed.erase(std::unique(blamed.begin(), blamed.end()), blamed.end());
    std::size_t added = 0;
    for (Index item : blamed) {
      HEXGAP_CHECK_MSG(item >= 0 && static_cast<std::size_t>(item) < loop.lockable_items, "blamed item out of range");
      if (!loop.is_locked(item)) {
        loop.lock(item);
        ++added;
      }
    }
    HEXGAP_CHECK_MSG(added > 0,
                     "a restart must lock at least one new item (the step touched a locked item, or the "
                     "checks blame a state the step did not create)");
    stats.locked += added;
    ++stats.restarts;
    HEXGAP_CHECK_MSG(stats.restarts <= stats.bound, "restart bound exceeded");
  }
}

}  // namespace hexgap
