// glint: renders scenes with the classic local illumination model on Vulkan (lavapipe by default).
#include "cli/commands.h"
#include "metrics/diff_policy.h"

#include <glint/heap.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace {

const char* kUsage =
    "usage: glint <command> [options]\n"
    "\n"
    "commands:\n"
    "  render SCENE -o OUT.png   render a scene file to PNG (and/or --float OUT.pfm)\n"
    "  truth SCENE -o OUT.png    the ground truth: exact surfaces, area lights integrated (CPU)\n"
    "  sweep SCENE --out DIR     speed vs accuracy over shading x tessellation x area samples\n"
    "  motion SCENE --out DIR    a light or object moving: per-frame stability of each method vs the truth\n"
    "  gallery [GALLERY.json]    the lecture's figures as one labelled contact sheet\n"
    "  diff EXPECTED ACTUAL      compare images or folders of images\n"
    "  check SUITE.json          a golden-image suite in one process: JSON/JUnit/HTML, shards, merge\n"
    "  info                      Vulkan devices, driver, versions and the limits that matter\n"
    "\n"
    "`glint <command> --help` describes a command.\n";

} // namespace

int main(int argc, char** argv) {
    glint::keep_heap_resident(); // per-frame buffers stay mapped (see glint/heap.h)
    using glint::cli::ExitTable;
    if (argc < 2) {
        std::fputs(kUsage, stderr);
        return glint::cli::error_exit_code(glint::DiffCode::usage);
    }
    std::string command = argv[1];
    std::vector<std::string> rest(argv + 2, argv + argc);
    bool reference =
        std::any_of(rest.begin(), rest.end(), [](const std::string& a) { return a.rfind("--reference", 0) == 0; });
    bool compares = command == "diff" || command == "check" || (command == "render" && reference);
    glint::cli::use_exit_table(compares ? ExitTable::comparison : ExitTable::image);
    if (command == "--help" || command == "-h" || command == "help") {
        std::fputs(kUsage, stdout);
        std::fputs(glint::cli::exit_code_help(), stdout);
        return 0;
    }
    if (command == "--version") {
        std::printf("glint %s\n", GLINT_VERSION);
        return 0;
    }
    if (command == "render") return glint::cli::run_render(rest);
    if (command == "info") return glint::cli::run_info(rest);
    if (command == "diff") return glint::cli::run_diff(rest);
    if (command == "truth") return glint::cli::run_truth(rest);
    if (command == "gallery") return glint::cli::run_gallery(rest);
    if (command == "sweep") return glint::cli::run_sweep(rest);
    if (command == "motion") return glint::cli::run_motion(rest);
    if (command == "check") return glint::cli::run_check(rest);
    std::fprintf(stderr, "glint: unknown command '%s'\n\n%s", command.c_str(), kUsage);
    return glint::cli::error_exit_code(glint::DiffCode::usage);
}
