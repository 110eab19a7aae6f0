// GridLabeller: argument checks and dispatch to the two scans (grid_two_pass.cpp,
// grid_run_scan.cpp).
#include "flockid/grid_labeller.hpp"

#include <cassert>

#include "grid_scan.hpp"

namespace flockid {

int GridLabeller::label(const std::uint8_t* grid, int width, int height, std::int32_t* labels,
                        Connectivity connectivity, GridAlgorithm algorithm,
                        std::vector<ComponentStats>* stats) {
  assert(width >= 0 && height >= 0);
  assert(static_cast<std::int64_t>(width) * height < (std::int64_t{1} << 31));
  if (width <= 0 || height <= 0) {
    if (stats) stats->clear();
    return 0;
  }
  assert(grid != nullptr && labels != nullptr);
  const bool eight = connectivity == Connectivity::Eight;
  detail::ScanBuffers buffers{parent_, row_base_, bits_, counts_, run_start_, run_end_};
  if (algorithm == GridAlgorithm::TwoPass) {
    return stats ? detail::twoPassStats(grid, width, height, labels, eight, buffers, *stats)
                 : detail::twoPassLabels(grid, width, height, labels, eight, buffers);
  }
  return stats ? detail::runScanStats(grid, width, height, labels, eight, buffers, *stats)
               : detail::runScanLabels(grid, width, height, labels, eight, buffers);
}

std::size_t GridLabeller::bufferBytes() const {
  return parent_.capacity() * sizeof(std::int32_t) + row_base_.capacity() * sizeof(std::int32_t) +
         bits_.capacity() * sizeof(std::uint64_t) + counts_.capacity() * sizeof(std::int32_t) +
         (run_start_.capacity() + run_end_.capacity()) * sizeof(std::int32_t);
}

std::vector<std::int32_t> labelGrid(const std::vector<std::uint8_t>& grid, int width, int height,
                                    Connectivity connectivity, int* count) {
  assert(grid.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  std::vector<std::int32_t> labels(grid.size());
  GridLabeller labeller;
  const int k = labeller.label(grid.data(), width, height, labels.data(), connectivity);
  if (count) *count = k;
  return labels;
}

}  // namespace flockid
