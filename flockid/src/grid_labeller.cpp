// Two-pass connected-components labelling (Rosenfeld & Pfaltz 1966) with union-find.
#include "flockid/grid_labeller.hpp"

#include <algorithm>
#include <cstddef>

namespace flockid {
namespace {

// Union-find over provisional labels. The smaller label is always kept as the root, so
// each set's root is the label created at the component's first pixel in raster order.
inline std::int32_t findRoot(std::int32_t* parent, std::int32_t i) {
  std::int32_t root = i;
  while (parent[root] != root) root = parent[root];
  // Path compression: point every label on the way straight at the root.
  while (parent[i] != root) {
    const std::int32_t next = parent[i];
    parent[i] = root;
    i = next;
  }
  return root;
}

inline std::int32_t unite(std::int32_t* parent, std::int32_t a, std::int32_t b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a < b) {
    parent[b] = a;
    return a;
  }
  parent[a] = b;
  return b;
}

}  // namespace

int GridLabeller::label(const std::uint8_t* grid, int width, int height, std::int32_t* labels,
                        Connectivity connectivity, GridAlgorithm /*algorithm*/,
                        std::vector<ComponentStats>* stats) {
  if (width <= 0 || height <= 0) {
    if (stats) stats->clear();
    return 0;
  }
  const bool eight = connectivity == Connectivity::Eight;
  // Worst case of provisional labels: one per pixel of a chessboard-like pattern.
  const std::size_t max_labels =
      static_cast<std::size_t>((width + 1) / 2) * static_cast<std::size_t>((height + 1) / 2) * 2 + 1;
  if (parent_.size() < max_labels) parent_.resize(max_labels);
  std::int32_t* parent = parent_.data();
  std::int32_t next = 1;
  parent[0] = 0;

  // First pass: provisional labels from the already-scanned neighbours W, NW, N, NE.
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = grid + static_cast<std::ptrdiff_t>(y) * width;
    std::int32_t* out = labels + static_cast<std::ptrdiff_t>(y) * width;
    const std::int32_t* up = out - width;
    for (int x = 0; x < width; ++x) {
      if (!row[x]) {
        out[x] = 0;
        continue;
      }
      std::int32_t l = 0;
      auto take = [&](std::int32_t n) {
        if (n == 0) return;
        l = l == 0 ? findRoot(parent, n) : unite(parent, l, n);
      };
      if (x > 0) take(out[x - 1]);
      if (y > 0) {
        take(up[x]);
        if (eight) {
          if (x > 0) take(up[x - 1]);
          if (x + 1 < width) take(up[x + 1]);
        }
      }
      if (l == 0) {
        l = next;
        parent[next] = next;
        ++next;
      }
      out[x] = l;
    }
  }

  // Resolve equivalences: roots, in creation (= raster) order, become 1..K.
  int count = 0;
  for (std::int32_t i = 1; i < next; ++i) {
    parent[i] = parent[i] == i ? ++count : parent[parent[i]];
  }

  // Second pass: replace provisional labels by canonical ones.
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  for (std::size_t i = 0; i < n; ++i) labels[i] = parent[labels[i]];

  if (stats) {
    stats->assign(static_cast<std::size_t>(count), ComponentStats{});
    for (auto& s : *stats) {
      s.min_x = width;
      s.min_y = height;
      s.max_x = -1;
      s.max_y = -1;
    }
    for (int y = 0; y < height; ++y) {
      const std::int32_t* row = labels + static_cast<std::ptrdiff_t>(y) * width;
      for (int x = 0; x < width; ++x) {
        if (!row[x]) continue;
        ComponentStats& s = (*stats)[static_cast<std::size_t>(row[x] - 1)];
        ++s.size;
        s.min_x = std::min(s.min_x, x);
        s.max_x = std::max(s.max_x, x);
        s.min_y = std::min(s.min_y, y);
        s.max_y = std::max(s.max_y, y);
        s.centroid_x += x;
        s.centroid_y += y;
      }
    }
    for (auto& s : *stats) {
      s.centroid_x /= static_cast<double>(s.size);
      s.centroid_y /= static_cast<double>(s.size);
    }
  }
  return count;
}

std::vector<std::int32_t> labelGrid(const std::vector<std::uint8_t>& grid, int width, int height,
                                    Connectivity connectivity, int* count) {
  std::vector<std::int32_t> labels(grid.size());
  GridLabeller labeller;
  const int k = labeller.label(grid.data(), width, height, labels.data(), connectivity);
  if (count) *count = k;
  return labels;
}

}  // namespace flockid
