#include "io/png_io.hpp"

#include <stb/stb_image_write.h>

#include "core/file_util.hpp"

namespace sketchmimic {

Status WritePng(const std::string& path, int width, int height, const std::vector<unsigned char>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() < static_cast<size_t>(width) * height * 4) {
    return InvalidInput(path + ": no image to write");
  }
  std::string png;
  const auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(append, &png, width, height, 4, rgba.data(), width * 4)) {
    return Internal(path + ": PNG encoding failed");
  }
  return WriteFileAtomic(path, png);
}

}  // namespace sketchmimic
