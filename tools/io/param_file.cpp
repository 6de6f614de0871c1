#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "tools/io/mesh_io.h"
#include "tools/io/param_io.h"
#include "tools/io/text_scanner.h"
#include "tools/io/text_writer.h"

namespace hexgap::io {
namespace {

constexpr const char* kMagic = "hexgap-parameterization";

// Parameter values may be NaN or infinite (the pipeline must cope); they must
// still be numbers.
double parameter_value(TextScanner& sc) {
  std::string_view t = sc.token("a parameter value");
  if (t.size() > 64) sc.fail("parameter value is too long");
  char buf[65];
  t.copy(buf, t.size());
  buf[t.size()] = '\0';
  char* end = nullptr;
  double v = std::strtod(buf, &end);
  if (end != buf + t.size()) sc.fail("expected a parameter value, found '" + std::string(t.substr(0, 40)) + "'");
  return v;
}

}  // namespace

Result<Parameterization> read_parameterization(const std::string& path, long long expected_tets) {
  try {
    std::string text = read_file_bytes(path);
    TextScanner sc(path, text);
    long long n = 0;
    if (sc.peek() == kMagic) {
      sc.token("magic");
      sc.integer_in("format version", 1, 1);
      sc.expect("tets");
    }
    n = sc.integer_in("tet count", 0, 2000000000);
    if (expected_tets >= 0 && n != expected_tets)
      sc.fail("the parameterization has " + std::to_string(n) + " tets, the mesh has " + std::to_string(expected_tets));
    sc.check_count_fits(n, 32, "tets");
    Parameterization p;
    p.corners.resize(static_cast<std::size_t>(n));
    p.facet_valid.resize(static_cast<std::size_t>(n));
    for (std::size_t t = 0; t < p.corners.size(); ++t) {
      for (auto& c : p.corners[t])
        for (double& x : c) x = parameter_value(sc);
      for (auto& f : p.facet_valid[t]) f = static_cast<unsigned char>(sc.integer_in("facet validity flag", 0, 1));
    }
    if (!sc.at_end()) sc.fail("unexpected data after the last tet");
    return p;
  } catch (const ParseFailure& e) {
    return Error{e.what()};
  } catch (const std::bad_alloc&) {
    return Error{path + ": out of memory while reading"};
  }
}

Status write_parameterization(const Parameterization& p, const std::string& path) {
  std::string out;
  out.reserve(p.size() * 200);
  line(out, kMagic, 1);
  line(out, "tets", static_cast<long long>(p.size()));
  for (std::size_t t = 0; t < p.size(); ++t) {
    for (const auto& c : p.corners[t])
      for (double x : c) {
        if (std::isnan(x))
          out += "nan";
        else if (std::isinf(x))
          out += x > 0 ? "inf" : "-inf";
        else
          put(out, x);
        out += ' ';
      }
    const auto& f = p.facet_valid[t];
    line(out, int(f[0]), int(f[1]), int(f[2]), int(f[3]));
  }
  return write_file_atomically(path, out);
}

}  // namespace hexgap::io
