// TetGen .node / .ele files (ASCII). Index base (0 or 1) is taken from the
// first node number, as TetGen does. Tet order is kept as in the file; the
// input checks re-orient a mesh whose tets are all negative.
#include <cmath>

#include "tools/io/formats.h"
#include "tools/io/text_scanner.h"

namespace hexgap::io {

CellMesh read_tetgen_files(const std::string& path) {
  std::string ext = extension_of(path);
  std::string stem = path.substr(0, path.size() - ext.size());
  std::string node_path = stem + ".node", ele_path = stem + ".ele";
  std::string node_text = read_file_bytes(node_path);
  std::string ele_text = read_file_bytes(ele_path);
  CellMesh m;
  TextScanner ns(node_path, node_text);
  long long n = ns.integer_in("node count", 0, 2000000000);
  ns.integer_in("dimension", 3, 3);
  long long nattr = ns.integer_in("attribute count", 0, 1000);
  long long nbnd = ns.integer_in("boundary marker flag", 0, 1);
  ns.check_count_fits(n, 8, "nodes");
  m.points.resize(static_cast<std::size_t>(n));
  long long base = 0;
  for (long long i = 0; i < n; ++i) {
    long long id = ns.integer("node number");
    if (i == 0) {
      if (id != 0 && id != 1) ns.fail("the first node number must be 0 or 1, found " + std::to_string(id));
      base = id;
    }
    if (id != base + i)
      ns.fail("node number " + std::to_string(id) + " out of sequence (expected " + std::to_string(base + i) + ")");
    Vec3& p = m.points[static_cast<std::size_t>(i)];
    p.x = ns.coordinate("x");
    p.y = ns.coordinate("y");
    p.z = ns.coordinate("z");
    for (long long a = 0; a < nattr; ++a) ns.real("attribute");
    if (nbnd) ns.integer("boundary marker");
  }
  if (!ns.at_end()) ns.fail("unexpected data after the last node");

  TextScanner es(ele_path, ele_text);
  long long ne = es.integer_in("tet count", 0, 2000000000);
  long long per = es.integer("nodes per tet");
  if (per != 4) es.fail("only linear tets (4 nodes per tet) are supported, found " + std::to_string(per));
  long long eattr = es.integer_in("attribute count", 0, 1000);
  es.check_count_fits(ne, 10, "tets");
  for (long long i = 0; i < ne; ++i) {
    long long id = es.integer("tet number");
    if (id != base + i)
      es.fail("tet number " + std::to_string(id) + " out of sequence (expected " + std::to_string(base + i) + ")");
    Index v[4];
    for (int k = 0; k < 4; ++k) v[k] = static_cast<Index>(es.integer_in("node number", base, base + n - 1) - base);
    int ref = 0;
    for (long long a = 0; a < eattr; ++a) {
      double x = es.real("attribute");
      if (a == 0) {
        if (x != std::floor(x) || std::fabs(x) > 2147483647.0)
          es.fail("the tet attribute " + std::to_string(x) + " is not an integer region number");
        ref = static_cast<int>(x);
      }
    }
    m.add_cell(CellType::Tet, v, ref);
  }
  if (!es.at_end()) es.fail("unexpected data after the last tet");
  return m;
}

}  // namespace hexgap::io
