#pragma once
// Helpers of the render tests: PNG files read back through cairo (the same library, but its
// PNG reader, not our writer), colour comparisons, and scratch folders.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace macromd::testing {

struct PngImage {
  bool ok = false;
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  // 0xffRRGGBB, row-major
  [[nodiscard]] std::uint32_t at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * width + x];
  }
};

inline PngImage read_png(const std::string& path) {
  PngImage image;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    image.ok = true;
    image.width = cairo_image_surface_get_width(s);
    image.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x)
        image.pixels.push_back(0xff000000u |
                               reinterpret_cast<const std::uint32_t*>(data + y * stride)[x]);
  }
  cairo_surface_destroy(s);
  return image;
}

inline int channel(std::uint32_t c, int k) { return static_cast<int>((c >> (16 - 8 * k)) & 0xff); }

// Largest difference of one channel between two colours.
inline int color_difference(std::uint32_t a, std::uint32_t b) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(channel(a, k) - channel(b, k)));
  return d;
}

inline std::string hex(std::uint32_t c) {
  char text[16];
  std::snprintf(text, sizeof text, "#%06x", c & 0xffffffu);
  return text;
}

// A fresh folder under the system's temporary directory, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("macromd_render_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" +
             info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace macromd::testing
