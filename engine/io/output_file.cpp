#include "io/output_file.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace glint {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::strerror(err); }

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

// ---- temporaries removed on fatal signals -----------------------------------------------------
//
// A fixed table, because a signal handler may neither allocate nor lock: a slot is claimed with a
// compare-exchange, filled, then published (state 2); the handler unlinks every published path.
// More writers in flight than slots is harmless: the extra temporaries are still removed on every
// error path, only not on a signal.

constexpr size_t kSlots = 32;
struct TempSlot {
    std::atomic<int> state{0}; // 0 free, 1 being filled, 2 published
    char path[4096] = {};
};
std::array<TempSlot, kSlots> g_slots;

constexpr std::array<int, 4> kSignals = {SIGTERM, SIGINT, SIGHUP, SIGXFSZ};

extern "C" void remove_temporaries_and_reraise(int sig) {
    for (TempSlot& s : g_slots)
        if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

// Installs the handler for each signal whose disposition is still the default: a program that
// ignores SIGXFSZ (write then fails with EFBIG, handled below) or has its own SIGINT keeps it.
void install_handlers_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int sig : kSignals) {
            struct sigaction old {};
            if (::sigaction(sig, nullptr, &old) != 0) continue;
            if (!(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL) {
                struct sigaction sa {};
                sa.sa_handler = remove_temporaries_and_reraise;
                sigemptyset(&sa.sa_mask);
                sa.sa_flags = SA_RESETHAND;
                ::sigaction(sig, &sa, nullptr);
            }
        }
    });
}

// Registers a temporary for the handler's lifetime; unregisters on destruction.
class TempRegistration {
public:
    explicit TempRegistration(const std::string& path) {
        if (path.size() >= sizeof(TempSlot::path)) return;
        for (TempSlot& s : g_slots) {
            int expected = 0;
            if (s.state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
                std::memcpy(s.path, path.c_str(), path.size() + 1);
                s.state.store(2, std::memory_order_release);
                slot_ = &s;
                return;
            }
        }
    }
    ~TempRegistration() {
        if (slot_) slot_->state.store(0, std::memory_order_release);
    }
    TempRegistration(const TempRegistration&) = delete;
    TempRegistration& operator=(const TempRegistration&) = delete;

private:
    TempSlot* slot_ = nullptr;
};

} // namespace

Result<fs::path> check_output_target(const fs::path& path) {
    const std::string target = path.string();
    if (!path.has_filename()) return input_error("cannot write " + target + ": not a file name");
    auto refuse = [&](const std::string& why) {
        return input_error("cannot write " + target + ": " + why +
                           "; glint replaces only regular files and creates new ones");
    };
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return path; // a new file (a missing folder fails at open, with its reason)
        return runtime_error("cannot write " + target + ": " + errno_text(errno));
    }
    if (S_ISREG(st.st_mode)) return path;
    if (!S_ISLNK(st.st_mode)) return refuse(std::string("it is ") + kind_of(st.st_mode));

    // A symbolic link: followed only while it stays inside the output's folder, so a link planted
    // in an output folder cannot redirect a write to /etc/passwd or /dev/sda.
    std::error_code ec;
    const fs::path folder = fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec);
    if (ec) return runtime_error("cannot write " + target + ": cannot resolve its folder: " + ec.message());
    const fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) return refuse("it is a symbolic link that cannot be resolved (" + ec.message() + ")");
    const auto [f_end, r_it] = std::mismatch(folder.begin(), folder.end(), resolved.begin(), resolved.end());
    if (f_end != folder.end() || r_it == resolved.end())
        return refuse("it is a symbolic link to " + resolved.string() + ", outside the output folder " +
                      folder.string());
    if (::stat(resolved.c_str(), &st) == 0) {
        if (!S_ISREG(st.st_mode))
            return refuse("it is a symbolic link to " + resolved.string() + ", which is " + kind_of(st.st_mode));
    } else if (errno != ENOENT) {
        return runtime_error("cannot write " + target + ": " + errno_text(errno));
    }
    return resolved;
}

Status write_file_atomic(const fs::path& path, const void* data, size_t size) {
    Result<fs::path> checked = check_output_target(path);
    if (!checked) return checked.error();
    const fs::path& real = *checked;
    const std::string target = path.string();
    // The temporary sits next to the file it replaces so the rename stays within one file system
    // (and so is atomic); pid + counter keep concurrent writers, threads or processes, apart.
    static std::atomic<unsigned long> counter{0};
    fs::path temp = real;
    temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));

    auto fail = [&](int err) { return runtime_error("cannot write " + target + ": " + errno_text(err)); };
    install_handlers_once();
    TempRegistration registration(temp.string());
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) return fail(errno);
    const uint8_t* p = static_cast<const uint8_t*>(data);
    size_t left = size;
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            ::unlink(temp.c_str());
            return fail(err);
        }
        p += n;
        left -= size_t(n);
    }
    // close() can report a deferred write error (e.g. NFS, quota): the data is not known to be
    // written, so do not rename.
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(temp.c_str());
        return fail(err);
    }
    if (::rename(temp.c_str(), real.c_str()) != 0) {
        const int err = errno;
        ::unlink(temp.c_str());
        return fail(err);
    }
    return Ok{};
}

} // namespace glint
