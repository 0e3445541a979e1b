// `glint check`: suites in one process, their reports, --update, shards (every K/N partition,
// from flags and from the environment), the merge of 4 concurrent shards against the unsharded
// run, and bad manifests (message with file and JSON path, exit 65, nothing written).
#include "io/image_io.h"
#include "test_util.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace glint {
namespace {

namespace fs = std::filesystem;

using test::CliRun;
using test::run_cli;

const std::string kSuite = test::source_path("tests/lecture_suite.json");

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream s(text);
    for (std::string line; std::getline(s, line);)
        if (!line.empty()) out.push_back(line);
    return out;
}

// Timings are the only bytes allowed to differ between two reports of the same cases.
nlohmann::json without_seconds(nlohmann::json j) {
    if (j.is_object()) {
        j.erase("seconds");
        for (auto& [k, v] : j.items()) v = without_seconds(v);
    } else if (j.is_array()) {
        for (auto& v : j) v = without_seconds(v);
    }
    return j;
}
// Removes every span from `open` to the end of the next `close`, e.g. the timings of a report.
// (No std::regex: GCC 12's -Wmaybe-uninitialized fires inside <regex> in the ASan build.)
std::string strip_between(const std::string& s, const std::string& open, const std::string& close) {
    std::string out;
    size_t pos = 0;
    while (true) {
        size_t a = s.find(open, pos);
        if (a == std::string::npos) break;
        size_t b = s.find(close, a + open.size());
        if (b == std::string::npos) break;
        out.append(s, pos, a - pos);
        pos = b + close.size();
    }
    out.append(s, pos, std::string::npos);
    return out;
}
std::string strip_html_times(const std::string& s) { return strip_between(s, "<span class=\"t\">", "</span>"); }
std::string strip_junit_times(const std::string& s) { return strip_between(s, "time=\"", "\""); }
// A line that starts with "fail", spaces, then `rest`.
bool has_fail_line(const std::string& out, const std::string& rest) {
    size_t start = 0;
    while (start <= out.size()) {
        size_t end = out.find('\n', start);
        std::string line = out.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (line.rfind("fail ", 0) == 0) {
            size_t i = 4;
            while (i < line.size() && line[i] == ' ') ++i;
            if (line.compare(i, rest.size(), rest) == 0) return true;
        }
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return false;
}

const char* kScene = R"({
  "image": {"width": 48, "height": 32},
  "objects": [{"shape": {"type": "sphere", "segments": 16, "rings": 8}}],
  "lights": [{"type": "point", "position": [2, 2, 2]}]
})";

class CheckCli : public ::testing::Test {
protected:
    fs::path dir;
    void SetUp() override { dir = test::fresh_test_dir("check-"); }
    fs::path write(const std::string& name, const std::string& text) {
        fs::path p = dir / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p) << text;
        return p;
    }
    // A developer's run: CI (set when this suite runs in CI) is removed for the child.
    CliRun dev(const std::string& args) {
        return test::run_command("env -u CI " + std::string(GLINT_CLI_PATH) + " " + args + " 2>&1");
    }
};

TEST_F(CheckCli, ShardsPartitionTheLectureSuiteForEveryCount) {
    CliRun all = run_cli("check " + kSuite + " --list", false);
    ASSERT_EQ(all.code, 0) << all.out;
    const std::vector<std::string> names = lines_of(all.out);
    ASSERT_EQ(names.size(), 69u);
    const std::set<std::string> everything(names.begin(), names.end());
    ASSERT_EQ(everything.size(), 69u) << "case names are unique";
    for (int n = 1; n <= 8; ++n) {
        std::multiset<std::string> seen;
        for (int k = 1; k <= n; ++k) {
            CliRun part =
                run_cli("check " + kSuite + " --list --shard " + std::to_string(k) + "/" + std::to_string(n), false);
            ASSERT_EQ(part.code, 0) << part.out;
            const std::vector<std::string> got = lines_of(part.out);
            EXPECT_FALSE(got.empty()) << "shard " << k << "/" << n << " is empty";
            seen.insert(got.begin(), got.end());
        }
        EXPECT_EQ(seen.size(), 69u) << "N=" << n << ": a case was lost or duplicated";
        EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()), everything) << "N=" << n;
    }
}

