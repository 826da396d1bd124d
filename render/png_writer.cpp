#include "render/png_writer.h"

#include "core/base/crc32.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace mw::render {
namespace detail {

uint32_t adler32(const uint8_t* data, size_t size, uint32_t adler) {
  uint32_t a = adler & 0xFFFF, b = adler >> 16;
  constexpr uint32_t kMod = 65521;
  while (size > 0) {
    const size_t n = size < 5552 ? size : 5552; // largest run before b can overflow 32 bits
    for (size_t i = 0; i < n; ++i) {
      a += data[i];
      b += a;
    }
    a %= kMod;
    b %= kMod;
    data += n;
    size -= n;
  }
  return (b << 16) | a;
}

} // namespace detail

namespace {

void putU32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(char((v >> shift) & 0xFF));
}

void putChunk(std::string& out, const char type[4], const std::string& data) {
  putU32(out, uint32_t(data.size()));
  const size_t start = out.size();
  out.append(type, 4);
  out += data;
  putU32(out, crc32(reinterpret_cast<const uint8_t*>(out.data() + start), out.size() - start));
}

} // namespace

std::string encodePng(int width, int height, const uint8_t* rgba) {
  MW_ASSERT(width > 0 && height > 0 && rgba != nullptr, "encodePng needs a positive size and pixels");
  // Scanlines, each with filter byte 0 (none).
  const size_t row = size_t(width) * 4;
  std::string raw;
  raw.reserve((row + 1) * size_t(height));
  for (int y = 0; y < height; ++y) {
    raw.push_back('\0');
    raw.append(reinterpret_cast<const char*>(rgba + size_t(y) * row), row);
  }

  // zlib stream of stored deflate blocks (at most 65535 bytes each).
  std::string z;
  z.reserve(raw.size() + raw.size() / 65535 * 5 + 16);
  z.push_back(char(0x78)); // CM 8 (deflate), 32K window
  z.push_back(char(0x01)); // no preset dictionary, fastest; (0x7801 % 31 == 0)
  size_t pos = 0;
  do {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    const bool last = pos + n == raw.size();
    z.push_back(char(last ? 1 : 0)); // BFINAL, BTYPE = 00 (stored)
    z.push_back(char(n & 0xFF));
    z.push_back(char(n >> 8));
    z.push_back(char(~n & 0xFF));
    z.push_back(char((~n >> 8) & 0xFF));
    z.append(raw, pos, n);
    pos += n;
  } while (pos < raw.size());
  putU32(z, detail::adler32(reinterpret_cast<const uint8_t*>(raw.data()), raw.size()));

  std::string ihdr;
  putU32(ihdr, uint32_t(width));
  putU32(ihdr, uint32_t(height));
  ihdr.push_back(char(8)); // bit depth
  ihdr.push_back(char(6)); // colour type: RGBA
  ihdr.push_back(char(0)); // compression: deflate
  ihdr.push_back(char(0)); // filter method 0
  ihdr.push_back(char(0)); // no interlace

  std::string png("\x89PNG\r\n\x1a\n", 8);
  putChunk(png, "IHDR", ihdr);
  putChunk(png, "IDAT", z);
  putChunk(png, "IEND", std::string());
  return png;
}

Status writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != size_t(width) * size_t(height) * 4)
    return Status::badInput("writePng: " + std::to_string(rgba.size()) + " bytes do not make a " +
                            std::to_string(width) + "x" + std::to_string(height) + " RGBA image");
  const std::string bytes = encodePng(width, height, rgba.data());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Status::error(ErrorKind::Io, "cannot write '" + path + "': " + std::strerror(errno));
  const size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
  const bool closed = std::fclose(f) == 0;
  if (written != bytes.size() || !closed)
    return Status::error(ErrorKind::Io, "cannot write '" + path + "': " + std::strerror(errno));
  return Status::ok();
}

} // namespace mw::render
