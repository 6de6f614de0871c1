// Raw bytes into the parameterization reader, then a write / read round trip
// of what it accepted must give the same values (NaN included).
#include <unistd.h>
#include <cmath>
#include <cstring>
#include <string>

#include "fuzz/fuzz_target.h"
#include "tools/io/mesh_io.h"
#include "tools/io/param_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  char path[] = "/tmp/hexgap-fuzz-param-XXXXXX";
  int fd = mkstemp(path);
  if (fd < 0) return 0;
  if (write(fd, data, size) != static_cast<ssize_t>(size)) {
    close(fd);
    unlink(path);
    return 0;
  }
  close(fd);
  auto p = hexgap::io::read_parameterization(path);
  if (p.ok() && p.value().size() <= 1000) {
    FUZZ_REQUIRE(hexgap::io::write_parameterization(p.value(), path).ok());
    auto q = hexgap::io::read_parameterization(path);
    FUZZ_REQUIRE(q.ok() && q.value().size() == p.value().size());
    for (std::size_t t = 0; t < p.value().size(); ++t) {
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k) {
          double x = p.value().corners[t][c][k], y = q.value().corners[t][c][k];
          FUZZ_REQUIRE((std::isnan(x) && std::isnan(y)) || x == y);
        }
      FUZZ_REQUIRE(p.value().facet_valid[t] == q.value().facet_valid[t]);
    }
  } else if (!p.ok()) {
    FUZZ_REQUIRE(p.error().message.find(path) == 0);
  }
  unlink(path);
  return 0;
}
