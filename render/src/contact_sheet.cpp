#include "render/contact_sheet.hpp"

#include <algorithm>
#include <cmath>

#include "render/palette.hpp"
#include "render/png_io.hpp"

namespace render {

std::vector<std::int64_t> evenlySpaced(std::int64_t total, int count) {
  std::vector<std::int64_t> out;
  if (total <= 0 || count <= 0) return out;
  const std::int64_t n = std::min<std::int64_t>(total, count);
  if (n == 1) return {0};
  for (std::int64_t k = 0; k < n; ++k) {
    // Rounded k*(total-1)/(n-1); distinct because the step is at least 1.
    out.push_back((k * (total - 1) * 2 + (n - 1)) / (2 * (n - 1)));
  }
  return out;
}

Image contactSheet(const std::vector<Image>& frames, const ContactSheetOptions& options) {
  if (frames.empty()) return {};
  const int count = static_cast<int>(frames.size());
  const int columns = std::min(options.columns, count);
  const int rows = (count + columns - 1) / columns;
  const Image& first = frames.front();
  const int cell_w = std::min(first.width, options.cell_width);
  const int cell_h = std::max(1, static_cast<int>(std::lround(static_cast<double>(first.height) * cell_w / first.width)));
  const int gap = options.gap;
  Image sheet(columns * cell_w + (columns + 1) * gap, rows * cell_h + (rows + 1) * gap);
  for (std::size_t i = 0; i < sheet.rgb.size(); i += 3) {
    sheet.rgb[i] = kOutside.r;
    sheet.rgb[i + 1] = kOutside.g;
    sheet.rgb[i + 2] = kOutside.b;
  }
  for (int i = 0; i < count; ++i) {
    const Image cell = resizeArea(frames[i], cell_w, cell_h);
    blit(cell, sheet, gap + (i % columns) * (cell_w + gap), gap + (i / columns) * (cell_h + gap));
  }
  return sheet;
}

void writeContactSheet(const std::vector<std::filesystem::path>& frame_files, const std::filesystem::path& out,
                       const ContactSheetOptions& options) {
  if (frame_files.empty()) return;
  std::vector<Image> frames;
  for (std::int64_t index : evenlySpaced(static_cast<std::int64_t>(frame_files.size()), options.columns * options.rows))
    frames.push_back(readPng(frame_files[static_cast<std::size_t>(index)]));
  writePng(out, contactSheet(frames, options), PngOptions{3, false});
}

}  // namespace render
