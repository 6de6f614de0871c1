// Parameterization files (docs/formats.md): hexgap's own format and the plain
// layout of shared/data/params (detected from the content).
#pragma once
#include <string>

#include "kernel/parameterization.h"
#include "kernel/result.h"

namespace hexgap::io {

// Reads either layout. `expected_tets` (>= 0) must match the count in the file.
Result<Parameterization> read_parameterization(const std::string& path, long long expected_tets = -1);
// Writes hexgap's format atomically.
Status write_parameterization(const Parameterization& p, const std::string& path);

}  // namespace hexgap::io
