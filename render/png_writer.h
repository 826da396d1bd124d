// A minimal PNG encoder (RGBA8, no filtering, stored deflate blocks): screenshots and tests need
// exact, dependency-free output, not small files. Pure CPU code (no GL).
#pragma once

#include "core/base/result.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mw::render {

// The PNG file bytes of a width x height RGBA8 image, rows top first.
std::string encodePng(int width, int height, const uint8_t* rgba);

// Writes the PNG to `path`; fails with an Io status naming the path.
Status writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);

namespace detail {
uint32_t adler32(const uint8_t* data, size_t size, uint32_t adler = 1); // zlib trailer
} // namespace detail

} // namespace mw::render
