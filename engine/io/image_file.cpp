// <glint/image_io.h>'s 8-bit write_image, over io/image_io.h's writers (the float one, read_image
// and read_image_text are io/image_io.cpp's own).
#include <glint/image_io.h>

#include "io/image_io.h"

namespace glint {

Status write_image(const std::filesystem::path& path, const Image8& image, const ImageWriteOptions& options) {
    Result<ImageFormat> format = image_format_for(path);
    if (!format) return input_error("cannot write " + format.error().message);
    if (*format == ImageFormat::png && options.png_depth == 8 && !options.premultiplied)
        return write_png(path, image, options.png_compression, options.text); // as rendered, no conversion
    ImageWriteOptions as_values = options;                                    // the bytes are encoded already
    as_values.srgb = false;
    return write_image(path, to_imagef(image), as_values);
}

} // namespace glint
