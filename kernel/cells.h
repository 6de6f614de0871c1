// Cell types and hexgap's one internal vertex order per type. Every reader and
// writer converts to and from this order in tools/io (one place per format).
//
//   Tet      0,1,2,3        positive when det(v1-v0, v2-v0, v3-v0) > 0
//   Pyramid  base 0,1,2,3, apex 4; the base (0,1,2,3) turns counter-clockwise
//            seen from the apex
//   Prism    bottom 0,1,2, top 3,4,5 (3 above 0, ...); (0,1,2) turns
//            counter-clockwise seen from the top (Gmsh's order; VTK's wedge is
//            (0,2,1,3,5,4) of this)
//   Hex      bottom 0,1,2,3, top 4,5,6,7 (4 above 0, ...); the bottom turns
//            counter-clockwise seen from the top (VTK / Gmsh / MEDIT order)
//
// For the unit cube: 0=(0,0,0) 1=(1,0,0) 2=(1,1,0) 3=(0,1,0) and 4..7 the same
// with z=1. Faces below are listed with outward orientation (right-hand rule)
// for a positive cell.
#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace hexgap {

enum class CellType : std::uint8_t { Tet = 0, Pyramid = 1, Prism = 2, Hex = 3 };
constexpr int kCellTypeCount = 4;

constexpr int vertex_count(CellType t) {
  return t == CellType::Tet ? 4 : t == CellType::Pyramid ? 5 : t == CellType::Prism ? 6 : 8;
}
const char* cell_type_name(CellType t);  // "tet", "pyramid", "prism", "hex"

struct LocalFace {
  int size;              // 3 or 4
  std::array<int, 4> v;  // local vertex indices, outward orientation
};

struct CellTopology {
  int face_count;
  std::array<LocalFace, 6> faces;
  int corner_tet_count;                           // corners checked for orientation
  std::array<std::array<int, 4>, 8> corner_tets;  // positive for a positive cell
};

const CellTopology& topology(CellType t);

}  // namespace hexgap
