// Sorted vertex tuples used as hash keys for faces and edges (combinatorial only).
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>

#include "kernel/vec3.h"

namespace hexgap {

// A face or edge key: up to 4 sorted vertex ids, unused slots kNone.
struct FaceKey {
  std::array<Index, 4> v{kNone, kNone, kNone, kNone};
  bool operator==(const FaceKey& o) const { return v == o.v; }
  bool operator<(const FaceKey& o) const { return v < o.v; }
};

template <std::size_t N>
FaceKey make_key(const std::array<Index, N>& ids, int size = static_cast<int>(N)) {
  static_assert(N <= 4, "faces have at most 4 vertices");
  FaceKey k;
  const int n = size < static_cast<int>(N) ? size : static_cast<int>(N);
  for (int i = 0; i < n; ++i) {  // insertion sort of at most 4 ids
    Index x = ids[i];
    int j = i;
    for (; j > 0 && k.v[j - 1] > x; --j) k.v[j] = k.v[j - 1];
    k.v[j] = x;
  }
  return k;
}

// FNV-1a over 64-bit words, the hash of the id-keyed tables (not cryptographic).
constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
inline void fnv1a_mix(std::uint64_t& h, std::uint64_t word) { h = (h ^ word) * 1099511628211ull; }

// The hash of four vertex ids in their order (kNone included).
inline std::size_t hash_ids(const std::array<Index, 4>& ids) {
  std::uint64_t h = kFnvOffset;
  for (Index x : ids) fnv1a_mix(h, static_cast<std::uint32_t>(x));
  return static_cast<std::size_t>(h);
}

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const { return hash_ids(k.v); }
};

}  // namespace hexgap
