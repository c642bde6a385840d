// SPDX-License-Identifier: MIT
// Internal: the envelope every part file shares (parts.cpp; the replication's parts and the
// studies'): an 8-byte magic, a little-endian body, and an FNV-1a checksum (u64) of everything
// before it; written atomically, read with its size checked before anything is read.
#pragma once

#include <srl/host/experiment.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace srl::host::detail {

std::uint64_t fnv1a(const std::string& bytes, std::size_t n);

inline void put(std::string& out, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFFU));
}
inline void put_f64(std::string& out, double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, sizeof u);
    put(out, u, 8);
}
/// Appends the checksum of everything in `bytes`.
inline void seal(std::string& bytes) { put(bytes, fnv1a(bytes, bytes.size()), 8); }

/// Reads the fields of a part after its magic.
class Reader {
public:
    explicit Reader(const std::string& b) : bytes_(b) {}
    bool get(std::uint64_t& v, int n) {
        if (pos_ + static_cast<std::size_t>(n) > bytes_.size()) return false;
        v = 0;
        for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_++])) << (8 * i);
        return true;
    }
    bool get_f64(double& d) {
        std::uint64_t u = 0;
        if (!get(u, 8)) return false;
        std::memcpy(&d, &u, sizeof d);
        return true;
    }
    std::size_t pos() const { return pos_; }
    /// The checksum that follows the fields read so far matches them.
    bool checksum_ok() {
        const std::size_t body = pos_;
        std::uint64_t sum = 0;
        return get(sum, 8) && sum == fnv1a(bytes_, body);
    }

private:
    const std::string& bytes_;
    std::size_t pos_ = 8;  // after the magic
};

/// A part file's bytes, read when it has exactly `expected` bytes and begins with `magic` (8
/// characters); otherwise `state` and `error` ("'PATH': <reason>") say why not.
struct PartBytes {
    std::string bytes;
    PartState state = PartState::missing;
    std::string error;
};
PartBytes read_part_bytes(const std::string& path, std::string_view magic, std::uint64_t expected);

}  // namespace srl::host::detail
