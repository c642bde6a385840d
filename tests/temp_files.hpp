// SPDX-License-Identifier: MIT
// Test helpers for files: a fresh directory per test program (removed at exit), and whole-file
// reads and writes.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

namespace srl_test {

/// A fresh directory for this process, named after the test program; removed at exit.
inline const std::filesystem::path& temp_dir(const char* program) {
    struct Dir {
        std::filesystem::path path;
        explicit Dir(const char* name) {
            path = std::filesystem::temp_directory_path() / (std::string(name) + "_" + std::to_string(::getpid()));
            std::filesystem::remove_all(path);
            std::filesystem::create_directories(path);
        }
        ~Dir() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };
    static Dir dir(program);
    return dir.path;
}

/// The bytes of file `p` ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Writes `text` to file `p`, replacing it; returns the path as a string.
inline std::string write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    return p.string();
}

}  // namespace srl_test