TEST_F(CheckCli, ShardFromKubernetesAndSlurmEnvironmentsMatchesTheFlag) {
    auto list = [&](const std::string& env, const std::string& flags) {
        return test::run_command(env + " " + std::string(GLINT_CLI_PATH) + " check " + kSuite + " --list " + flags +
                                 " 2>&1");
    };
    const CliRun flag = list("", "--shard 2/3");
    ASSERT_EQ(flag.code, 0) << flag.out;
    const CliRun k8s = list("env -u SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX=1", "--shard env --shard-count 3");
    EXPECT_EQ(k8s.code, 0) << k8s.out;
    EXPECT_EQ(k8s.out, flag.out) << "JOB_COMPLETION_INDEX is 0-based";
    const CliRun k8s_env = list("env -u SLURM_ARRAY_TASK_ID JOB_COMPLETION_INDEX=1 GLINT_SHARD_COUNT=3", "--shard env");
    EXPECT_EQ(k8s_env.out, flag.out);
    const CliRun slurm =
        list("env -u JOB_COMPLETION_INDEX SLURM_ARRAY_TASK_ID=6 SLURM_ARRAY_TASK_MIN=5 SLURM_ARRAY_TASK_COUNT=3",
             "--shard env");
    EXPECT_EQ(slurm.code, 0) << slurm.out;
    EXPECT_EQ(slurm.out, flag.out) << "task 6 of an array starting at 5 is shard 2";
    const CliRun none = list("env -u JOB_COMPLETION_INDEX -u SLURM_ARRAY_TASK_ID", "--shard env");
    EXPECT_EQ(none.code, 64) << none.out;
    EXPECT_NE(none.out.find("JOB_COMPLETION_INDEX"), std::string::npos) << none.out;
    const CliRun no_count =
        list("env -u SLURM_ARRAY_TASK_ID -u GLINT_SHARD_COUNT JOB_COMPLETION_INDEX=0", "--shard env");
    EXPECT_EQ(no_count.code, 64) << no_count.out;
    EXPECT_NE(no_count.out.find("--shard-count"), std::string::npos) << no_count.out;
    for (const char* bad : {"0/3", "4/3", "1/0", "x/2", "2", "1/3/4"}) {
        const CliRun r = list("", std::string("--shard ") + bad);
        EXPECT_EQ(r.code, 64) << bad << ": " << r.out;
        EXPECT_NE(r.out.find("--shard"), std::string::npos) << r.out;
    }
}

TEST_F(CheckCli, FourConcurrentShardsMergeIntoTheUnshardedReport) {
    const fs::path whole = dir / "whole";
    CliRun one = run_cli("check " + kSuite + " -q --out " + whole.string());
    ASSERT_EQ(one.code, 0) << one.out;
    // Four processes at once, as four CI jobs would be.
    std::string cmd = "pids=''; ";
    for (int k = 1; k <= 4; ++k)
        cmd += std::string(GLINT_CLI_PATH) + " check " + kSuite + " -q --shard " + std::to_string(k) + "/4 --out " +
               (dir / ("s" + std::to_string(k))).string() + " > " +
               (dir / ("s" + std::to_string(k) + ".log")).string() + " 2>&1 & pids=\"$pids $!\"; ";
    cmd += "rc=0; for p in $pids; do wait $p || rc=1; done; exit $rc";
    CliRun shards = test::run_command(cmd);
    ASSERT_EQ(shards.code, 0) << read_text(dir / "s1.log") << read_text(dir / "s2.log") << read_text(dir / "s3.log")
                              << read_text(dir / "s4.log");
    size_t shard_cases = 0;
    for (int k = 1; k <= 4; ++k) {
        const nlohmann::json j = nlohmann::json::parse(read_text(dir / ("s" + std::to_string(k)) / "report.json"));
        EXPECT_EQ(j["shard"]["index"], k);
        EXPECT_EQ(j["shard"]["count"], 4);
        shard_cases += j["cases"].size();
    }
    EXPECT_EQ(shard_cases, 69u);
    const fs::path merged = dir / "merged";
    CliRun merge = run_cli("check --merge " + (dir / "s3").string() + " " + (dir / "s1").string() + " " +
                           (dir / "s4").string() + " " + (dir / "s2").string() + " -q --out " + merged.string());
    ASSERT_EQ(merge.code, 0) << merge.out;
    const nlohmann::json a = nlohmann::json::parse(read_text(whole / "report.json"));
    const nlohmann::json b = nlohmann::json::parse(read_text(merged / "report.json"));
    EXPECT_EQ(a["cases"].size(), 69u);
    EXPECT_TRUE(b["shard"].is_null());
    EXPECT_EQ(without_seconds(a), without_seconds(b)) << "the merged report differs from the unsharded one";
    EXPECT_EQ(strip_junit_times(read_text(whole / "junit.xml")), strip_junit_times(read_text(merged / "junit.xml")));
    const std::string ha = strip_html_times(read_text(whole / "report.html"));
    EXPECT_GT(ha.size(), 100000u);
    EXPECT_TRUE(ha == strip_html_times(read_text(merged / "report.html"))) << "the merged HTML differs";
    // Incomplete or doubled shard sets are refused, naming the problem.
    CliRun lost = run_cli("check --merge " + (dir / "s1").string() + " " + (dir / "s2").string() + " " +
                          (dir / "s3").string() + " --out " + (dir / "bad").string());
    EXPECT_EQ(lost.code, 65) << lost.out;
    EXPECT_NE(lost.out.find("shard(s) 4 of 4 missing"), std::string::npos) << lost.out;
    CliRun twice = run_cli("check --merge " + (dir / "s1").string() + " " + (dir / "s1").string() + " --out " +
                           (dir / "bad").string());
    EXPECT_EQ(twice.code, 65) << twice.out;
    EXPECT_NE(twice.out.find("given twice"), std::string::npos) << twice.out;
    EXPECT_EQ(run_cli("check --merge " + (dir / "s1").string() + " --shard 1/4 --out " + (dir / "bad").string()).code,
              64);
    EXPECT_FALSE(fs::exists(dir / "bad")) << "a refused merge writes nothing";
}

