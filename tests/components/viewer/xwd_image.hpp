// Reads an X Window Dump (xwd -root) into a BGR cv::Mat: the 100-byte
// big-endian header, the window name, the colormap, then TrueColor pixels (3 or 4 bytes)
// in the dump's byte order, split with its red/green/blue masks.
#ifndef PASILLO_TESTS_COMPONENTS_VIEWER_XWD_IMAGE_HPP
#define PASILLO_TESTS_COMPONENTS_VIEWER_XWD_IMAGE_HPP

#include <opencv2/core.hpp>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace pasillo {
namespace test {

/// The screen in path as BGR, empty when it is not a 24-bit TrueColor XWD file.
inline cv::Mat read_xwd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> b((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
  if (b.size() < 100) return {};
  auto word = [&](size_t i) {
    return static_cast<uint32_t>(b[4 * i]) << 24 | static_cast<uint32_t>(b[4 * i + 1]) << 16 |
           static_cast<uint32_t>(b[4 * i + 2]) << 8 | static_cast<uint32_t>(b[4 * i + 3]);
  };
  const uint32_t header_size = word(0);
  const uint32_t version = word(1);
  const uint32_t width = word(4);
  const uint32_t height = word(5);
  const uint32_t byte_order = word(7);  // 0: LSB first
  const uint32_t bits_per_pixel = word(11);
  const uint32_t bytes_per_line = word(12);
  const uint32_t red_mask = word(14);
  const uint32_t green_mask = word(15);
  const uint32_t blue_mask = word(16);
  const uint32_t ncolors = word(19);
  if (version != 7 || width == 0 || height == 0) return {};
  // Xvfb's depth-24 dumps pack 3 bytes per pixel (lines padded to bytes_per_line).
  const uint32_t bytes_per_pixel = bits_per_pixel / 8;
  if ((bits_per_pixel != 24 && bits_per_pixel != 32) || bytes_per_line < bytes_per_pixel * width) {
    return {};
  }
  const size_t offset = header_size + 12u * ncolors;
  if (b.size() < offset + static_cast<size_t>(bytes_per_line) * height) return {};
  auto channel = [](uint32_t pixel, uint32_t mask) {
    if (mask == 0) return static_cast<uint8_t>(0);
    int shift = 0;
    while (((mask >> shift) & 1u) == 0) ++shift;
    return static_cast<uint8_t>((pixel & mask) >> shift);
  };
  cv::Mat out(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const uint8_t* p = &b[offset + static_cast<size_t>(y) * bytes_per_line + bytes_per_pixel * x];
      uint32_t pixel = 0;
      for (uint32_t k = 0; k < bytes_per_pixel; ++k) {
        const uint32_t byte = byte_order == 0 ? p[k] : p[bytes_per_pixel - 1 - k];
        pixel |= byte << (8 * k);
      }
      out.at<cv::Vec3b>(static_cast<int>(y), static_cast<int>(x)) = cv::Vec3b(
          channel(pixel, blue_mask), channel(pixel, green_mask), channel(pixel, red_mask));
    }
  }
  return out;
}

}  // namespace test
}  // namespace pasillo

#endif  // PASILLO_TESTS_COMPONENTS_VIEWER_XWD_IMAGE_HPP
