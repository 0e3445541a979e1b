// Outputs are safe to write (io/output_file.h): only a regular file or a new path is replaced,
// the same refusal for every command; temporaries never outlive the process on SIGTERM, SIGINT,
// SIGXFSZ or an error; concurrent writers leave one whole file; SIGKILL never leaves a partial
// file under the output name.
#include "io/image_io.h"
#include "io/output_file.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace glint {
namespace {

namespace fs = std::filesystem;

class OutputSafety : public ::testing::Test {
protected:
    fs::path dir;
    fs::path scene;
    void SetUp() override {
        dir = test::fresh_test_dir("output-");
        scene = dir / "scene.json";
        std::ofstream(scene) << R"({"image": {"width": 16, "height": 16}, "objects": [{"shape": {"type": "sphere"}}],
                                   "lights": [{"type": "point", "position": [2, 2, 2]}]})";
        std::ofstream(dir / "gallery.json") << R"({"entries": [{"scene": "scene.json"}], "cell": [16, 16]})";
    }
    std::vector<std::string> names(const fs::path& folder) const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(folder)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
    bool has_temporary(const fs::path& folder) const {
        for (const std::string& n : names(folder))
            if (n.find(".tmp-") != std::string::npos) return true;
        return false;
    }
    // Every command that writes, with `target` as its (first) output. Exit code for a refused
    // output: 2 (bad input) for the commands that do not compare; 73 for glint diff, whose table
    // keeps its own errors apart from the comparison's outcome (docs/diff.md#exit-codes).
    struct Command {
        std::string args;
        int refused_code;
    };
    std::vector<Command> commands(const fs::path& target) const {
        const std::string s = scene.string(), t = target.string();
        const std::string png = (dir / "a.png").string();
        return {{"render " + s + " -o " + t, 2},
                {"render " + s + " --float " + t, 2},
                {"truth " + s + " -o " + t, 2},
                {"gallery " + (dir / "gallery.json").string() + " --out " + t, 2},
                {"diff " + png + " " + png + " --out " + t, 73}};
    }
    void make_reference_png() { ASSERT_TRUE(write_png(dir / "a.png", Image8(16, 16)).ok()); }
};

// The finding: `glint gallery --out /dev/full` replaced the device node with a PNG (as root).
TEST_F(OutputSafety, DeviceNodeIsNeverReplaced) {
    struct stat before {};
    ASSERT_EQ(::stat("/dev/full", &before), 0);
    ASSERT_TRUE(S_ISCHR(before.st_mode));
    test::CliRun r = test::run_cli("gallery " + (dir / "gallery.json").string() + " --out /dev/full");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("cannot write /dev/full: it is a character device"), std::string::npos) << r.out;
    struct stat after {};
    ASSERT_EQ(::stat("/dev/full", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode)) << "/dev/full is no longer a device";
    EXPECT_EQ(after.st_rdev, before.st_rdev);
}

TEST_F(OutputSafety, EveryCommandRefusesFifoDirectoryAndOutsideSymlink) {
    make_reference_png();
    const fs::path fifo = dir / "fifo.png", folder = dir / "folder.png", link = dir / "link.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0666), 0);
    fs::create_directories(folder / "inside");
    const fs::path outside = dir.parent_path() / (dir.filename().string() + "-outside.png");
    std::ofstream(outside) << "keep me";
    fs::create_symlink(outside, link);
    const std::vector<std::pair<fs::path, std::string>> targets = {
        {fifo, "it is a FIFO"},
        {folder, "it is a directory"},
        {link, "it is a symbolic link to " + outside.string() + ", outside the output folder"}};
    for (const auto& [target, why] : targets) {
        for (const Command& c : commands(target)) {
            std::string args = c.args;
            if (args.find("--float") != std::string::npos) { // --float takes .pfm only
                continue;
            }
            test::CliRun r = test::run_cli(args);
            EXPECT_EQ(r.code, c.refused_code) << args << "\n" << r.out;
            EXPECT_NE(r.out.find("cannot write " + target.string() + ": " + why), std::string::npos) << args << "\n"
                                                                                                     << r.out;
            EXPECT_FALSE(has_temporary(dir)) << args;
        }
    }
    // A PFM target is refused the same way.
    const fs::path fifo_pfm = dir / "fifo.pfm";
    ASSERT_EQ(::mkfifo(fifo_pfm.c_str(), 0666), 0);
    test::CliRun r = test::run_cli("render " + scene.string() + " --float " + fifo_pfm.string());
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("it is a FIFO"), std::string::npos) << r.out;

    struct stat st {};
    ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
    EXPECT_TRUE(fs::is_directory(folder / "inside"));
    EXPECT_TRUE(fs::is_symlink(link));
    std::ifstream in(outside);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(text, "keep me");
    fs::remove(outside);
}

// Both outputs are checked before rendering: a refused --float leaves no PNG behind.
TEST_F(OutputSafety, OneRefusedOutputMeansNoOutputAtAll) {
    const fs::path fifo = dir / "f.pfm";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0666), 0);
    for (const char* command : {"render", "truth"}) {
        test::CliRun r = test::run_cli(std::string(command) + " " + scene.string() + " -o " + (dir / "a.png").string() +
                                       " --float " + fifo.string());
        EXPECT_EQ(r.code, 2) << r.out;
        EXPECT_NE(r.out.find("cannot write " + fifo.string() + ": it is a FIFO"), std::string::npos) << r.out;
        EXPECT_FALSE(fs::exists(dir / "a.png")) << command;
    }
}

