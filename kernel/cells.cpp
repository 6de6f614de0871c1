#include "kernel/cells.h"

namespace hexgap {

const char* cell_type_name(CellType t) {
  switch (t) {
    case CellType::Tet:
      return "tet";
    case CellType::Pyramid:
      return "pyramid";
    case CellType::Prism:
      return "prism";
    case CellType::Hex:
      return "hex";
  }
  return "?";
}

namespace {
// Tables derived for the reference cells documented in cells.h (unit cube,
// unit prism, pyramid with apex above the base centre); tests/kernel_cells_test
// re-derives every orientation with orient3d.
const CellTopology kTet = {
    4, {{{3, {1, 2, 3, -1}}, {3, {0, 3, 2, -1}}, {3, {0, 1, 3, -1}}, {3, {0, 2, 1, -1}}}}, 1, {{{0, 1, 2, 3}}}};

const CellTopology kPyramid = {
    5,
    {{{4, {0, 3, 2, 1}}, {3, {0, 1, 4, -1}}, {3, {1, 2, 4, -1}}, {3, {2, 3, 4, -1}}, {3, {3, 0, 4, -1}}}},
    4,
    {{{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4}}}};

const CellTopology kPrism = {
    5,
    {{{3, {0, 2, 1, -1}}, {3, {3, 4, 5, -1}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}}, {4, {2, 0, 3, 5}}}},
    6,
    {{{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5}, {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}}}};

const CellTopology kHex = {
    6,
    {{{4, {0, 3, 2, 1}},
      {4, {4, 5, 6, 7}},
      {4, {0, 1, 5, 4}},
      {4, {1, 2, 6, 5}},
      {4, {2, 3, 7, 6}},
      {4, {3, 0, 4, 7}}}},
    8,
    {{{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7}, {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}}}};
}  // namespace

const CellTopology& topology(CellType t) {
  switch (t) {
    case CellType::Tet:
      return kTet;
    case CellType::Pyramid:
      return kPyramid;
    case CellType::Prism:
      return kPrism;
    case CellType::Hex:
      return kHex;
  }
  return kTet;
}

}  // namespace hexgap
