// Wavefront OBJ with its MTL: the input up to "\n#MTL\n" is m.obj, the rest m.mtl (the seeds say
// `mtllib m.mtl`), so one input mutates both files.
#include "../scratch.h"
#include "../targets.h"
#include "model_file.h"

#include <string_view>

namespace glint::fuzz {

int obj(const uint8_t* data, size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    const std::string_view separator = "\n#MTL\n";
    const size_t at = all.find(separator);
    const std::string_view obj_text = all.substr(0, at);
    const std::string_view mtl_text =
        at == std::string_view::npos ? std::string_view() : all.substr(at + separator.size());
    write_scratch("m.mtl", mtl_text);
    load_model_bytes("m.obj", reinterpret_cast<const uint8_t*>(obj_text.data()), obj_text.size());
    return 0;
}

} // namespace glint::fuzz