TEST_F(CheckCli, VerdictsMissingGoldensAndUpdateListNewChangedDeleted) {
    write("scenes/a.json", kScene);
    write("scenes/b.json", kScene);
    const fs::path suite = write("suite.json", R"({
      "name": "small",
      "cases": [{"scene": "scenes/*.json", "shading": ["flat", "phong"], "golden": "golden/{name}.png"}]
    })");
    const fs::path out = dir / "out";
    // No goldens yet: every case is missing-golden, exit 4, the actual images are written.
    CliRun first = run_cli("check " + suite.string() + " --out " + out.string());
    EXPECT_EQ(first.code, 4) << first.out;
    nlohmann::json j = nlohmann::json::parse(read_text(out / "report.json"));
    ASSERT_EQ(j["cases"].size(), 4u);
    EXPECT_EQ(j["counts"]["missing-golden"], 4);
    EXPECT_TRUE(fs::exists(out / "actual" / "a.flat.png"));
    // --update is refused under CI unless forced.
    CliRun refused = test::run_command("CI=true " + std::string(GLINT_CLI_PATH) + " check " + suite.string() +
                                       " --update --out " + out.string() + " 2>&1");
    EXPECT_EQ(refused.code, 64) << refused.out;
    EXPECT_NE(refused.out.find("CI"), std::string::npos) << refused.out;
    EXPECT_FALSE(fs::exists(dir / "golden"));
    // Blessing: 4 new goldens, an unrelated PNG beside them is listed as deleted (not removed).
    fs::create_directories(dir / "golden");
    ASSERT_TRUE(write_png(dir / "golden" / "old.png", Image8(4, 4)).ok());
    CliRun bless = dev("check " + suite.string() + " --update --out " + out.string());
    EXPECT_EQ(bless.code, 0) << bless.out;
    EXPECT_NE(bless.out.find("--update: 4 new, 0 changed, 1 deleted"), std::string::npos) << bless.out;
    EXPECT_NE(bless.out.find("deleted golden  " + (dir / "golden" / "old.png").lexically_normal().generic_string()),
              std::string::npos)
        << bless.out;
    EXPECT_TRUE(fs::exists(dir / "golden" / "old.png"));
    EXPECT_EQ(run_cli("check " + suite.string() + " -q --out " + out.string()).code, 0);
    // A changed golden fails (2), one of another size is a mismatch (3); the highest code wins.
    Result<ImageF> golden = read_image(dir / "golden" / "b.phong.png");
    ASSERT_TRUE(golden.ok());
    Image8 changed = to_image8(*golden);
    for (int x = 0; x < 10; ++x) changed.at(x, 5)[1] = uint8_t(changed.at(x, 5)[1] ^ 0x80);
    ASSERT_TRUE(write_png(dir / "golden" / "b.phong.png", changed).ok());
    CliRun fails = run_cli("check " + suite.string() + " --out " + out.string());
    EXPECT_EQ(fails.code, 2) << fails.out;
    EXPECT_TRUE(has_fail_line(fails.out, "b.phong: ")) << fails.out;
    ASSERT_TRUE(write_png(dir / "golden" / "a.flat.png", Image8(7, 7)).ok());
    EXPECT_EQ(run_cli("check " + suite.string() + " --out " + out.string()).code, 3);
    j = nlohmann::json::parse(read_text(out / "report.json"));
    EXPECT_EQ(j["counts"]["fail"], 1);
    EXPECT_EQ(j["counts"]["mismatch"], 1);
    EXPECT_EQ(j["counts"]["pass"], 2);
    CliRun reblessed = dev("check " + suite.string() + " --update --out " + out.string());
    EXPECT_EQ(reblessed.code, 0) << reblessed.out;
    EXPECT_NE(reblessed.out.find("--update: 0 new, 2 changed, 1 deleted"), std::string::npos) << reblessed.out;
    EXPECT_EQ(run_cli("check " + suite.string() + " -q --out " + out.string()).code, 0);
}

