#include "cli/commands.h"

#include "metrics/diff_policy.h"

#include <cstdio>

namespace glint::cli {

namespace {
ExitTable g_table = ExitTable::image;
} // namespace

void use_exit_table(ExitTable table) { g_table = table; }

int error_exit_code(DiffCode code) {
    if (g_table == ExitTable::comparison || int(code) < int(DiffCode::usage)) return int(code);
    return code == DiffCode::usage || code == DiffCode::bad_input ? 2 : 1;
}

int report(const Error& error) {
    std::fprintf(stderr, "glint: %s\n", error.message.c_str());
    return error_exit_code(error.kind == ErrorKind::input ? DiffCode::bad_input : DiffCode::runtime);
}

int report_usage(const Error& error) {
    std::fprintf(stderr, "glint: %s\n", error.message.c_str());
    return error_exit_code(DiffCode::usage);
}

int report_output(const Error& error) {
    std::fprintf(stderr, "glint: %s\n", error.message.c_str());
    return error_exit_code(DiffCode::output);
}

int check_validation(uint32_t messages, int code) {
    if (messages == 0) return code;
    std::fprintf(stderr, "glint: %u Vulkan validation message(s) (see above)\n", messages);
    return code == 0 ? error_exit_code(DiffCode::runtime) : code;
}

const char* exit_code_help() {
    return "exit codes (docs/diff.md#exit-codes):\n"
           "  render, truth, sweep, gallery, info: 0 done, 2 bad usage or bad input (the file and field are named),\n"
           "    1 any other failure\n"
           "  diff, check, render --reference: the comparison's outcome, 0 pass, 1 warning, 2 failure,\n"
           "    3 size or channel-layout mismatch, 4 missing or unreadable image; their own errors apart from it:\n"
           "    64 bad usage, 65 bad input, 70 runtime failure (no device, a render failed, validation),\n"
           "    73 an output could not be written\n";
}

} // namespace glint::cli
