// CRC-32 (ISO 3309 / ITU-T V.42, the polynomial 0xEDB88320 reflected): the checksum of PNG chunks
// and of zip (3MF) entries. The table is a constant computed at compile time, so any thread may
// call it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mw {

namespace detail {
constexpr std::array<uint32_t, 256> makeCrc32Table() {
  std::array<uint32_t, 256> t{};
  for (uint32_t n = 0; n < 256; ++n) {
    uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[n] = c;
  }
  return t;
}
inline constexpr std::array<uint32_t, 256> kCrc32Table = makeCrc32Table();
} // namespace detail

// The CRC of `size` bytes; pass the previous result as `crc` to continue over several pieces.
constexpr uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0) {
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) crc = detail::kCrc32Table[(crc ^ data[i]) & 0xFFu] ^ (crc >> 8);
  return ~crc;
}
inline uint32_t crc32(std::string_view bytes, uint32_t crc = 0) {
  return crc32(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), crc);
}

} // namespace mw