TEST_F(CheckCli, CaseOverridesAndPolicyApply) {
    write("scenes/a.json", kScene);
    const fs::path suite = write("suite.json", R"({
      "policy": {"fail": 0.5},
      "cases": [{"scene": "scenes/a.json", "name": "wide", "width": 64, "msaa": 4, "specular": "blinn",
                 "golden": "g/{name}.png"},
                {"scene": "scenes/a.json", "name": "strict", "golden": "g/{name}.png", "policy": {"fail": 0}}]
    })");
    CliRun bless = dev("check " + suite.string() + " --update --out " + (dir / "o").string());
    ASSERT_EQ(bless.code, 0) << bless.out;
    const nlohmann::json j = nlohmann::json::parse(read_text(dir / "o" / "report.json"));
    EXPECT_EQ(j["cases"][0]["width"], 64);
    EXPECT_EQ(j["cases"][0]["height"], 43) << "width alone keeps the 48x32 aspect";
    EXPECT_EQ(j["cases"][0]["policy"]["fail"]["threshold"], 0.5);
    EXPECT_EQ(j["cases"][1]["policy"]["fail"]["threshold"], 0.0) << "a case's policy overrides the default key by key";
    // The same render as `glint render` with the same flags.
    const fs::path single = dir / "single.png";
    ASSERT_EQ(run_cli("render " + (dir / "scenes" / "a.json").string() +
                      " -q --size 64x43 --msaa 4 --specular blinn -o " + single.string())
                  .code,
              0);
    EXPECT_EQ(run_cli("diff " + single.string() + " " + (dir / "g" / "wide.png").string() + " --fail 0").code, 0);
}

