// The hostile corpus: every file under tests/data/hostile/ that table.tsv lists, replayed through
// the CLI as a user would run it. One test per row (the row's file names it), from the one table:
// - the exit code is the one the row gives (2 bad input, 3 / 4 diff's size mismatch / unreadable,
//   0 for files glint draws after saying what it dropped);
// - a failure's message names the file and contains the row's fragment (the JSON path or the
//   fault); a success's warnings contain it;
// - a failure leaves nothing in the output folder (no image, no temporary);
// - nothing crashes or hangs: every command runs under `timeout 120`, which would show as 124.
// The rows are written by tests/data/hostile/make_corpus.py, from the contract, not from glint's
// output.
#include "test_util.h"

#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace glint {
namespace {

namespace fs = std::filesystem;

struct Row {
    std::string file, command, fragment;
    int code = 0;
};

fs::path corpus_dir() { return fs::path(test::source_path("tests/data/hostile")); }

std::vector<Row> load_table() {
    std::vector<Row> rows;
    std::ifstream in(corpus_dir() / "table.tsv");
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, '\t');) cells.push_back(cell);
        if (cells.size() == 3) cells.push_back(""); // an empty fragment
        if (cells.size() != 4) continue;            // counted below: the row count must match
        rows.push_back({cells[0], cells[1], cells[3], std::stoi(cells[2])});
    }
    return rows;
}

const std::vector<Row>& table() {
    static const std::vector<Row> rows = load_table();
    return rows;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

std::string quote(const std::string& s) { return "'" + replace_all(s, "'", "'\\''") + "'"; }

class HostileCorpus : public ::testing::TestWithParam<size_t> {};

TEST_P(HostileCorpus, ExitCodeAndMessageAsTheTableSays) {
    const Row& row = table()[GetParam()];
    const fs::path file = corpus_dir() / row.file;
    ASSERT_TRUE(fs::exists(file)) << file;
    const fs::path out_dir = test::fresh_test_dir("hostile-" + std::to_string(GetParam()) + "-");
    std::string args = replace_all(row.command, "{file}", quote(file.string()));
    args = replace_all(args, "{out}", quote((out_dir / "out").string()));
    args = replace_all(args, "{dir}", quote(corpus_dir().string()));
    const test::CliRun r = test::run_command("timeout 120 " + std::string(GLINT_CLI_PATH) + " " + args + " 2>&1");
    SCOPED_TRACE(row.file + ": glint " + args);
    EXPECT_EQ(r.code, row.code) << r.out;
    if (!row.fragment.empty()) {
        EXPECT_NE(r.out.find(row.fragment), std::string::npos) << "expected '" << row.fragment << "' in: " << r.out;
    }
    if (row.code != 0) {
        EXPECT_NE(r.out.find(file.string()), std::string::npos) << "the message must name the file: " << r.out;
        std::vector<std::string> left;
        for (const auto& e : fs::directory_iterator(out_dir)) left.push_back(e.path().filename().string());
        EXPECT_TRUE(left.empty()) << "left behind: " << (left.empty() ? "" : left[0]);
    }
    EXPECT_EQ(r.out.find("Sanitizer"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("runtime error"), std::string::npos) << r.out;
}

std::string row_name(const ::testing::TestParamInfo<size_t>& info) {
    std::string name = table()[info.param].file;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    // A file tried by a second command (another row) gets the row's ordinal among that file's rows.
    size_t earlier = 0;
    for (size_t i = 0; i < info.param; ++i) earlier += table()[i].file == table()[info.param].file;
    return earlier ? name + "_" + std::to_string(earlier + 1) : name;
}

INSTANTIATE_TEST_SUITE_P(Table, HostileCorpus, ::testing::Range<size_t>(0, table().size()), row_name);

TEST(HostileCorpusTable, CoversEveryInputKindWithAtLeast150Files) {
    // Every row parsed (a malformed row would be dropped silently otherwise).
    std::ifstream in(corpus_dir() / "table.tsv");
    size_t lines = 0;
    for (std::string line; std::getline(in, line);) lines += !line.empty() && line[0] != '#';
    EXPECT_EQ(lines, table().size());
    EXPECT_GE(table().size(), 150u);
    for (const char* kind : {"scene/", "gallery/", "gltf/", "obj/", "png/", "pfm/"}) {
        size_t n = 0;
        for (const Row& r : table()) n += r.file.rfind(kind, 0) == 0;
        EXPECT_GE(n, 10u) << kind;
    }
    size_t glb = 0;
    for (const Row& r : table()) glb += r.file.size() > 4 && r.file.substr(r.file.size() - 4) == ".glb";
    EXPECT_GE(glb, 8u);
}

// F3: a 130 KB PNG that declares 16384 x 8192 (2 GiB once decoded to float RGBA) against a 16x16
// one. The sizes differ by the headers: diff answers at once, where decoding first took seconds
// and gigabytes.
TEST(HostileCorpusTable, DiffComparesSizesFromHeadersBeforeDecoding) {
    const auto t0 = std::chrono::steady_clock::now();
    const test::CliRun r = test::run_cli("diff " + (corpus_dir() / "png/large_16384x8192.png").string() + " " +
                                         (corpus_dir() / "png/ok16.png").string());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.code, 3) << r.out;
    EXPECT_NE(r.out.find("sizes differ"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("16384x8192"), std::string::npos) << r.out;
    EXPECT_LT(seconds, 3.0) << "diff decoded the image before comparing sizes";
}

} // namespace
} // namespace glint
