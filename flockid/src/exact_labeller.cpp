// Radius-graph components with a uniform cell grid and union-find.
//
// Cells are a little larger than the range R, so every pair at distance <= R lies in the
// same or in 8-adjacent cells, and each cell is compared with itself and its forward half
// stencil (E, SW, S, SE). Points are counting-sorted into cell order first: the comparisons
// then walk flat arrays in memory order, which is what makes 10^6 points fit in tens of ms.
#include "exact_labeller.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "union_find.hpp"

namespace flockid {
namespace {

// Maps coordinates to integer cells: cell = floor((p*scale - origin*scale) * inv).
struct CellMap {
  double scale = 1.0;
  double origin_x = 0.0, origin_y = 0.0;  // already multiplied by scale
  double inv = 0.0;                        // 1 / scaled cell size; 0 puts everything in cell 0
  std::int64_t width = 1, height = 1;      // cells spanned by the bounding box
};

// Chooses the cell size. Rounding in (x - origin) * inv has an absolute error of a few ulps
// of the cell coordinate q; a cell of R * (1 + a) with a >= 2^-44 * extent / R keeps the
// computed coordinates of any two neighbours (true |dx| <= R, plus the rounding of dx
// itself) less than one cell apart, so they can only land in the same or adjacent cells.
// It also bounds q by 2^44, so cell coordinates always fit int64.
CellMap chooseCells(std::span<const Vec2> points, double range) {
  double min_x = points[0].x, max_x = min_x, min_y = points[0].y, max_y = min_y;
  for (const Vec2& p : points) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  CellMap map;
  // Halving is exact and keeps extents such as 1e308 - (-1e308) finite.
  if (!std::isfinite(max_x - min_x) || !std::isfinite(max_y - min_y)) map.scale = 0.5;
  map.origin_x = min_x * map.scale;
  map.origin_y = min_y * map.scale;
  const double extent_x = max_x * map.scale - map.origin_x;
  const double extent_y = max_y * map.scale - map.origin_y;
  const double scaled_range = range * map.scale;
  const double margin = std::max(0x1.0p-16, 0x1.0p-44 * std::max(extent_x, extent_y) / scaled_range);
  const double inv = 1.0 / (scaled_range * (1.0 + margin));
  const double qx = extent_x * inv, qy = extent_y * inv;
  if (!(std::isfinite(inv) && std::isfinite(qx) && std::isfinite(qy) && qx <= 0x1.0p46 &&
        qy <= 0x1.0p46)) {
    // Degenerate range (subnormal): one cell holds everything; still exact, just slow.
    map.inv = 0.0;
    return map;
  }
  map.inv = inv;
  map.width = static_cast<std::int64_t>(qx) + 1;
  map.height = static_cast<std::int64_t>(qy) + 1;
  return map;
}

inline std::int64_t cellX(const CellMap& m, const Vec2& p) {
  return static_cast<std::int64_t>((p.x * m.scale - m.origin_x) * m.inv);
}
inline std::int64_t cellY(const CellMap& m, const Vec2& p) {
  return static_cast<std::int64_t>((p.y * m.scale - m.origin_y) * m.inv);
}

// Joins root `rp` (the current root of point p) with q's set; returns p's new root. The
// smaller root wins, so the root of every set is its first sorted position.
inline std::int32_t link(std::int32_t* parent, std::int32_t rp, std::int32_t q) {
  const std::int32_t rq = detail::findRoot(parent, q);
  if (rq == rp) return rp;
  if (rq < rp) {
    parent[rp] = rq;
    return rq;
  }
  parent[rq] = rp;
  return rp;
}

// Joins every neighbour pair (p, q) with p in [b, e) and q in [qb, qe), q > p.
inline void joinRanges(const Vec2* pts, std::int32_t* parent, std::int32_t b, std::int32_t e,
                       std::int32_t qb, std::int32_t qe, double range2) {
  for (std::int32_t p = b; p < e; ++p) {
    const Vec2 a = pts[p];
    std::int32_t rp = -1;
    for (std::int32_t q = std::max(qb, p + 1); q < qe; ++q) {
      const double dx = a.x - pts[q].x;
      const double dy = a.y - pts[q].y;
      if (dx * dx + dy * dy <= range2) {
        if (rp < 0) rp = detail::findRoot(parent, p);
        rp = link(parent, rp, q);
      }
    }
  }
}

}  // namespace

void ExactLabeller::sortIntoCells(std::span<const Vec2> points, std::size_t cells) {
  const std::size_t n = points.size();
  // Counting sort: after the scatter, cell c holds sorted positions [start_[c], start_[c+1]).
  start_.assign(cells + 2, 0);
  for (std::size_t i = 0; i < n; ++i) ++start_[cell_of_[i] + 2];
  for (std::size_t c = 2; c < cells + 2; ++c) start_[c] += start_[c - 1];
  sorted_.resize(n);
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto pos = static_cast<std::size_t>(start_[cell_of_[i] + 1]++);
    sorted_[pos] = points[i];
    order_[pos] = static_cast<std::int32_t>(i);
  }
  parent_.resize(n);
  for (std::size_t i = 0; i < n; ++i) parent_[i] = static_cast<std::int32_t>(i);
}