TEST_F(CheckCli, BadManifestsNameTheFileAndFieldAndWriteNothing) {
    write("scenes/a.json", kScene);
    write("scenes/broken.json", R"({"objects": [{"shape": {"type": "blob"}}]})");
    struct Case {
        const char* manifest;
        std::vector<std::string> needles;
    };
    const std::vector<Case> cases = {
        {R"({"cases": [{"scene": "scenes/a.json", "golden": "g.png", "shading": ["flat", "toon"]}]})",
         {"cases[0].shading[1]", "toon"}},
        {R"({"cases": [{"scene": "scenes/a.json", "golden": "g.png", "shadnig": "flat"}]})",
         {"cases[0]", "shadnig", "shading"}},
        {R"({"cases": [{"scene": "scenes/a.json"}]})", {"cases[0].golden", "missing"}},
        {R"({"cases": [{"scene": "scenes/*.yaml", "golden": "g.png"}]})", {"cases[0].scene", "matches no file"}},
        {R"({"cases": [{"scene": "scenes/a.json", "golden": "{scne}.png"}]})", {"cases[0].golden", "{scne}"}},
        {R"({"cases": [{"scene": "scenes/a.json", "golden": "a.png"}, {"scene": "scenes/a.json", "golden": "b.png"}]})",
         {"cases[1]", "again"}},
        {R"({"cases": [{"scene": "scenes/a.json", "golden": "g.png", "msaa": 2}]})", {"cases[0].msaa"}},
        {R"({"policy": {"fail": -1}, "cases": [{"scene": "scenes/a.json", "golden": "g.png"}]})", {"policy.fail"}},
        {R"({"cases": [{"scene": "scenes/broken.json", "golden": "g.png"}]})",
         {"cases[0]", "broken.json", "objects[0].shape.type"}},
        {R"({"cases": [)", {"suite.json:1:"}},
        {R"({"cases": []})", {"cases", "non-empty"}},
    };
    for (const Case& c : cases) {
        const fs::path suite = write("suite.json", c.manifest);
        const fs::path out = dir / "out";
        CliRun r = run_cli("check " + suite.string() + " --out " + out.string());
        EXPECT_EQ(r.code, 65) << c.manifest << "\n" << r.out;
        EXPECT_NE(r.out.find(suite.string()), std::string::npos) << "names the manifest: " << r.out;
        for (const std::string& n : c.needles)
            EXPECT_NE(r.out.find(n), std::string::npos) << "missing '" << n << "' in: " << r.out;
        EXPECT_FALSE(fs::exists(out)) << c.manifest;
    }
    EXPECT_EQ(run_cli("check " + (dir / "none.json").string()).code, 65);
    EXPECT_EQ(run_cli("check").code, 64);
    EXPECT_EQ(run_cli("check " + (dir / "suite.json").string() + " --force").code, 64);
}

TEST_F(CheckCli, RenderBatchWritesEverySceneLikeSingleRenders) {
    const fs::path a = write("one/a.json", kScene), b = write("two/b.json", kScene);
    const fs::path out = dir / "batch";
    CliRun r = run_cli("render " + a.string() + " " + b.string() + " --shading gouraud --out-dir " + out.string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("2 scene(s) rendered in one process"), std::string::npos) << r.out;
    ASSERT_EQ(run_cli("render " + a.string() + " --shading gouraud -q -o " + (dir / "a.png").string()).code, 0);
    EXPECT_EQ(run_cli("diff " + (dir / "a.png").string() + " " + (out / "a.png").string() + " --fail 0").code, 0);
    EXPECT_TRUE(fs::exists(out / "b.png"));
    const fs::path clash = write("three/a.json", kScene);
    CliRun dup = run_cli("render " + a.string() + " " + clash.string() + " --out-dir " + (dir / "dup").string());
    EXPECT_EQ(dup.code, 2) << dup.out; // render batches keep render's table: 2 bad usage or input
    EXPECT_FALSE(fs::exists(dir / "dup"));
    const fs::path bad = write("bad.json", R"({"objects": 3})");
    CliRun partial = run_cli("render " + a.string() + " " + bad.string() + " --out-dir " + (dir / "partial").string());
    EXPECT_EQ(partial.code, 2) << partial.out;
    EXPECT_FALSE(fs::exists(dir / "partial")) << "a bad scene fails the batch before anything is written";
    EXPECT_EQ(run_cli("render " + a.string() + " -o x.png --out-dir " + out.string()).code, 2);
}

TEST_F(CheckCli, GalleryOutDirWritesEachCell) {
    write("s.json", kScene);
    const fs::path spec = write("g.json", R"({"columns": 2, "cell": [64, 64],
        "entries": [{"scene": "s.json", "shading": "flat"}, {"scene": "s.json", "shading": "phong"}]})");
    CliRun r = run_cli("gallery " + spec.string() + " -q --out " + (dir / "sheet.png").string() + " --out-dir " +
                       (dir / "cells").string());
    ASSERT_EQ(r.code, 0) << r.out;
    for (const char* name : {"01-s.png", "02-s.png"}) {
        Result<ImageF> cell = read_image(dir / "cells" / name);
        ASSERT_TRUE(cell.ok()) << name;
        EXPECT_EQ(cell->width, 64);
        EXPECT_EQ(cell->height, 43);
    }
    EXPECT_NE(
        run_cli("diff " + (dir / "cells" / "01-s.png").string() + " " + (dir / "cells" / "02-s.png").string()).code, 0)
        << "flat and phong cells differ";
}

} // namespace
} // namespace glint
