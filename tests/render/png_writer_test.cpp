#include "render/png_writer.h"

#include <catch2/catch.hpp>
#include <stb_image.h>

#include <cstdint>
#include <vector>

using namespace mw;

namespace {
// Decodes with stb_image (a second, independent reader of the PNG format).
std::vector<uint8_t> decode(const std::string& png, int& w, int& h) {
  int comp = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()),
                                            int(png.size()), &w, &h, &comp, 4);
  REQUIRE(px != nullptr);
  std::vector<uint8_t> out(px, px + size_t(w) * size_t(h) * 4);
  stbi_image_free(px);
  return out;
}
} // namespace

TEST_CASE("PNG round trip: every pixel and the alpha come back", "[render][png]") {
  const int w = 67, h = 41; // odd sizes: no row padding assumptions
  std::vector<uint8_t> rgba(size_t(w) * h * 4);
  uint32_t s = 12345;
  for (size_t i = 0; i < rgba.size(); ++i) {
    s = s * 1664525u + 1013904223u;
    rgba[i] = uint8_t((i % 4 == 3) ? (i / 4) % 256 : (s >> 24)); // noise, and an alpha ramp
  }
  const std::string png = render::encodePng(w, h, rgba.data());
  REQUIRE(png.size() > 8);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0);
  int dw = 0, dh = 0;
  const auto back = decode(png, dw, dh);
  CHECK(dw == w);
  CHECK(dh == h);
  CHECK(back == rgba);
}

TEST_CASE("PNG of a screenshot-sized flat image is compressed", "[render][png]") {
  // The old writer stored pixels uncompressed: 1400 x 860 x 4 bytes = 4.8 MB, whatever the image.
  const int w = 1400, h = 860;
  std::vector<uint8_t> rgba(size_t(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &rgba[(size_t(y) * w + x) * 4];
      const bool panel = x < 280 || x > 1120;
      p[0] = panel ? 40 : uint8_t(60 + y / 8);
      p[1] = panel ? 42 : uint8_t(70 + y / 8);
      p[2] = panel ? 48 : uint8_t(90 + y / 10);
      p[3] = 255;
    }
  const std::string png = render::encodePng(w, h, rgba.data());
  CHECK(png.size() < rgba.size() / 50);
  int dw = 0, dh = 0;
  CHECK(decode(png, dw, dh) == rgba);
}

TEST_CASE("writePng: a wrong buffer size and an unwritable path are errors naming them", "[render][png]") {
  std::vector<uint8_t> rgba(4 * 4 * 4, 200);
  const Status size = render::writePng("/tmp/never.png", 5, 4, rgba);
  REQUIRE(!size.isOk());
  CHECK_THAT(size.message(), Catch::Contains("5x4"));
  const Status dir = render::writePng("/nonexistent-dir/shot.png", 4, 4, rgba);
  REQUIRE(!dir.isOk());
  CHECK(dir.kind() == ErrorKind::Io);
  CHECK_THAT(dir.message(), Catch::Contains("/nonexistent-dir/shot.png"));
}
