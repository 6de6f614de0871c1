#include <iostream>

#include "kernel/check.h"
#include "tools/cli/commands.h"

namespace hexgap::cli {

int run_command(const std::function<int()>& run, const char* program) {
  try {
    return run ? run() : kBadInput;
  } catch (const hexgap::InternalError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kInternal;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": internal error: out of memory\n";
    return kInternal;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << "\n";
    return kInternal;
  }
}

}  // namespace hexgap::cli
