#include "tools/io/gmsh_binary.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "tools/io/parse_failure.h"
#include "tools/io/text_scanner.h"

namespace hexgap::io {
namespace {

[[noreturn]] void fail_at(const BinaryCursor& in, const std::string& message) {
  throw ParseFailure(in.path() + ": byte offset " + std::to_string(in.offset()) + ": " + message);
}

// A size_t count of entries of at least `min_bytes` each, no more than the rest of the file holds.
std::uint64_t count(BinaryCursor& in, const char* what, std::size_t min_bytes) {
  const std::uint64_t n = in.read<std::uint64_t>(what);
  if (min_bytes > 0 && n > in.remaining() / min_bytes)
    fail_at(in, std::string(what) + " " + std::to_string(n) + " is more than the rest of the file can hold");
  return n;
}

int int_in(BinaryCursor& in, const char* what, int min, int max) {
  const int v = in.read<std::int32_t>(what);
  if (v < min || v > max)
    fail_at(in, std::string(what) + " " + std::to_string(v) + " is outside [" + std::to_string(min) + ", " +
                    std::to_string(max) + "]");
  return v;
}

double coordinate(BinaryCursor& in, const char* what) {
  const double v = in.read<double>(what);
  if (!std::isfinite(v) && !non_finite_coordinates_allowed())
    fail_at(in, std::string(what) + " is not a finite number");
  return v;
}

// size_t tags are kept as long long; larger ones cannot be hexgap's or meshio's.
long long tag_of(BinaryCursor& in, const char* what) {
  const std::uint64_t t = in.read<std::uint64_t>(what);
  if (t > (std::uint64_t(1) << 62)) fail_at(in, std::string(what) + " " + std::to_string(t) + " is out of range");
  return static_cast<long long>(t);
}

template <class T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

}  // namespace

void read_entities_41_binary(BinaryCursor& in, GmshTagMap& physical) {
  std::uint64_t counts[4];
  for (auto& c : counts) c = count(in, "entity count", 4 + 24 + 8);
  for (int dim = 0; dim < 4; ++dim) {
    for (std::uint64_t e = 0; e < counts[dim]; ++e) {
      const int tag = in.read<std::int32_t>("entity tag");
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) in.read<double>("bounding box");
      const std::uint64_t np = count(in, "physical tag count", 4);
      for (std::uint64_t k = 0; k < np; ++k) {
        const int ph = in.read<std::int32_t>("physical tag");
        if (k == 0) physical[{dim, tag}] = ph;
      }
      if (dim > 0) {
        const std::uint64_t nb = count(in, "bounding entity count", 4);
        for (std::uint64_t k = 0; k < nb; ++k) in.read<std::int32_t>("bounding entity");
      }
    }
  }
}

void read_nodes_41_binary(BinaryCursor& in, CellMesh& m, GmshNodeTable& nodes) {
  const std::uint64_t blocks = count(in, "node block count", 20);
  const std::uint64_t n = count(in, "node count", 32);
  in.read<std::uint64_t>("min node tag");
  in.read<std::uint64_t>("max node tag");
  m.points.reserve(static_cast<std::size_t>(n));
  std::vector<long long> tags;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    in.read<std::int32_t>("entity dimension");
    in.read<std::int32_t>("entity tag");
    if (int_in(in, "parametric flag", 0, 1) != 0) fail_at(in, "parametric node coordinates are not supported");
    const std::uint64_t k = count(in, "nodes in block", 32);
    if (m.points.size() + k > n) fail_at(in, "the node blocks hold more nodes than the header's " + std::to_string(n));
    tags.resize(static_cast<std::size_t>(k));
    for (auto& t : tags) t = tag_of(in, "node tag");
    for (long long t : tags) {
      const Vec3 p{coordinate(in, "x"), coordinate(in, "y"), coordinate(in, "z")};
      if (!nodes.index_of.emplace(t, static_cast<Index>(m.points.size())).second)
        fail_at(in, "node " + std::to_string(t) + " is defined twice");
      m.points.push_back(p);
    }
  }
  if (m.points.size() != n)
    fail_at(in,
            "the node blocks hold " + std::to_string(m.points.size()) + " nodes, the header says " + std::to_string(n));
}

