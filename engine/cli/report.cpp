#include "cli/commands.h"

#include "metrics/diff_policy.h"

#include <cstdio>

namespace glint::cli {

int report(const Error& error) {
    std::fprintf(stderr, "glint: %s\n", error.message.c_str());
    return int(error.kind == ErrorKind::input ? DiffCode::bad_input : DiffCode::runtime);
}

int report_usage(const Error& error) {
    std::fprintf(stderr, "glint: %s\n", error.message.c_str());
    return int(DiffCode::usage);
}

int report_output(const Error& error) {
    std::fprintf(stderr, "glint: %s\n", error.message.c_str());
    return int(DiffCode::output);
}

int check_validation(uint32_t messages, int code) {
    if (messages == 0) return code;
    std::fprintf(stderr, "glint: %u Vulkan validation message(s) (see above)\n", messages);
    return code == 0 ? int(DiffCode::runtime) : code;
}

const char* exit_code_help() {
    return "exit codes (every glint command; docs/diff.md):\n"
           "  0 pass / done   1 warning   2 failure   3 size or channel-layout mismatch   4 missing or unreadable image\n"
           "  64 bad usage (flag, value, arguments)   65 bad input (a scene, model, gallery or suite file)\n"
           "  70 runtime failure (no device, a render failed, validation)   73 an output could not be written\n";
}

} // namespace glint::cli
