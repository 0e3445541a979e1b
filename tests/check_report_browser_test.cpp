// The `glint check` HTML report of a 102-case suite (pass, warn, fail, mismatch and missing
// goldens mixed) in headless chromium, as tests/html_report_browser_test.cpp does for glint diff:
// the page loads, lists failures first, every status filter and the name search show exactly the
// sections they should, every failing case's slider uncovers the other image, thumbnails and
// images decode, and a screenshot is not blank. Without chromium this test FAILS rather than skips.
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

std::string read_text(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Report order: the worst first (html_report.h), by the status each section shows.
int rank(const std::string& status) {
    static const std::map<std::string, int> order = {
        {"MISSING-OUTPUT", 6}, {"MISSING-GOLDEN", 5}, {"UNREADABLE", 5}, {"MISMATCH", 4},
        {"FAIL", 3},           {"WARN", 2},           {"PASS", 1}};
    auto it = order.find(status);
    return it == order.end() ? 0 : it->second;
}

TEST(CheckReportBrowser, HundredCaseReportFiltersSlidersAndImagesWork) {
    ASSERT_EQ(test::run_command("command -v chromium >/dev/null 2>&1").code, 0)
        << "chromium is not installed (apt-get install chromium; scripts/test.sh does it)";
    const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-output" / "check-report-browser";
    fs::remove_all(dir);
    fs::create_directories(dir / "scenes");
    // 34 scenes x 3 modes = 102 cases; the light moves so that the images differ.
    for (int i = 0; i < 34; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "s%02d.json", i);
        std::ofstream(dir / "scenes" / name) << R"({"image": {"width": 48, "height": 32},
          "objects": [{"shape": {"type": "sphere", "segments": 12, "rings": 6}}],
          "lights": [{"type": "point", "position": [)"
                                             << (i % 7) - 3 << ", 2, 2]}]}";
    }
    std::ofstream(dir / "suite.json") << R"({"name": "hundred", "policy": {"fail": 0.4, "warn": 0.001},
      "cases": [{"scene": "scenes/*.json", "shading": ["flat", "gouraud", "phong"], "width": 32,
                 "golden": "golden/{name}.png"}]})";
    const std::string check = "env -u CI " + std::string(GLINT_CLI_PATH) + " check " + (dir / "suite.json").string() +
                              " -q --out " + (dir / "out").string();
    test::CliRun bless = test::run_command(check + " --update 2>&1");
    ASSERT_EQ(bless.code, 0) << bless.out;
    // Break some goldens: 6 fail (half the range off), 4 warn (3 steps off), 1 of another size,
    // 2 gone.
    auto edit = [&](const std::string& name, int delta) {
        const fs::path p = dir / "golden" / (name + ".png");
        Result<ImageF> g = read_image(p);
        ASSERT_TRUE(g.ok()) << p;
        Image8 img = to_image8(*g);
        for (int x = 4; x < 12; ++x) img.at(x, 8)[2] = uint8_t((img.at(x, 8)[2] + delta) % 256);
        ASSERT_TRUE(write_png(p, img).ok());
    };
    for (const char* n : {"s01.flat", "s05.phong", "s09.gouraud", "s13.phong", "s20.flat", "s30.gouraud"}) edit(n, 128);
    for (const char* n : {"s02.flat", "s06.phong", "s10.gouraud", "s14.phong"}) edit(n, 3);
    ASSERT_TRUE(write_png(dir / "golden" / "s03.flat.png", Image8(5, 5)).ok());
    fs::remove(dir / "golden" / "s04.phong.png");
    fs::remove(dir / "golden" / "s33.flat.png");
    test::CliRun run = test::run_command(check + " 2>&1");
    EXPECT_EQ(run.code, 4) << "missing goldens are the highest code here: " << run.out;
    const nlohmann::json j = nlohmann::json::parse(read_text(dir / "out" / "report.json"));
    ASSERT_EQ(j["cases"].size(), 102u);
    const std::map<std::string, int> want = {
        {"PASS", 89}, {"WARN", 4}, {"FAIL", 6}, {"MISMATCH", 1}, {"MISSING-GOLDEN", 2}};
    EXPECT_EQ(j["counts"]["pass"], 89);
    EXPECT_EQ(j["counts"]["warn"], 4);
    EXPECT_EQ(j["counts"]["fail"], 6);
    EXPECT_EQ(j["counts"]["mismatch"], 1);
    EXPECT_EQ(j["counts"]["missing-golden"], 2);

    const fs::path html = dir / "out" / "report.html";
    test::CliRun dom = test::run_command(
        test::chromium_command(dir / "profile-dom", "--virtual-time-budget=20000 --dump-dom 'file://" + html.string() +
                                                        "#selftest' 2>/dev/null"));
    ASSERT_EQ(dom.code, 0) << dom.out.substr(0, 2000);
    // Sections: 102, worst first.
    std::vector<std::string> statuses;
    for (size_t p = 0; (p = dom.out.find("<section class=\"comparison", p)) != std::string::npos; ++p) {
        const size_t s = dom.out.find("data-status=\"", p) + 13;
        statuses.push_back(dom.out.substr(s, dom.out.find('"', s) - s));
    }
    ASSERT_EQ(statuses.size(), 102u);
    for (size_t i = 1; i < statuses.size(); ++i)
        EXPECT_GE(rank(statuses[i - 1]), rank(statuses[i]))
            << "section " << i << ": " << statuses[i - 1] << " before " << statuses[i];
    EXPECT_EQ(statuses.front(), "MISSING-GOLDEN");
    EXPECT_EQ(statuses.back(), "PASS");
    const size_t st = dom.out.find("id=\"selftest\"");
    ASSERT_NE(st, std::string::npos);
    const std::string selftest = dom.out.substr(st, dom.out.find("</pre>", st) - st);
    EXPECT_NE(selftest.find("selftest done"), std::string::npos) << selftest.substr(0, 3000);
    // Every case that warned or failed has a working slider over its golden; the others show
    // their render alone.
    size_t sliders = 0, alone = 0;
    for (size_t p = 0; (p = selftest.find("slider50=over slider10=under", p)) != std::string::npos; ++p) ++sliders;
    for (size_t p = 0; (p = selftest.find(" no-images\n", p)) != std::string::npos; ++p) ++alone;
    EXPECT_EQ(sliders, 10u) << "4 warn + 6 fail";
    EXPECT_EQ(alone, 92u) << "89 pass + 1 mismatch + 2 missing goldens";
    for (const char* name : {"s01.flat FAIL", "s02.flat WARN"})
        EXPECT_NE(selftest.find(std::string("section ") + name + " slider50=over slider10=under"), std::string::npos)
            << name;
    for (const auto& [status, n] : want)
        EXPECT_NE(selftest.find("filter " + status + " visible=" + std::to_string(n) + "\n"), std::string::npos)
            << "filter " << status << ":\n"
            << selftest.substr(selftest.find("filter "), 400);
    const std::string first = "s04.phong"; // MISSING-GOLDEN sort by name: s04.phong before s33.flat
    EXPECT_NE(selftest.find("search " + first + " visible=1\n"), std::string::npos)
        << selftest.substr(selftest.find("search"), 200);
    EXPECT_NE(selftest.find("thumbs shown=102 of 102"), std::string::npos)
        << selftest.substr(selftest.find("thumbs"), 200);
    const size_t dec = selftest.find("images decoded=");
    ASSERT_NE(dec, std::string::npos);
    const std::string decoded = selftest.substr(dec + 15, selftest.find('\n', dec) - dec - 15);
    const size_t of = decoded.find(" of ");
    EXPECT_EQ(decoded.substr(0, of), decoded.substr(of + 4)) << "images that did not decode: " << decoded;
    // 102 thumbnails, 92 renders shown alone, and per slider case expected, actual, heat map,
    // its scale bar and the slider's two images.
    EXPECT_EQ(std::stoul(decoded.substr(0, of)), 102u + 92u + 10u * 6u) << decoded;
    // Thresholds and timings are on the page.
    EXPECT_NE(dom.out.find("thresholds: fail when d &gt; 0.4"), std::string::npos);
    EXPECT_NE(dom.out.find("<span class=\"t\">render "), std::string::npos);

    const fs::path shot = dir / "report.png";
    test::CliRun s = test::run_command(test::chromium_command(
        dir / "profile-shot", "--window-size=1200,900 --hide-scrollbars --screenshot=" + shot.string() + " 'file://" +
                                  html.string() + "' 2>&1"));
    ASSERT_EQ(s.code, 0) << s.out;
    Result<ImageF> png = read_image(shot);
    ASSERT_TRUE(png.ok());
    std::set<uint32_t> colours;
    for (size_t i = 0; i < png->rgba.size() && colours.size() < 1000; i += 4)
        colours.insert(uint32_t(png->rgba[i] * 255.0f) << 16 | uint32_t(png->rgba[i + 1] * 255.0f) << 8 |
                       uint32_t(png->rgba[i + 2] * 255.0f));
    EXPECT_GT(colours.size(), 50u) << "the screenshot looks blank: " << shot;
}

} // namespace
} // namespace glint
