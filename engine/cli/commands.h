// One function per CLI command (one file each). Each returns the process exit code from the one
// table every command shares (metrics/diff_policy.h's DiffCode, docs/diff.md): 0 pass/done,
// 1 warn, 2 fail, 3 mismatch, 4 unreadable image, 64 usage, 65 bad input, 70 runtime, 73 output.
#pragma once

#include <glint/result.h>

#include <string>
#include <vector>

namespace glint::cli {

struct Args;

int run_render(const std::vector<std::string>& args);

// glint render A.json B.json ... --out-dir DIR (render_batch.cpp), called by run_render.
int run_render_batch(const Args& args);
int run_info(const std::vector<std::string>& args);
int run_diff(const std::vector<std::string>& args);
int run_truth(const std::vector<std::string>& args);
int run_gallery(const std::vector<std::string>& args);
int run_sweep(const std::vector<std::string>& args);
int run_check(const std::vector<std::string>& args);

// Print "glint: <message>" and return the exit code: report() by the error's kind (input: 65 bad
// input, runtime: 70), report_usage() 64 (a flag, a value, the arguments), report_output() 73 (an
// output file could not be written).
int report(const Error& error);
int report_usage(const Error& error);
int report_output(const Error& error);
// Exit code 70 with a message when validation reported anything (GLINT_VALIDATION=1 runs).
int check_validation(uint32_t messages, int code);
// The exit-code table, for every command's --help.
const char* exit_code_help();

} // namespace glint::cli
