// PNG files of RGBA8 images (screenshots, tests), compressed by stb_image_write (Debian's
// libstb: per-row filters and deflate, so a 1400x860 screenshot takes a few hundred kB, not the
// 4.8 MB of stored pixels). Pure CPU code (no GL).
#pragma once

#include "core/base/result.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mw::render {

// The PNG file bytes of a width x height RGBA8 image, rows top first; empty if encoding failed.
std::string encodePng(int width, int height, const uint8_t* rgba);

// Writes the PNG to `path`; fails with an Io status naming the path.
Status writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);

} // namespace mw::render