void read_elements_41_binary(BinaryCursor& in, CellMesh& m, const GmshNodeTable& nodes, const GmshTagMap& physical) {
  const std::uint64_t blocks = count(in, "element block count", 20);
  const std::uint64_t n = count(in, "element count", 16);
  in.read<std::uint64_t>("min element tag");
  in.read<std::uint64_t>("max element tag");
  std::vector<Index> v;
  std::uint64_t seen = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const int dim = int_in(in, "entity dimension", 0, 3);
    const int tag = in.read<std::int32_t>("entity tag");
    const int type = in.read<std::int32_t>("element type");
    const int nn = gmsh_node_count(type);
    if (nn < 0) fail_at(in, unsupported_gmsh_type(type));
    const std::uint64_t k = count(in, "elements in block", 8 * (1 + static_cast<std::size_t>(nn)));
    if (seen + k > n) fail_at(in, "the element blocks hold more elements than the header's " + std::to_string(n));
    auto ph = physical.find({dim, tag});
    const int ref = ph != physical.end() ? ph->second : tag;
    v.resize(static_cast<std::size_t>(nn));
    for (std::uint64_t e = 0; e < k; ++e) {
      in.read<std::uint64_t>("element tag");
      for (int q = 0; q < nn; ++q) {
        const long long t = tag_of(in, "node tag");
        v[q] = nodes.find(t);
        if (v[q] < 0) fail_at(in, "element refers to node " + std::to_string(t) + ", which is not defined");
      }
      add_gmsh_element(m, type, v, ref);
    }
    seen += k;
  }
  if (seen != n)
    fail_at(in, "the element blocks hold " + std::to_string(seen) + " elements, the header says " + std::to_string(n));
}

std::string write_gmsh41_binary_sections(const CellMesh& m, const GmshPlan& plan) {
  std::string out;
  out.reserve(256 + m.points.size() * 32 + static_cast<std::size_t>(plan.element_count) * 80);
  out += "$Entities\n";
  for (int c : plan.entity_count) put<std::uint64_t>(out, static_cast<std::uint64_t>(c));
  for (int dim = 0; dim < 4; ++dim)
    for (const auto& [key, tag] : plan.entity) {
      if (key.first != dim) continue;
      put<std::int32_t>(out, tag);
      for (double c : {plan.box.min.x, plan.box.min.y, plan.box.min.z}) put(out, c);
      if (dim > 0)
        for (double c : {plan.box.max.x, plan.box.max.y, plan.box.max.z}) put(out, c);
      put<std::uint64_t>(out, 1);
      put<std::int32_t>(out, tag);
      if (dim > 0) put<std::uint64_t>(out, 0);
    }
  out += "\n$EndEntities\n$Nodes\n";
  const std::uint64_t np = m.points.size();
  for (std::uint64_t v : {std::uint64_t(1), np, std::uint64_t(np > 0 ? 1 : 0), np}) put(out, v);
  put<std::int32_t>(out, 3);
  put<std::int32_t>(out, 1);
  put<std::int32_t>(out, 0);
  put<std::uint64_t>(out, np);
  for (std::uint64_t i = 1; i <= np; ++i) put(out, i);
  for (const Vec3& p : m.points)
    for (double c : {p.x, p.y, p.z}) put(out, c);
  out += "\n$EndNodes\n$Elements\n";
  const auto total = static_cast<std::uint64_t>(plan.element_count);
  for (std::uint64_t v : {std::uint64_t(plan.blocks.size()), total, std::uint64_t(total > 0 ? 1 : 0), total})
    put(out, v);
  std::uint64_t tag = 1;
  long long file[8];
  for (const GmshBlock& b : plan.blocks) {
    put<std::int32_t>(out, b.dim);
    put<std::int32_t>(out, plan.entity.at({b.dim, b.ref}));
    put<std::int32_t>(out, b.type);
    put<std::uint64_t>(out, b.elems.size());
    const int nn = gmsh_node_count(b.type);
    for (const Index* e : b.elems) {
      gmsh_element_nodes(b, e, file);
      put(out, tag++);
      for (int k = 0; k < nn; ++k) put<std::uint64_t>(out, static_cast<std::uint64_t>(file[k] + 1));
    }
  }
  out += "\n$EndElements\n";
  return out;
}

}  // namespace hexgap::io
