// SPDX-License-Identifier: MIT
// The lock on an output folder: one srl process writes into a folder at a time. It is an
// flock() on DIR/.srl-lock, which holds the pid and the command of the process holding it;
// the kernel releases it when that process ends in any way, so a lock file left by a process
// that was killed or crashed is no lock and is taken over (with a note).
#pragma once

#include <optional>
#include <string>

namespace srl::cli {

inline constexpr const char* lock_file_name = ".srl-lock";

class DirLock {
public:
    DirLock() = default;
    DirLock(const DirLock&) = delete;
    DirLock& operator=(const DirLock&) = delete;
    ~DirLock();  // releases

    /// Locks `dir` (an existing folder) for `command` ("srl replicate"). False with *error when
    /// another process holds it ("'DIR' is in use by srl replicate, pid 1234, since ...") or the
    /// lock file cannot be written. *note says when the lock file of a process that ended
    /// without releasing it was taken over, or when the file system cannot lock.
    bool acquire(const std::string& dir, const std::string& command, std::string* error, std::string* note);

private:
    int fd_ = -1;
};

/// Who holds the lock of `dir`, when a running process does: "srl replicate, pid 1234, since ...".
std::optional<std::string> lock_holder(const std::string& dir);

/// The time now, as 2026-12-22T10:00:00Z (the lock's "since", the manifests' times).
std::string utc_now();

}  // namespace srl::cli