TEST_F(OutputSafety, SymlinkInsideTheFolderIsFollowedAndKept) {
    const fs::path real = dir / "real.png", link = dir / "link.png";
    std::ofstream(real) << "old";
    fs::create_symlink("real.png", link);
    test::CliRun r = test::run_cli("render " + scene.string() + " -o " + link.string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fs::is_symlink(link));
    auto image = read_image(real);
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->width, 16);
    EXPECT_EQ(names(dir), (std::vector<std::string>{"gallery.json", "link.png", "real.png", "scene.json"}));
}

TEST_F(OutputSafety, RegularFileAndNewPathAreWritten) {
    const fs::path existing = dir / "existing.png";
    std::ofstream(existing) << "old contents";
    for (const fs::path& p : {existing, dir / "new.png"}) {
        test::CliRun r = test::run_cli("render " + scene.string() + " -o " + p.string());
        EXPECT_EQ(r.code, 0) << r.out;
        EXPECT_TRUE(read_image(p).ok());
    }
}

// The finding: with `ulimit -f`, SIGXFSZ killed the process and left out.png.tmp-... behind.
TEST_F(OutputSafety, FileSizeLimitLeavesNoTemporary) {
    const fs::path out = dir / "out.pfm";
    test::CliRun r = test::run_command("bash -c 'ulimit -f 16; exec " + std::string(GLINT_CLI_PATH) + " render " +
                                       scene.string() + " --size 256x256 --float " + out.string() + "' 2>&1");
    EXPECT_NE(r.code, 0) << r.out;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(has_temporary(dir)) << "a temporary was left behind";
}

// Forks a child that writes `bytes` bytes to `target` through write_file_atomic, waits until its
// temporary exists, sends `sig`, and returns the child's wait status. Retries (up to 5 times) when
// the write finished before the signal arrived, so the signal lands mid-write.
int signal_mid_write(const fs::path& folder, const fs::path& target, size_t bytes, int sig) {
    for (int attempt = 0; attempt < 5; ++attempt) {
        const pid_t pid = ::fork();
        if (pid == 0) {
            std::vector<char> data(bytes, 'x');
            Status s = write_file_atomic(target, data.data(), data.size());
            ::_exit(s.ok() ? 0 : 3);
        }
        bool seen = false;
        const auto start = std::chrono::steady_clock::now();
        while (!seen && std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
            for (const auto& e : fs::directory_iterator(folder))
                if (e.path().filename().string().find(".tmp-") != std::string::npos) seen = true;
            if (!seen) std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        if (seen) ::kill(pid, sig);
        int status = 0;
        ::waitpid(pid, &status, 0);
        if (WIFSIGNALED(status) && WTERMSIG(status) == sig) return status;
        std::error_code ec;
        fs::remove(target, ec); // the write won the race: try again
    }
    return -1;
}

TEST_F(OutputSafety, SigtermSigintSigxfszRemoveTheTemporary) {
    for (int sig : {SIGTERM, SIGINT, SIGXFSZ}) {
        const fs::path target = dir / "big.bin";
        const int status = signal_mid_write(dir, target, size_t(128) << 20, sig);
        ASSERT_NE(status, -1) << "signal " << sig << " never arrived mid-write";
        EXPECT_FALSE(fs::exists(target)) << "signal " << sig;
        EXPECT_FALSE(has_temporary(dir)) << "signal " << sig << " left a temporary";
    }
}

TEST_F(OutputSafety, SigkillNeverLeavesAPartialFileUnderTheOutputName) {
    const fs::path target = dir / "big.bin";
    std::ofstream(target) << "previous";
    const int status = signal_mid_write(dir, target, size_t(128) << 20, SIGKILL);
    ASSERT_NE(status, -1);
    // The old file is there, whole; the temporary may remain (SIGKILL cannot be caught).
    std::ifstream in(target);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(text, "previous");
    for (const std::string& n : names(dir))
        if (n.find(".tmp-") != std::string::npos) fs::remove(dir / n);
}

TEST_F(OutputSafety, EightConcurrentWritersLeaveOneCompleteImage) {
    const fs::path target = dir / "shared.png";
    std::vector<Image8> images;
    for (int w = 0; w < 8; ++w) {
        Image8 img(256, 256);
        for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = uint8_t((i * 7 + size_t(w) * 31) & 255);
        images.push_back(img);
    }
    std::vector<pid_t> children;
    for (int w = 0; w < 8; ++w) {
        const pid_t pid = ::fork();
        if (pid == 0) {
            bool ok = true;
            for (int k = 0; k < 20; ++k) ok &= write_png(target, images[size_t(w)]).ok();
            ::_exit(ok ? 0 : 1);
        }
        children.push_back(pid);
    }
    for (pid_t pid : children) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    auto read = read_image(target);
    ASSERT_TRUE(read.ok()) << read.error().message;
    const Image8 got = to_image8(*read);
    bool matches_one = false;
    for (const Image8& img : images) matches_one |= got.rgba == img.rgba;
    EXPECT_TRUE(matches_one) << "the file is a mix of writers";
    EXPECT_FALSE(has_temporary(dir));
}

TEST(OutputFile, CheckNamesWhatTheTargetIs) {
    auto dev = check_output_target("/dev/null");
    ASSERT_FALSE(dev.ok());
    EXPECT_EQ(dev.error().kind, ErrorKind::input);
    EXPECT_EQ(
        dev.error().message,
        "cannot write /dev/null: it is a character device; glint replaces only regular files and creates new ones");
    auto fresh = check_output_target("/tmp/glint-no-such-file-here.png");
    ASSERT_TRUE(fresh.ok());
    EXPECT_EQ(*fresh, fs::path("/tmp/glint-no-such-file-here.png"));
}

} // namespace
} // namespace glint
