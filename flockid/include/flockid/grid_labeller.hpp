#pragma once
// Connected-components labelling of binary grids.
//
// The classical method is Rosenfeld & Pfaltz's two-pass scan: the first pass gives each
// occupied pixel a provisional label taken from its already-scanned neighbours and records
// label equivalences in a union-find forest; the second pass replaces every provisional
// label by its resolved, canonical one.

#include <cstdint>
#include <vector>

#include "flockid/types.hpp"

namespace flockid {

/// Scan strategy of the first pass. Both give identical (canonical) labels.
enum class GridAlgorithm {
  TwoPass,  ///< Rosenfeld–Pfaltz pixel scan with union-find: the study's method.
  Fast,     ///< The fastest verified scan this library has (see grid_labeller.cpp).
};

/// Per-component statistics, indexed by label - 1.
struct ComponentStats {
  std::int64_t size = 0;  ///< occupied pixels
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;  ///< inclusive bounding box, pixels
  double centroid_x = 0.0, centroid_y = 0.0;       ///< mean pixel coordinate
};

/// A reusable labeller: keeps its work buffers between calls so that repeated labelling
/// does not pay for fresh memory (first-touch page faults dominate on large grids).
class GridLabeller {
 public:
  /// Labels `grid` (row-major, width*height bytes, non-zero = occupied) into `labels`
  /// (width*height int32). Background is 0; components are 1..K in raster order of their
  /// first pixel. Returns K. When `stats` is non-null it is resized to K and filled.
  int label(const std::uint8_t* grid, int width, int height, std::int32_t* labels,
            Connectivity connectivity = Connectivity::Eight,
            GridAlgorithm algorithm = GridAlgorithm::Fast,
            std::vector<ComponentStats>* stats = nullptr);

 private:
  std::vector<std::int32_t> parent_;  // union-find forest over provisional labels
};

/// Convenience wrapper: labels into a fresh vector (allocates; prefer GridLabeller in loops).
std::vector<std::int32_t> labelGrid(const std::vector<std::uint8_t>& grid, int width,
                                    int height, Connectivity connectivity = Connectivity::Eight,
                                    int* count = nullptr);

}  // namespace flockid
