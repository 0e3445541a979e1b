// One function per CLI command (one file each). Each returns the process exit code:
// 0 done, 2 bad usage or bad input, 1 anything else.
#pragma once

#include <glint/result.h>

#include <string>
#include <vector>

namespace glint::cli {

int run_render(const std::vector<std::string>& args);
int run_info(const std::vector<std::string>& args);
// Exits with its own contract (0 pass, 1 warn, 2 fail, 3 mismatch, 4 unreadable, 5 usage, 6 output):
// see docs/diff.md.
int run_diff(const std::vector<std::string>& args);
int run_truth(const std::vector<std::string>& args);
int run_gallery(const std::vector<std::string>& args);
int run_sweep(const std::vector<std::string>& args);

// Prints "glint: <message>" and returns the exit code for the error's kind.
int report(const Error& error);
// Exit code 1 with a message when validation reported anything (GLINT_VALIDATION=1 runs).
int check_validation(uint32_t messages, int code);

} // namespace glint::cli
