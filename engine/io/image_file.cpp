// <glint/image_io.h>: the public entry points, over io/image_io.h's writers. Formats other than
// PNG go through io/image_io.h's write_image, so a format added there is reachable here too.
#include <glint/image_io.h>

#include "io/image_io.h"

#include <cctype>
#include <string>

namespace glint {
namespace {

bool is_png(const std::filesystem::path& path) {
    std::string e = path.extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e == ".png";
}

} // namespace

Status write_image(const std::filesystem::path& path, const ImageF& image, const ImageWriteOptions& options) {
    if (is_png(path)) return write_png(path, to_image8(image, options.srgb), options.png_compression);
    return write_image(path, image, options.srgb);
}

Status write_image(const std::filesystem::path& path, const Image8& image, const ImageWriteOptions& options) {
    if (is_png(path)) return write_png(path, image, options.png_compression); // as rendered, no conversion
    return write_image(path, to_imagef(image), false);
}

} // namespace glint
