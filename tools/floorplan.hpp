#pragma once
// The floor plan of scenarios/obstacles-bitmap.yaml, drawn from a few rectangles so that the
// image (scenarios/maps/floorplan.png) is reproducible: tools/make_floorplan.cpp writes it and
// a test checks the committed file against this function.

#include <cstdint>
#include <vector>

namespace herdsim::tools {

/// Width and height of the floor plan, pixels (0.1 m per pixel: the whole 40 x 40 m arena).
inline constexpr int kFloorplanSize = 400;
/// Metres per pixel of the floor plan.
inline constexpr double kFloorplanMetresPerPixel = 0.1;

/// Grey pixels, row 0 at the top (y = 40 m): 255 floor, 0 wall. A fence across the middle
/// (y 19.8..20.2 m) with a 10 m gateway (x 15..25 m), and three square pillars of 1 m.
inline std::vector<std::uint8_t> floorplanPixels() {
  const int n = kFloorplanSize;
  const double mpp = kFloorplanMetresPerPixel;
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(n) * n, 255);
  // Fill every pixel whose centre lies in [x0, x1] x [y0, y1] (metres, y up).
  const auto fill = [&](double x0, double y0, double x1, double y1) {
    for (int row = 0; row < n; ++row) {
      const double y = (n - row - 0.5) * mpp;
      if (y < y0 || y > y1) continue;
      for (int col = 0; col < n; ++col) {
        const double x = (col + 0.5) * mpp;
        if (x >= x0 && x <= x1) grey[static_cast<std::size_t>(row) * n + col] = 0;
      }
    }
  };
  fill(0.0, 19.8, 15.0, 20.2);
  fill(25.0, 19.8, 40.0, 20.2);
  fill(7.5, 29.5, 8.5, 30.5);
  fill(31.5, 29.5, 32.5, 30.5);
  fill(19.5, 11.5, 20.5, 12.5);
  return grey;
}

}  // namespace herdsim::tools
