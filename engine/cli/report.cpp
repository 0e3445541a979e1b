#include "cli/commands.h"

#include <cstdio>

namespace glint::cli {

int report(const Error& error) {
    std::fprintf(stderr, "glint: %s\n", error.message.c_str());
    return error.kind == ErrorKind::input ? 2 : 1;
}

int check_validation(uint32_t messages, int code) {
    if (messages == 0) return code;
    std::fprintf(stderr, "glint: %u Vulkan validation message(s) (see above)\n", messages);
    return code == 0 ? 1 : code;
}

} // namespace glint::cli
