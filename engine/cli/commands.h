// One function per CLI command (one file each). Each returns the process exit code from the table
// in docs/diff.md#exit-codes. The commands that compare images (diff, check, render --reference)
// return the comparison's outcome (metrics/diff_policy.h's DiffCode: 0 pass, 1 warn, 2 fail,
// 3 mismatch, 4 unreadable image) and keep their own errors apart from it (64 usage, 65 bad input,
// 70 runtime, 73 output); every other command keeps glint's first contract, which scripts rely on
// and the project's quality bar states: 0 done, 2 bad usage or bad input, 1 any other failure.
#pragma once

#include "metrics/diff_policy.h"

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
int run_motion(const std::vector<std::string>& args);
int run_check(const std::vector<std::string>& args);

// Print "glint: <message>" and return the exit code: report() by the error's kind (input: 65 bad
// input, runtime: 70), report_usage() 64 (a flag, a value, the arguments), report_output() 73 (an
// output file could not be written).
int report(const Error& error);
// Which column of the table errors are reported in; main() picks it from the command line before
// the command runs (so that even a usage error of `render --reference` cannot read as "fail").
enum class ExitTable { image, comparison };
void use_exit_table(ExitTable table);
// An error's DiffCode (usage, bad_input, runtime, output) as an exit code in the current table.
int error_exit_code(DiffCode code);
int report_usage(const Error& error);
int report_output(const Error& error);
// Exit code 70 with a message when validation reported anything (GLINT_VALIDATION=1 runs).
int check_validation(uint32_t messages, int code);
// The exit-code table, for every command's --help.
const char* exit_code_help();

} // namespace glint::cli
