// PLY reader: ASCII and binary (little or big endian); vertex x,y,z and face
// vertex_indices / vertex_index lists; other elements and properties skipped.
#include <cmath>

#include "kernel/surface.h"
#include "tools/io/binary.h"
#include "tools/io/text_scanner.h"

namespace hexgap::io {
namespace {

enum class Scalar { I8, U8, I16, U16, I32, U32, F32, F64 };

bool scalar_from_name(std::string_view n, Scalar& s) {
  if (n == "char" || n == "int8")
    s = Scalar::I8;
  else if (n == "uchar" || n == "uint8")
    s = Scalar::U8;
  else if (n == "short" || n == "int16")
    s = Scalar::I16;
  else if (n == "ushort" || n == "uint16")
    s = Scalar::U16;
  else if (n == "int" || n == "int32")
    s = Scalar::I32;
  else if (n == "uint" || n == "uint32")
    s = Scalar::U32;
  else if (n == "float" || n == "float32")
    s = Scalar::F32;
  else if (n == "double" || n == "float64")
    s = Scalar::F64;
  else
    return false;
  return true;
}

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::U8, type = Scalar::F32;
};
struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> props;
};

double read_binary(BinaryCursor& c, Scalar s) {
  switch (s) {
    case Scalar::I8:
      return c.read<std::int8_t>("int8");
    case Scalar::U8:
      return c.read<std::uint8_t>("uint8");
    case Scalar::I16:
      return c.read<std::int16_t>("int16");
    case Scalar::U16:
      return c.read<std::uint16_t>("uint16");
    case Scalar::I32:
      return c.read<std::int32_t>("int32");
    case Scalar::U32:
      return c.read<std::uint32_t>("uint32");
    case Scalar::F32:
      return c.read<float>("float32");
    case Scalar::F64:
      return c.read<double>("float64");
  }
  return 0;
}

}  // namespace

PolySurface read_ply_impl(const std::string& path, const std::string& data) {
  std::size_t header_end = data.find("end_header");
  if (data.compare(0, 3, "ply") != 0) throw ParseFailure(path + ":1: not a PLY file (missing 'ply' magic)");
  if (header_end == std::string::npos) throw ParseFailure(path + ": PLY header has no 'end_header'");
  std::size_t body = data.find('\n', header_end);
  body = body == std::string::npos ? data.size() : body + 1;

  TextScanner hs(path, std::string_view(data).substr(0, body), 0);
  std::vector<std::string_view> tok;
  hs.next_line(tok);  // "ply"
  std::string format;
  std::vector<Element> elements;
  while (hs.next_line(tok)) {
    if (tok[0] == "end_header") break;
    if (tok[0] == "comment" || tok[0] == "obj_info") continue;
    if (tok[0] == "format") {
      if (tok.size() < 2) hs.fail("incomplete format line");
      format = std::string(tok[1]);
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        hs.fail("unknown PLY format '" + format + "'");
    } else if (tok[0] == "element") {
      long long n;
      if (tok.size() != 3 || !parse_integer(tok[2], n) || n < 0) hs.fail("malformed element line");
      elements.push_back({std::string(tok[1]), n, {}});
    } else if (tok[0] == "property") {
      if (elements.empty()) hs.fail("property before any element");
      Property p;
      if (tok.size() == 5 && tok[1] == "list") {
        p.is_list = true;
        if (!scalar_from_name(tok[2], p.count_type) || !scalar_from_name(tok[3], p.type))
          hs.fail("unknown list property types");
        p.name = std::string(tok[4]);
      } else if (tok.size() == 3) {
        if (!scalar_from_name(tok[1], p.type)) hs.fail("unknown property type '" + std::string(tok[1]) + "'");
        p.name = std::string(tok[2]);
      } else {
        hs.fail("malformed property line");
      }
      elements.back().props.push_back(p);
    } else {
      hs.fail("unknown PLY header line '" + std::string(tok[0].substr(0, 40)) + "'");
    }
  }
  if (format.empty()) throw ParseFailure(path + ": PLY header has no format line");

  PolySurface s;
  const bool ascii = format == "ascii";
  TextScanner ts(path, std::string_view(data).substr(body), 0);
  BinaryCursor bc(path, data, body, format == "binary_big_endian");
  long long nv_total = 0;
  for (const Element& e : elements)
    if (e.name == "vertex") nv_total = e.count;
  if (ascii)
    ts.check_count_fits(nv_total, 6, "vertices");
  else if (static_cast<unsigned long long>(nv_total) > bc.remaining())
    throw ParseFailure(path + ": PLY declares " + std::to_string(nv_total) + " vertices but the file is too short");

  std::vector<Index> ids;
  for (const Element& e : elements) {
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    for (long long i = 0; i < e.count; ++i) {
      Vec3 p;
      int found = 0;
      for (const Property& pr : e.props) {
        if (pr.is_list) {
          double n =
              ascii ? static_cast<double>(ts.integer_in("list length", 0, 1000)) : read_binary(bc, pr.count_type);
          if (!(n >= 0 && n <= 1000) || n != std::floor(n))
            throw ParseFailure(path + ": element " + e.name + " " + std::to_string(i) + ": list length out of range");
          const bool indices = is_face && (pr.name == "vertex_indices" || pr.name == "vertex_index");
          if (indices) ids.clear();
          for (int k = 0; k < static_cast<int>(n); ++k) {
            double v = ascii ? static_cast<double>(ts.integer("vertex index")) : read_binary(bc, pr.type);
            if (indices) {
              if (!(v >= 0 && v < static_cast<double>(nv_total)) || v != std::floor(v))
                throw ParseFailure(path + ": face " + std::to_string(i) + ": vertex index " + std::to_string(v) +
                                   " is out of range (" + std::to_string(nv_total) + " vertices)");
              ids.push_back(static_cast<Index>(v));
            }
          }
          if (indices) {
            if (ids.size() == 3)
              s.facets.push_back(Facet::triangle(ids[0], ids[1], ids[2]));
            else if (ids.size() == 4)
              s.facets.push_back(Facet::quad(ids[0], ids[1], ids[2], ids[3]));
            else
              throw ParseFailure(path + ": face " + std::to_string(i) + " has " + std::to_string(ids.size()) +
                                 " vertices: only triangles and quads are supported");
          }
        } else {
          double v = ascii ? ts.real(pr.name.c_str()) : read_binary(bc, pr.type);
          if (is_vertex && (pr.name == "x" || pr.name == "y" || pr.name == "z")) {
            if (!std::isfinite(v))
              throw ParseFailure(path + ": vertex " + std::to_string(i) + ": coordinate " + pr.name +
                                 " is not a finite number");
            p[pr.name[0] - 'x'] = v;
            ++found;
          }
        }
      }
      if (is_vertex) {
        if (found != 3) throw ParseFailure(path + ": PLY vertices need properties x, y and z");
        s.points.push_back(p);
      }
    }
  }
  return s;
}

}  // namespace hexgap::io
