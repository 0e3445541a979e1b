// glint check SUITE.json: a golden-image suite in one process (suite/manifest.h), optionally one
// shard of it (suite/shard.h), or the merge of shard results; writes report.json, junit.xml,
// report.html and actual/<case>.png under --out. Exit codes: the shared table (docs/diff.md).
#include "cli/args.h"
#include "cli/commands.h"

#include "io/image_io.h"
#include "suite/manifest.h"
#include "suite/shard.h"
#include "suite/suite_report.h"
#include "suite/suite_run.h"

#include <glint/renderer.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace glint::cli {

namespace {

namespace fs = std::filesystem;

const std::vector<OptionSpec> kSpecs = {
    {"--out", "-o", "DIR", "where the reports and actual images go (default glint-check)"},
    {"--shard", "", "K/N|env", "run shard K of N (1-based); env: from JOB_COMPLETION_INDEX or SLURM_ARRAY_TASK_ID"},
    {"--shard-count", "", "N", "with --shard env and JOB_COMPLETION_INDEX: N (else GLINT_SHARD_COUNT)"},
    {"--merge", "", "", "the inputs are shard --out folders: merge them into one report under --out"},
    {"--list", "", "", "print the cases this run would render (with --shard: this shard's), render nothing"},
    {"--update", "", "", "bless: write every new or changed golden from the render (refused when CI is set)"},
    {"--force", "", "", "with --update: write goldens even when CI is set"},
    {"--device", "", "NAME|INDEX", "Vulkan device (default: lavapipe)"},
    {"--no-pipeline-cache", "", "", "do not read or write the on-disk VkPipelineCache"},
    {"--quiet", "-q", "", "print only failures and the summary"},
};

bool env_on(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::string(v) != "0" && std::string(v) != "false";
}

Status write_text(const fs::path& path, const std::string& text) {
    return write_file_atomic(path, text.data(), text.size());
}

// The reports and actual images; every file atomic.
Status write_outputs(SuiteReport& report, const fs::path& out) {
    if (Status s = encode_actuals(report); !s) return s;
    std::error_code ec;
    fs::create_directories(out / "actual", ec);
    if (ec) return runtime_error("cannot create " + (out / "actual").string() + ": " + ec.message());
    for (const CaseResult& c : report.cases)
        if (c.actual)
            if (Status s = write_file_atomic(out / actual_file(c.name), c.actual_png.data(), c.actual_png.size()); !s)
                return s;
    Result<std::string> html = suite_html(report);
    if (!html) return html.error();
    if (Status s = write_text(out / "report.json", suite_json(report)); !s) return s;
    if (Status s = write_text(out / "junit.xml", suite_junit(report)); !s) return s;
    return write_text(out / "report.html", *html);
}

void print_summary(const SuiteReport& report, const fs::path& out) {
    size_t passed = 0, warned = 0;
    for (const CaseResult& c : report.cases) {
        passed += c.status == CaseStatus::pass;
        warned += c.status == CaseStatus::warn;
        if (c.status != CaseStatus::pass)
            std::printf("%-14s %s: %s\n", case_status_name(c.status), c.name.c_str(), c.comparison.reason.c_str());
    }
    std::printf("%zu case(s): %zu passed, %zu warned, %zu failed; report %s\n", report.cases.size(), passed, warned,
                report.cases.size() - passed - warned, (out / "report.html").string().c_str());
}

// A progress bar on a terminal only: a CI log gets no carriage returns.
struct Progress {
    bool on = false;
    void operator()(size_t done, size_t total, const std::string& name) const {
        if (!on) return;
        constexpr int width = 30;
        const int filled = total ? int(double(done) / double(total) * width) : width;
        std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40.40s", std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), ' ').c_str(), done, total, name.c_str());
        if (done == total) std::fprintf(stderr, "\r%*s\r", width + 60, "");
        std::fflush(stderr);
    }
};

int run_merge(const Args& args, const fs::path& out, bool quiet) {
    if (args.positional.empty())
        return report_usage(input_error("glint check --merge: give the shards' --out folders"));
    std::vector<SuiteReport> shards;
    for (const std::string& dir : args.positional) {
        Result<SuiteReport> r = read_suite_report(dir);
        if (!r) return report(r.error());
        shards.push_back(std::move(*r));
    }
    Result<SuiteReport> merged = merge_reports(std::move(shards));
    if (!merged) return report(merged.error());
    if (Status s = write_outputs(*merged, out); !s) return report_output(s.error());
    if (!quiet) print_summary(*merged, out);
    return int(merged->exit_code);
}

// --update: writes the goldens of new and changed cases and lists them, with the goldens no
// case uses (listed, not removed: deleting is for a person, with git rm).
Status bless(const SuiteReport& report) {
    std::vector<std::string> fresh, changed;
    for (const CaseResult& c : report.cases) {
        if (!c.actual || c.status == CaseStatus::pass) continue;
        std::error_code ec;
        fs::create_directories(fs::path(c.golden).parent_path(), ec);
        if (Status s = write_png(c.golden, *c.actual, 9); !s) return s;
        (c.status == CaseStatus::missing_golden ? fresh : changed).push_back(c.name + " -> " + c.golden);
    }
    for (const std::string& n : fresh) std::printf("new golden      %s\n", n.c_str());
    for (const std::string& n : changed) std::printf("changed golden  %s\n", n.c_str());
    for (const std::string& n : report.orphans)
        std::printf("deleted golden  %s (no case uses it; not removed)\n", n.c_str());
    std::printf("--update: %zu new, %zu changed, %zu deleted\n", fresh.size(), changed.size(), report.orphans.size());
    return Ok{};
}

} // namespace