void ExactLabeller::joinDense(std::int64_t width, std::int64_t height, double range2) {
  const Vec2* pts = sorted_.data();
  std::int32_t* parent = parent_.data();
  const std::int32_t* start = start_.data();
  for (std::int64_t cy = 0; cy < height; ++cy) {
    for (std::int64_t cx = 0; cx < width; ++cx) {
      const std::int64_t c = cy * width + cx;
      const std::int32_t b = start[c], e = start[c + 1];
      if (b == e) continue;
      // The cell itself and its east neighbour are contiguous in sorted order.
      const std::int32_t east_end = cx + 1 < width ? start[c + 2] : e;
      joinRanges(pts, parent, b, e, b, east_end, range2);
      // So are the three cells of the next row (SW, S, SE).
      if (cy + 1 < height) {
        const std::int64_t lo = c + width - (cx > 0 ? 1 : 0);
        const std::int64_t hi = c + width + (cx + 1 < width ? 2 : 1);
        joinRanges(pts, parent, b, e, start[lo], start[hi], range2);
      }
    }
  }
}

void ExactLabeller::joinSparse(double range2) {
  const Vec2* pts = sorted_.data();
  std::int32_t* parent = parent_.data();
  const std::int32_t* start = start_.data();
  const auto cells = static_cast<std::int32_t>(hash_.size());
  for (std::int32_t c = 0; c < cells; ++c) {
    const std::int32_t b = start[c], e = start[c + 1];
    const std::int64_t x = hash_.x(c), y = hash_.y(c);
    joinRanges(pts, parent, b, e, b, e, range2);
    const std::int64_t dx[4] = {1, -1, 0, 1};
    const std::int64_t dy[4] = {0, 1, 1, 1};
    for (int k = 0; k < 4; ++k) {
      const std::int32_t other = hash_.find(x + dx[k], y + dy[k]);
      if (other < 0) continue;
      // Ids are not spatially ordered here, so compare whole ranges (no q > p shortcut).
      for (std::int32_t p = b; p < e; ++p) {
        for (std::int32_t q = start[other]; q < start[other + 1]; ++q) {
          const double ddx = pts[p].x - pts[q].x;
          const double ddy = pts[p].y - pts[q].y;
          if (ddx * ddx + ddy * ddy <= range2) detail::unite(parent, p, q);
        }
      }
    }
  }
}

std::int32_t ExactLabeller::label(std::span<const Vec2> points, double range,
                                  std::span<std::int32_t> labels, CellIndex index) {
  assert(labels.size() == points.size());
  assert(range > 0.0 && std::isfinite(range));
  assert(points.size() < (std::size_t{1} << 30));
  const std::size_t n = points.size();
  if (n == 0) {
    last_index_ = index == CellIndex::Sparse ? CellIndex::Sparse : CellIndex::Dense;
    cell_of_.clear();
    start_.clear();
    sorted_.clear();
    order_.clear();
    parent_.clear();
    first_.clear();
    return 0;
  }
  const CellMap map = chooseCells(points, range);
  const double range2 = range * range;
  const double dense_cells = static_cast<double>(map.width) * static_cast<double>(map.height);
  const bool dense = index == CellIndex::Dense ||
                     (index == CellIndex::Auto && dense_cells <= 4.0 * static_cast<double>(n) + 1024.0);
  cell_of_.resize(n);
  if (dense) {
    assert(dense_cells < 2147483647.0);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of_[i] = static_cast<std::uint32_t>(cellY(map, points[i]) * map.width + cellX(map, points[i]));
    }
    sortIntoCells(points, static_cast<std::size_t>(dense_cells));
    joinDense(map.width, map.height, range2);
  } else {
    hash_.reset(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of_[i] = static_cast<std::uint32_t>(hash_.insert(cellX(map, points[i]), cellY(map, points[i])));
    }
    sortIntoCells(points, hash_.size());
    joinSparse(range2);
  }
  last_index_ = dense ? CellIndex::Dense : CellIndex::Sparse;

  return canonicalLabels(labels);
}

std::size_t ExactLabeller::lastWorkBytes() const {
  const std::size_t per_point = cell_of_.size() * sizeof(std::uint32_t) + sorted_.size() * sizeof(Vec2) +
                                (order_.size() + parent_.size() + first_.size()) * sizeof(std::int32_t);
  const std::size_t cells = start_.size() * sizeof(std::int32_t) +
                            (last_index_ == CellIndex::Sparse ? hash_.bytes() : 0);
  return per_point + cells;
}

std::int32_t ExactLabeller::canonicalLabels(std::span<std::int32_t> labels) {
  // Everything here walks sorted order (spatially local) except one scatter into `labels`
  // and K writes for the K components: no dependent random reads per point.
  const std::size_t n = labels.size();
  std::int32_t* parent = parent_.data();
  first_.resize(n);  // per root: smallest input index of its set, later its canonical id
  // Roots are each set's smallest sorted position, so one forward pass flattens the forest.
  for (std::size_t pos = 0; pos < n; ++pos) {
    const std::int32_t up = parent[pos];
    if (up == static_cast<std::int32_t>(pos)) {
      first_[pos] = order_[pos];
    } else {
      const std::int32_t root = parent[up];
      parent[pos] = root;
      first_[static_cast<std::size_t>(root)] = std::min(first_[static_cast<std::size_t>(root)], order_[pos]);
    }
  }
  // Number the roots in order of their first input point, using `labels` as the marks.
  std::fill(labels.begin(), labels.end(), -1);
  for (std::size_t pos = 0; pos < n; ++pos) {
    if (parent[pos] == static_cast<std::int32_t>(pos)) labels[static_cast<std::size_t>(first_[pos])] = static_cast<std::int32_t>(pos);
  }
  std::int32_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (labels[i] >= 0) first_[static_cast<std::size_t>(labels[i])] = count++;
  }
  for (std::size_t pos = 0; pos < n; ++pos) {
    labels[static_cast<std::size_t>(order_[pos])] = first_[static_cast<std::size_t>(parent[pos])];
  }
  return count;
}

}  // namespace flockid
