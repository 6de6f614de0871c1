// Always-on invariant checks for programmer errors (tier 1 of the error model,
// see docs/architecture.md). A failed check throws hexgap::InternalError, which
// the command line maps to exit code 1; it is never used for bad user data.
#pragma once
#include <stdexcept>
#include <string>

namespace hexgap {

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void fail_invariant(const char* expr, const char* file, int line, const char* func,
                                 const std::string& detail);

}  // namespace hexgap

#define HEXGAP_CHECK(expr)                                                          \
  do {                                                                              \
    if (!(expr)) ::hexgap::fail_invariant(#expr, __FILE__, __LINE__, __func__, ""); \
  } while (0)

#define HEXGAP_CHECK_MSG(expr, msg)                                                    \
  do {                                                                                 \
    if (!(expr)) ::hexgap::fail_invariant(#expr, __FILE__, __LINE__, __func__, (msg)); \
  } while (0)
