#pragma once
// Private to libgeom's sections: the node of each mesh edge a plane crosses.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sartor::geom {

/// A mesh edge by its two vertex indices (either order), as one 64-bit key.
[[nodiscard]] inline std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(a < b ? a : b);
  const auto hi = static_cast<std::uint64_t>(a < b ? b : a);
  return (hi << 32) | lo;
}

/// Edge key → node index, by open addressing in one flat array: a section meets each crossed
/// edge twice (once from each face), and a std::unordered_map spent a heap node on each, the
/// largest share of cutting a level. Numbers nodes in the order their edges are first met, as
/// the map did.
class EdgeNodes {
 public:
  /// Room for about `expected` edges before the table grows.
  explicit EdgeNodes(size_t expected = 256) { resize(capacityFor(expected)); }

  /// The node of the edge and whether it is new; a new edge gets `next`.
  std::pair<int, bool> findOrInsert(std::uint64_t key, int next) {
    if (2 * (size_ + 1) > slots_.size()) {
      std::vector<Slot> old = std::move(slots_);
      resize(2 * old.size());
      for (const Slot& s : old) {
        if (s.key != kEmpty) place(s.key, s.node);
      }
    }
    for (size_t i = home(key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.key == key) return {s.node, false};
      if (s.key == kEmpty) {
        s = {key, next};
        ++size_;
        return {next, true};
      }
    }
  }

 private:
  struct Slot {
    std::uint64_t key;
    int node;
  };
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};  // no edge has two vertices 2³²−1

  static size_t capacityFor(size_t expected) {
    size_t c = 16;
    while (c < 2 * expected) c *= 2;
    return c;
  }
  void resize(size_t capacity) {
    slots_.assign(capacity, Slot{kEmpty, -1});
    size_ = 0;
    mask_ = capacity - 1;
    shift_ = 64;
    for (size_t c = capacity; c > 1; c >>= 1) --shift_;
  }
  // Fibonacci hashing: the product's top bits, which depend on every bit of both vertices.
  [[nodiscard]] size_t home(std::uint64_t key) const { return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_); }
  void place(std::uint64_t key, int node) {
    size_t i = home(key);
    while (slots_[i].key != kEmpty) i = (i + 1) & mask_;
    slots_[i] = {key, node};
    ++size_;
  }

  std::vector<Slot> slots_;
  size_t mask_ = 0;
  int shift_ = 64;
  size_t size_ = 0;
};

}  // namespace sartor::geom
