#include "render/png_writer.h"

#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace mw::render {
namespace {

void appendBytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
}

} // namespace

std::string encodePng(int width, int height, const uint8_t* rgba) {
  std::string png;
  if (!stbi_write_png_to_func(appendBytes, &png, width, height, 4, rgba, width * 4)) png.clear();
  return png;
}

Status writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != size_t(width) * size_t(height) * 4)
    return Status::badInput("writePng: " + std::to_string(rgba.size()) + " bytes do not make a " +
                            std::to_string(width) + "x" + std::to_string(height) + " RGBA image");
  const std::string bytes = encodePng(width, height, rgba.data());
  if (bytes.empty())
    return Status::error(ErrorKind::Internal, "cannot encode '" + path + "' as PNG (stb_image_write failed)");
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Status::error(ErrorKind::Io, "cannot write '" + path + "': " + std::strerror(errno));
  const size_t written = std::fwrite(bytes.data(), 1, bytes.size(), f);
  const bool closed = std::fclose(f) == 0;
  if (written != bytes.size() || !closed)
    return Status::error(ErrorKind::Io, "cannot write '" + path + "': " + std::strerror(errno));
  return Status::ok();
}

} // namespace mw::render
