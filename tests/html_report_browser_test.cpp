// The HTML report in a real browser: Debian's chromium, headless. Loads the page from file://,
// checks from the DOM that it lists the right comparisons in the right order (failures first),
// runs the page's #selftest hook (html_report.h) to check that moving the slider changes which
// image is visible, and takes a screenshot that must not be blank.
//
// chromium is a test dependency (scripts/test.sh installs it when missing). Without it this test
// FAILS rather than skips: a report nobody has opened in a browser is not tested.
#include "io/image_io.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sys/wait.h>

namespace glint {
namespace {

namespace fs = std::filesystem;

using ProcessRun = test::CliRun;
ProcessRun run(const std::string& cmd) { return test::run_command(cmd); }

ImageF gradient(int w, int h) {
    ImageF image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.at(x, y);
            p[0] = float(x * 255 / (w - 1)) / 255.0f;
            p[1] = float(y * 255 / (h - 1)) / 255.0f;
            p[2] = 0.25f * 255.0f / 255.0f;
            p[3] = 1.0f;
        }
    return image;
}

std::string chromium(const fs::path& profile, const std::string& extra) {
    return test::chromium_command(profile, extra);
}

TEST(HtmlReportBrowser, ListsComparisonsFailuresFirstSliderWorksScreenshotNotBlank) {
    ASSERT_EQ(run("command -v chromium >/dev/null 2>&1").code, 0)
        << "chromium is not installed (apt-get install chromium; scripts/test.sh does it)";

    const fs::path dir = fs::path(GLINT_BINARY_DIR) / "test-output" / "html-report-browser";
    fs::remove_all(dir);
    fs::create_directories(dir / "A");
    fs::create_directories(dir / "B");
    const ImageF img = gradient(64, 48);
    ImageF warn = img, fail = img;
    warn.at(3, 3)[0] = img.at(3, 3)[0] > 0.5f ? 0.0f : 0.1f; // 0.1 off: warn tier
    for (int y = 10; y < 30; ++y)
        for (int x = 20; x < 40; ++x) fail.at(x, y)[2] = 1.0f; // a square: fail tier
    auto png = [&](const fs::path& p, const ImageF& image) { ASSERT_TRUE(write_png(p, to_image8(image)).ok()); };
    png(dir / "A" / "pass.png", img);
    png(dir / "B" / "pass.png", img);
    png(dir / "A" / "warn.png", img);
    png(dir / "B" / "warn.png", warn);
    png(dir / "A" / "fail.png", img);
    png(dir / "B" / "fail.png", fail);
    png(dir / "A" / "gone.png", img);

    const fs::path html = dir / "report.html";
    ProcessRun diff = run(std::string(GLINT_CLI_PATH) + " diff " + (dir / "A").string() + " " + (dir / "B").string() +
                          " --fail 0.5 --warn 0.01 --html " + html.string() + " 2>&1");
    ASSERT_EQ(diff.code, 2) << diff.out;
    ASSERT_TRUE(fs::exists(html));

    // DOM after the page's scripts ran, with the #selftest hook.
    ProcessRun dom = run(chromium(dir / "profile-dom", "--virtual-time-budget=10000 --dump-dom 'file://" +
                                                           html.string() + "#selftest' 2>/dev/null"));
    ASSERT_EQ(dom.code, 0) << dom.out;
    // Sections in order: failures first (then by name), warnings, passes.
    std::vector<std::string> order;
    for (size_t p = 0; (p = dom.out.find("<section class=\"comparison", p)) != std::string::npos;) {
        p = dom.out.find("data-name=\"", p) + 11;
        order.push_back(dom.out.substr(p, dom.out.find('"', p) - p));
    }
    EXPECT_EQ(order, (std::vector<std::string>{"fail.png", "gone.png", "warn.png", "pass.png"}))
        << dom.out.substr(0, 2000);
    for (const char* line : {"section fail.png FAIL slider50=over slider10=under", "section gone.png FAIL no-images",
                             "section warn.png WARN slider50=over slider10=under",
                             "section pass.png PASS slider50=over slider10=under", "selftest done"})
        EXPECT_NE(dom.out.find(line), std::string::npos) << "missing '" << line << "' in the self-test output:\n"
                                                         << dom.out.substr(dom.out.find("id=\"selftest\""), 600);
    EXPECT_NE(dom.out.find("4 comparison(s): 1 passed, 1 warned, 2 failed"), std::string::npos);

    // Screenshot: exists, decodes, and is not one flat colour.
    const fs::path shot = dir / "report.png";
    ProcessRun s =
        run(chromium(dir / "profile-shot", "--window-size=1200,900 --hide-scrollbars --screenshot=" + shot.string() +
                                               " 'file://" + html.string() + "' 2>&1"));
    ASSERT_EQ(s.code, 0) << s.out;
    Result<ImageF> png_shot = read_image(shot);
    ASSERT_TRUE(png_shot.ok()) << (png_shot.ok() ? "" : png_shot.error().message);
    EXPECT_EQ(png_shot->width, 1200);
    EXPECT_EQ(png_shot->height, 900);
    std::set<uint32_t> colours;
    for (size_t i = 0; i < png_shot->rgba.size() && colours.size() < 1000; i += 4) {
        const uint32_t c = uint32_t(png_shot->rgba[i] * 255.0f) << 16 | uint32_t(png_shot->rgba[i + 1] * 255.0f) << 8 |
                           uint32_t(png_shot->rgba[i + 2] * 255.0f);
        colours.insert(c);
    }
    EXPECT_GT(colours.size(), 50u) << "the screenshot looks blank: " << shot;
}

} // namespace
} // namespace glint
