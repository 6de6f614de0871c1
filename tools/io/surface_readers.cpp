// Readers of surface formats: OBJ, OFF, STL (ASCII, binary), PLY (ASCII,
// binary little/big endian). Only triangles and quads are accepted.
#include <cstring>
#include <unordered_map>

#include "tools/io/binary.h"
#include "tools/io/mesh_io.h"
#include "tools/io/text_scanner.h"

namespace hexgap::io {
namespace {

constexpr long long kMaxIndex = 2000000000LL;

void add_polygon(PolySurface& s, const std::vector<Index>& ids, TextScanner* sc, const std::string& where) {
  if (ids.size() == 3)
    s.facets.push_back(Facet::triangle(ids[0], ids[1], ids[2]));
  else if (ids.size() == 4)
    s.facets.push_back(Facet::quad(ids[0], ids[1], ids[2], ids[3]));
  else {
    std::string msg =
        "a facet with " + std::to_string(ids.size()) + " vertices: only triangles and quads are supported";
    if (sc) sc->fail(msg);
    throw ParseFailure(where + ": " + msg);
  }
}

PolySurface read_obj(const std::string& path, const std::string& text) {
  TextScanner sc(path, text);
  PolySurface s;
  std::vector<std::string_view> tok;
  std::vector<Index> ids;
  while (sc.next_line(tok)) {
    const auto& key = tok[0];
    if (key == "v") {
      if (tok.size() < 4) sc.fail("a vertex needs three coordinates");
      Vec3 p;
      for (int i = 0; i < 3; ++i)
        if (!parse_real(tok[1 + i], p[i]))
          sc.fail("vertex coordinate '" + std::string(tok[1 + i].substr(0, 40)) + "' is not a finite number");
      s.points.push_back(p);
    } else if (key == "f") {
      ids.clear();
      for (std::size_t i = 1; i < tok.size(); ++i) {
        std::string_view t = tok[i].substr(0, tok[i].find('/'));
        long long k;
        if (!parse_integer(t, k)) sc.fail("face index '" + std::string(tok[i].substr(0, 40)) + "' is not an integer");
        long long n = static_cast<long long>(s.points.size());
        long long idx = k > 0 ? k - 1 : n + k;  // OBJ: 1-based, negative = relative
        if (k == 0 || idx < 0 || idx >= n)
          sc.fail("face index " + std::to_string(k) + " is out of range (" + std::to_string(n) + " vertices so far)");
        ids.push_back(static_cast<Index>(idx));
      }
      add_polygon(s, ids, &sc, path);
    } else if (key == "vt" || key == "vn" || key == "vp" || key == "g" || key == "o" || key == "s" || key == "usemtl" ||
               key == "mtllib" || key == "l" || key == "p") {
      // not geometry of the solid: ignored
    } else {
      sc.fail("unknown OBJ statement '" + std::string(key.substr(0, 40)) + "'");
    }
  }
  return s;
}

PolySurface read_off(const std::string& path, const std::string& text) {
  TextScanner sc(path, text);
  std::string_view head = sc.token("the OFF header");
  if (head != "OFF" && head != "COFF" && head != "NOFF" && head != "CNOFF")
    sc.fail("expected the header 'OFF', found '" + std::string(head.substr(0, 40)) + "'");
  PolySurface s;
  long long nv = sc.integer_in("vertex count", 0, kMaxIndex);
  long long nf = sc.integer_in("face count", 0, kMaxIndex);
  sc.integer("edge count");
  sc.check_count_fits(nv, 6, "vertices");
  sc.check_count_fits(nf, 4, "faces");
  s.points.resize(static_cast<std::size_t>(nv));
  for (auto& p : s.points) {
    p.x = sc.real("x");
    p.y = sc.real("y");
    p.z = sc.real("z");
    if (head == "NOFF" || head == "CNOFF") {
      for (int i = 0; i < 3; ++i) sc.real("normal");
    }
  }
  std::vector<Index> ids;
  for (long long f = 0; f < nf; ++f) {
    long long n = sc.integer_in("face size", 1, 1000);
    int line = sc.line();
    ids.clear();
    for (long long i = 0; i < n; ++i) ids.push_back(static_cast<Index>(sc.integer_in("vertex index", 0, nv - 1)));
    // optional colour on the rest of the face's line
    if (sc.line() == line) sc.rest_of_line();
    add_polygon(s, ids, &sc, path);
  }
  if (!sc.at_end()) sc.fail("unexpected data after the last face");
  return s;
}

// Merges STL corners with bit-identical coordinates.
struct PointMerger {
  struct Hash {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const {
      return (k[0] * 0x9E3779B97F4A7C15ull) ^ (k[1] * 0xC2B2AE3D27D4EB4Full) ^ (k[2] * 0x165667B19E3779F9ull);
    }
  };
  std::unordered_map<std::array<std::uint64_t, 3>, Index, Hash> map;
  Index get(PolySurface& s, Vec3 p) {
    if (p.x == 0) p.x = 0;  // -0 and +0 are the same point
    if (p.y == 0) p.y = 0;
    if (p.z == 0) p.z = 0;
    std::array<std::uint64_t, 3> k{};
    std::memcpy(&k[0], &p.x, 8);
    std::memcpy(&k[1], &p.y, 8);
    std::memcpy(&k[2], &p.z, 8);
    auto [it, inserted] = map.emplace(k, static_cast<Index>(s.points.size()));
    if (inserted) s.points.push_back(p);
    return it->second;
  }
};

PolySurface read_stl_binary(const std::string& path, const std::string& data) {
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  PolySurface s;
  PointMerger merge;
  for (std::uint32_t f = 0; f < n; ++f) {
    const char* rec = data.data() + 84 + 50ull * f;
    Index ids[3];
    for (int k = 0; k < 3; ++k) {
      float c[3];
      std::memcpy(c, rec + 12 + 12 * k, 12);
      Vec3 p{c[0], c[1], c[2]};
      if (!is_finite(p))
        throw ParseFailure(path + ": triangle " + std::to_string(f) + " (byte offset " +
                           std::to_string(84 + 50ull * f) + ") has a coordinate that is not a finite number");
      ids[k] = merge.get(s, p);
    }
    s.facets.push_back(Facet::triangle(ids[0], ids[1], ids[2]));
  }
  return s;
}

PolySurface read_stl_ascii(const std::string& path, const std::string& text) {
  TextScanner sc(path, text, 0);
  sc.expect("solid");
  sc.rest_of_line();
  PolySurface s;
  PointMerger merge;
  for (;;) {
    std::string_view t = sc.token("'facet' or 'endsolid'");
    if (t == "endsolid") break;
    if (t != "facet") sc.fail("expected 'facet' or 'endsolid', found '" + std::string(t.substr(0, 40)) + "'");
    sc.expect("normal");
    for (int i = 0; i < 3; ++i) sc.real("normal component");
    sc.expect("outer");
    sc.expect("loop");
    Index ids[3];
    for (int k = 0; k < 3; ++k) {
      sc.expect("vertex");
      Vec3 p{sc.real("x"), sc.real("y"), sc.real("z")};
      ids[k] = merge.get(s, p);
    }
    sc.expect("endloop");
    sc.expect("endfacet");
    s.facets.push_back(Facet::triangle(ids[0], ids[1], ids[2]));
  }
  return s;
}

PolySurface read_stl(const std::string& path, const std::string& data) {
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * n) return read_stl_binary(path, data);
  }
  if (data.compare(0, 5, "solid") == 0) return read_stl_ascii(path, data);
  if (data.size() < 84)
    throw ParseFailure(path + ": too short for a binary STL (" + std::to_string(data.size()) + " bytes)");
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  throw ParseFailure(path + ": binary STL declares " + std::to_string(n) + " triangles (" +
                     std::to_string(84 + 50ull * n) + " bytes) but the file has " + std::to_string(data.size()) +
                     " bytes (truncated or not STL)");
}

}  // namespace

PolySurface read_ply_impl(const std::string& path, const std::string& data);  // ply_reader.cpp

Result<PolySurface> read_surface(const std::string& path) {
  try {
    return parse_surface(path, read_file_bytes(path));
  } catch (const ParseFailure& e) {
    return Error{e.what()};
  }
}

Result<PolySurface> parse_surface(const std::string& path, const std::string& data) {
  try {
    std::string ext = extension_of(path);
    PolySurface s;
    if (ext == ".obj")
      s = read_obj(path, data);
    else if (ext == ".off")
      s = read_off(path, data);
    else if (ext == ".stl")
      s = read_stl(path, data);
    else if (ext == ".ply")
      s = read_ply_impl(path, data);
    else
      return Error{path + ": unknown surface format '" + ext + "' (expected .obj, .off, .stl or .ply)"};
    if (s.facets.empty()) return Error{path + ": the file holds no facets"};
    return s;
  } catch (const ParseFailure& e) {
    return Error{e.what()};
  } catch (const std::bad_alloc&) {
    return Error{path + ": out of memory while reading"};
  }
}

}  // namespace hexgap::io