int run_check(const std::vector<std::string>& argv) {
    auto parsed = parse_args(argv, kSpecs, "glint check");
    if (!parsed) return report_usage(parsed.error());
    const Args& args = *parsed;
    if (args.help) {
        std::fputs(format_help("glint check SUITE.json [--out DIR] [--shard K/N|env] [--update]\n"
                               "       glint check --merge SHARD_DIR... [--out DIR]",
                               "Renders every case of a golden-image suite in one process (one device, one pipeline "
                               "cache), compares each with its golden under the case's policy (glint diff's "
                               "thresholds), and writes DIR/report.json, DIR/junit.xml, DIR/report.html and "
                               "DIR/actual/<case>.png. --shard runs a cost-balanced share of the cases; --merge "
                               "joins the shards' folders into the report an unsharded run writes. See docs/diff.md.",
                               kSpecs)
                       .c_str(),
                   stdout);
        std::fputs(exit_code_help(), stdout);
        return 0;
    }
    const fs::path out = args.get("--out").value_or("glint-check");
    const bool quiet = args.has("--quiet");
    const bool update = args.has("--update");
    if (args.has("--force") && !update) return report_usage(input_error("glint check: --force goes with --update"));
    if (args.has("--shard-count") && !args.has("--shard"))
        return report_usage(input_error("glint check: --shard-count goes with --shard env"));
    if (update && (args.has("--shard") || args.has("--merge")))
        return report_usage(
            input_error("glint check: --update blesses the whole suite; it does not go with --shard or --merge"));
    if (update && env_on("CI") && !args.has("--force"))
        return report_usage(input_error("glint check: --update refused: CI is set, and a CI run must not write goldens "
                                        "(add --force if this job is meant to)"));
    if (args.has("--merge")) {
        for (const char* flag : {"--list", "--shard", "--shard-count", "--device", "--no-pipeline-cache"})
            if (args.has(flag))
                return report_usage(input_error(std::string("glint check: ") + flag + " does not go with --merge"));
        return run_merge(args, out, quiet);
    }
    if (args.positional.size() != 1)
        return report_usage(input_error("glint check: expected one suite manifest (SUITE.json)"));

    std::optional<ShardSpec> shard;
    if (auto v = args.get("--shard")) {
        size_t count = 0;
        if (auto n = args.get("--shard-count")) {
            if (*v != "env") return report_usage(input_error("glint check: --shard-count goes with --shard env"));
            auto parsed_count = parse_int(*n, "--shard-count", 1, 4096);
            if (!parsed_count) return report_usage(parsed_count.error());
            count = size_t(*parsed_count);
        }
        Result<ShardSpec> s = *v == "env" ? shard_from_environment(count) : parse_shard(*v);
        if (!s) return report_usage(s.error());
        shard = *s;
    }

    Result<Suite> suite = load_suite(args.positional[0]);
    if (!suite) return report(suite.error());
    // Every scene first: a bad case fails the run before anything renders, and nothing is written.
    Result<std::vector<Scene>> loaded = load_case_scenes(*suite);
    if (!loaded) return report(loaded.error());
    const std::vector<Scene>& scenes = *loaded;
    std::vector<double> costs;
    for (const Scene& s : scenes) costs.push_back(estimate_cost(s));
    std::vector<size_t> selected;
    const std::vector<size_t> owner = assign_shards(costs, shard ? shard->count : 1);
    for (size_t i = 0; i < suite->cases.size(); ++i)
        if (!shard || owner[i] + 1 == shard->index) selected.push_back(i);
    if (args.has("--list")) {
        for (size_t i : selected) std::printf("%s\n", suite->cases[i].name.c_str());
        return 0;
    }

    RendererOptions options;
    options.device.device = args.get("--device").value_or("");
    options.device.only_default_driver = true;
    options.pipeline_cache = !args.has("--no-pipeline-cache");
    auto renderer = Renderer::create(options);
    if (!renderer) return report(renderer.error());
    Renderer& r = **renderer;
    SuiteRunOptions run;
    Progress progress{!quiet && isatty(STDERR_FILENO)};
    run.progress = progress;

    SuiteReport result;
    result.suite = suite->name;
    result.manifest = suite->manifest.generic_string();
    result.suite_size = suite->cases.size();
    result.shard = shard;
    result.cases = run_cases(*suite, selected, scenes, costs, r, run);
    result.orphans = orphan_goldens(*suite);
    result.exit_code = suite_exit_code(result.cases);
    auto finish = [&](int code) { return check_validation(r.validation_messages(), code); };

    if (Status s = write_outputs(result, out); !s) return finish(report_output(s.error()));
    if (!quiet || result.exit_code != DiffCode::pass) print_summary(result, out);
    if (update) {
        if (Status s = bless(result); !s) return finish(report_output(s.error()));
        // Blessed: the goldens now match, except where there was no render to bless.
        DiffCode code = DiffCode::pass;
        for (const CaseResult& c : result.cases)
            if (!c.actual) code = worst_code(code, c.comparison.code);
        return finish(int(code));
    }
    return finish(int(result.exit_code));
}

} // namespace glint::cli
