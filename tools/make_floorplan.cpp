// Writes scenarios/maps/floorplan.png (see floorplan.hpp).
// Build and run: cmake --build build --target make_floorplan &&
//                ./build/tests/sim/make_floorplan scenarios/maps/floorplan.png
#include <png.h>

#include <cstdio>
#include <vector>

#include "floorplan.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_floorplan OUT.png\n");
    return 2;
  }
  const std::vector<std::uint8_t> grey = herdsim::tools::floorplanPixels();
  const int n = herdsim::tools::kFloorplanSize;
  std::FILE* file = std::fopen(argv[1], "wb");
  if (file == nullptr) {
    std::perror(argv[1]);
    return 1;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    std::fprintf(stderr, "%s: PNG write failed\n", argv[1]);
    std::fclose(file);
    return 1;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, n, n, 8, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int row = 0; row < n; ++row) {
    png_write_row(png, const_cast<png_bytep>(grey.data() + static_cast<std::size_t>(row) * n));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file) != 0) {
    std::perror(argv[1]);
    return 1;
  }
  return 0;
}
