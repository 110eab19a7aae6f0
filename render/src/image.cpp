#include "render/image.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>

namespace render {

namespace {

// For each output index, the source range [first, last] it covers and the weight of every
// source index in it (fractional at both ends), so the 2-D filter is separable.
struct AxisWeights {
  std::vector<int> first;
  std::vector<int> count;
  std::vector<float> weights;  // concatenated per output index
  std::vector<int> offset;
};

AxisWeights axisWeights(int src, int dst) {
  AxisWeights a;
  const double step = static_cast<double>(src) / dst;
  for (int i = 0; i < dst; ++i) {
    const double lo = i * step, hi = (i + 1) * step;
    const int first = static_cast<int>(std::floor(lo));
    const int last = std::min(src - 1, static_cast<int>(std::ceil(hi)) - 1);
    a.first.push_back(first);
    a.count.push_back(last - first + 1);
    a.offset.push_back(static_cast<int>(a.weights.size()));
    for (int s = first; s <= last; ++s) {
      const double w = std::min<double>(hi, s + 1) - std::max<double>(lo, s);
      a.weights.push_back(static_cast<float>(w / step));
    }
  }
  return a;
}

}  // namespace

Image resizeArea(const Image& src, int width, int height) {
  assert(width > 0 && height > 0 && src.width > 0 && src.height > 0);
  const AxisWeights ax = axisWeights(src.width, width);
  const AxisWeights ay = axisWeights(src.height, height);
  // Horizontal pass into floats, then vertical pass into bytes.
  std::vector<float> rows(static_cast<std::size_t>(src.height) * width * 3);
  for (int y = 0; y < src.height; ++y) {
    for (int x = 0; x < width; ++x) {
      float acc[3] = {0, 0, 0};
      for (int k = 0; k < ax.count[x]; ++k) {
        const std::uint8_t* p = src.at(ax.first[x] + k, y);
        const float w = ax.weights[ax.offset[x] + k];
        for (int c = 0; c < 3; ++c) acc[c] += w * p[c];
      }
      float* out = &rows[(static_cast<std::size_t>(y) * width + x) * 3];
      for (int c = 0; c < 3; ++c) out[c] = acc[c];
    }
  }
  Image dst(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float acc[3] = {0, 0, 0};
      for (int k = 0; k < ay.count[y]; ++k) {
        const float* p = &rows[(static_cast<std::size_t>(ay.first[y] + k) * width + x) * 3];
        const float w = ay.weights[ay.offset[y] + k];
        for (int c = 0; c < 3; ++c) acc[c] += w * p[c];
      }
      std::uint8_t* out = dst.at(x, y);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(std::clamp(std::lround(acc[c]), 0L, 255L));
    }
  }
  return dst;
}

void blit(const Image& src, Image& dst, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(dst.width, x + src.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(dst.height, y + src.height); ++row) {
    std::memcpy(dst.at(x0, row), src.at(x0 - x, row - y), static_cast<std::size_t>(x1 - x0) * 3);
  }
}

}  // namespace render
