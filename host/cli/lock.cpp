// SPDX-License-Identifier: MIT
#include "lock.hpp"

#include <srl/host/files.hpp>

#include <cerrno>
#include <ctime>
#include <filesystem>
#include <string_view>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace srl::cli {
namespace {

std::string lock_path(const std::string& dir) { return (std::filesystem::path(dir) / lock_file_name).string(); }

std::string read_all(int fd) {
    std::string text;
    char buf[512];
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0 || text.size() > 4096) break;
        text.append(buf, static_cast<std::size_t>(n));
    }
    return text;
}

// The lock file's content, "pid 1234\ncommand srl replicate\nsince 2026-...\n", as
// "srl replicate, pid 1234, since ..." (and the pid).
std::string describe_holder(const std::string& text, long& pid) {
    pid = 0;
    std::string command = "srl", since;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        const std::string_view line(text.data() + pos, end - pos);
        if (line.substr(0, 4) == "pid ") {
            long v = 0;
            for (const char c : line.substr(4)) {
                if (c < '0' || c > '9' || v > 100000000) {
                    v = 0;
                    break;
                }
                v = v * 10 + (c - '0');
            }
            pid = v;
        } else if (line.substr(0, 8) == "command ") {
            command = std::string(line.substr(8));
        } else if (line.substr(0, 6) == "since ") {
            since = std::string(line.substr(6));
        }
        pos = end + 1;
    }
    return command + ", pid " + (pid > 0 ? std::to_string(pid) : std::string("unknown")) +
           (since.empty() ? "" : ", since " + since);
}

}  // namespace

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

DirLock::~DirLock() {
    if (fd_ >= 0) {
        // empty: released in order (a file with a pid and no lock is one a process left behind)
        [[maybe_unused]] const int ignored = ::ftruncate(fd_, 0);
        ::close(fd_);
    }
}

bool DirLock::acquire(const std::string& dir, const std::string& command, std::string* error, std::string* note) {
    const std::string path = lock_path(dir);
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) {
        if (error)
            *error = "cannot write in '" + dir + "' (creating its lock file " + lock_file_name +
                     "): " + host::describe_errno(errno);
        return false;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int err = errno;
        if (err == EWOULDBLOCK) {
            long pid = 0;
            const std::string holder = describe_holder(read_all(fd), pid);
            ::close(fd);
            if (error)
                *error = "'" + dir + "' is in use by " + holder +
                         "; wait for it to finish, or write to another folder";
            return false;
        }
        // a file system without locks (some network mounts): go on, and say so
        if (note)
            *note = "cannot lock '" + dir + "' (" + host::describe_errno(err) +
                    "): nothing stops another srl from writing into it at the same time";
    } else {
        long pid = 0;
        const std::string old = read_all(fd);
        if (!old.empty()) {
            const std::string holder = describe_holder(old, pid);
            if (note)
                *note = "the previous run in '" + dir + "' (" + holder +
                        ") ended without finishing (interrupted, killed or crashed); its completed runs are reused";
        }
    }
    const std::string text = "pid " + std::to_string(::getpid()) + "\ncommand " + command + "\nsince " + utc_now() + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
        const int err = errno;
        ::close(fd);
        if (error) *error = "cannot write the lock file '" + path + "': " + host::describe_errno(err);
        return false;
    }
    fd_ = fd;
    return true;
}

std::optional<std::string> lock_holder(const std::string& dir) {
    const int fd = ::open(lock_path(dir).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    std::optional<std::string> holder;
    if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
        if (errno == EWOULDBLOCK) {
            long pid = 0;
            holder = describe_holder(read_all(fd), pid);
        }
    } else {
        ::flock(fd, LOCK_UN);
    }
    ::close(fd);
    return holder;
}

}  // namespace srl::cli
