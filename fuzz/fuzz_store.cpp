// Bytes drive a sequence of store operations on a small surface (some valid,
// most refused); after each the surface must be a closed oriented 2-manifold;
// rollback must restore the starting store exactly.
#include "fuzz/fuzz_target.h"
#include "robust/mesh_store.h"

namespace {
hexgap::PolySurface cube() {
  hexgap::PolySurface s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int q[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : q) s.facets.push_back(hexgap::Facet::quad(f[0], f[1], f[2], f[3]));
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexgap;
  MeshStore store(cube());
  const MeshStore start = store;
  const std::size_t mark = store.begin();
  std::size_t pos = 0;
  auto next = [&]() -> unsigned { return pos < size ? data[pos++] : 0u; };
  for (int step = 0; step < 64 && pos < size; ++step) {
    const unsigned op = next() % 6;
    const auto alive = store.alive_facets();
    const FacetId f = alive[next() % alive.size()];
    const auto corners = store.facet(f).corners;
    const int n = static_cast<int>(corners.size());
    switch (op) {
      case 0: {
        int k = static_cast<int>(next() % n);
        Vec3 a = store.vertices()[corners[k]].position, b = store.vertices()[corners[(k + 1) % n]].position;
        double t = (next() % 255 + 1) / 256.0;
        store.split_edge(corners[k], corners[(k + 1) % n], a + t * (b - a));
        break;
      }
      case 1:
        store.split_facet(f, static_cast<int>(next() % n), static_cast<int>(next() % n));
        break;
      case 2: {
        std::vector<std::array<int, 3>> tris;
        int apex = static_cast<int>(next() % n);
        for (int k = 1; k + 1 < n; ++k) tris.push_back({apex, (apex + k) % n, (apex + k + 1) % n});
        if (next() % 8 == 0 && !tris.empty()) tris.back()[2] = static_cast<int>(next() % (n + 1));  // sometimes wrong
        store.triangulate_facet(f, tris);
        break;
      }
      case 3: {
        VertexId v = corners[next() % n];
        auto loop = store.link_loop(v);
        std::vector<std::array<VertexId, 3>> tris;
        for (std::size_t k = 1; k + 1 < loop.size(); ++k) tris.push_back({loop[0], loop[k], loop[k + 1]});
        store.remove_vertex(v, tris);
        break;
      }
      case 4:
        store.flag_facet(f, next() % 2 == 0);
        break;
      default: {  // locks may only name vertices that outlive the transaction
        VertexId v = corners[next() % n];
        if (v < 8) store.lock_vertex(v);
        break;
      }
    }
    FUZZ_REQUIRE(store.manifold_problem().empty());
  }
  store.rollback(mark);
  FUZZ_REQUIRE(store.same_state(start));
  return 0;
}
