// SPDX-License-Identifier: MIT
#include <srl/host/files.hpp>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <new>
#include <system_error>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace srl::host {
namespace {

std::string quote(const std::string& path) { return "'" + path + "'"; }

std::string parent_of(const std::string& path) {
    const std::string dir = std::filesystem::path(path).parent_path().string();
    return dir.empty() ? "." : dir;
}

// close() that reports its error (a deferred write error of NFS, for one) and is not retried
// on EINTR (Linux releases the descriptor whatever close returns).
int close_checked(int fd) { return ::close(fd) == 0 ? 0 : errno; }

}  // namespace

std::string describe_errno(int err) {
    std::string s = std::strerror(err);
    if (const char* name = ::strerrorname_np(err)) s += std::string(" (") + name + ")";
    return s;
}

bool sync_directory(const std::string& dir, std::string* error) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) {
        if (error) *error = "cannot open the folder " + quote(dir) + " to sync it: " + describe_errno(errno);
        return false;
    }
    int err = ::fsync(fd) == 0 ? 0 : errno;
    // Some file systems cannot sync a folder (EINVAL): the rename is then as durable as they allow.
    if (err == EINVAL || err == ENOTSUP) err = 0;
    const int close_err = close_checked(fd);
    if (err == 0) err = close_err;
    if (err != 0) {
        if (error) *error = "cannot sync the folder " + quote(dir) + ": " + describe_errno(err);
        return false;
    }
    return true;
}

bool write_file_atomic(const std::string& path, std::string_view content, std::string* error) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path target(path);
    const std::string dir = parent_of(path);
    const std::string tmp = (std::filesystem::path(dir) / (std::string(temporary_prefix) + target.filename().string() +
                                                            "-" + std::to_string(::getpid()) + "-" +
                                                            std::to_string(counter++)))
                                .string();
    // "cannot write 'PATH'<how>: <reason>"
    auto fail = [&](const std::string& how, int err, bool remove) {
        if (remove) ::unlink(tmp.c_str());
        if (error) *error = "cannot write " + quote(path) + how + ": " + describe_errno(err);
        return false;
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) return fail(" (creating a new file in " + quote(dir) + ")", errno, false);
    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            return fail("", err, true);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        return fail(" (fsync)", err, true);
    }
    if (const int err = close_checked(fd)) return fail(" (close)", err, true);
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        struct stat st{};
        if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
            return fail(": a folder has its name", err, true);
        return fail(" (renaming the new file over it)", err, true);
    }
    std::string why;
    if (!sync_directory(dir, &why)) {
        if (error) *error = "wrote " + quote(path) + " but " + why;
        return false;
    }
    return true;
}

std::size_t remove_temporaries(const std::string& dir) {
    std::size_t removed = 0;
    DIR* d = ::opendir(dir.c_str());
    if (d == nullptr) return 0;
    while (const dirent* e = ::readdir(d)) {
        const std::string_view name(e->d_name);
        if (name.substr(0, temporary_prefix.size()) != temporary_prefix) continue;
        const std::string full = (std::filesystem::path(dir) / std::string(name)).string();
        struct stat st{};
        if (::lstat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::unlink(full.c_str()) == 0) ++removed;
    }
    ::closedir(d);
    return removed;
}

ReadFileResult read_file(const std::string& path, std::size_t max_bytes) {
    ReadFileResult r;
    auto fail = [&](ReadFailure f, const std::string& why) {
        r.content.reset();
        r.failure = f;
        r.reason = why;
        r.error = quote(path) + ": " + why;
        return r;
    };
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        return fail(err == ENOENT ? ReadFailure::missing : ReadFailure::io, "cannot open the file: " + describe_errno(err));
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st{};
    if (::fstat(fd, &st) != 0) return fail(ReadFailure::io, "cannot stat: " + describe_errno(errno));
    if (S_ISDIR(st.st_mode)) return fail(ReadFailure::not_a_file, "is a folder, not a file");
    if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
        return fail(ReadFailure::too_large, "is " + std::to_string(st.st_size) + " bytes, more than the " +
                                                std::to_string(max_bytes) + " allowed");
    }
    try {
        std::string content;
        if (S_ISREG(st.st_mode)) content.reserve(static_cast<std::size_t>(st.st_size));
        std::array<char, 65536> chunk;
        for (;;) {
            const ssize_t n = ::read(fd, chunk.data(), chunk.size());
            if (n < 0) {
                if (errno == EINTR) continue;
                return fail(ReadFailure::io, "cannot read: " + describe_errno(errno));
            }
            if (n == 0) break;
            if (content.size() + static_cast<std::size_t>(n) > max_bytes) {
                return fail(ReadFailure::too_large, "more than the " + std::to_string(max_bytes) +
                                                        " bytes allowed (an endless device or pipe?)");
            }
            content.append(chunk.data(), static_cast<std::size_t>(n));
        }
        r.content = std::move(content);
        return r;
    } catch (const std::bad_alloc&) {
        return fail(ReadFailure::out_of_memory, "out of memory while reading it");
    } catch (const std::length_error&) {
        return fail(ReadFailure::out_of_memory, "out of memory while reading it");
    }
}

// ------------------------------------------------------------------------- SHA-256, FIPS 180-4
namespace {

constexpr std::uint32_t k256[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

constexpr std::uint32_t rotr(std::uint32_t x, unsigned n) { return (x >> n) | (x << (32U - n)); }

void compress(std::array<std::uint32_t, 8>& h, const unsigned char* block) {
    std::uint32_t w[64];
    for (unsigned i = 0; i < 16; ++i)
        w[i] = static_cast<std::uint32_t>(block[4 * i]) << 24 | static_cast<std::uint32_t>(block[4 * i + 1]) << 16 |
               static_cast<std::uint32_t>(block[4 * i + 2]) << 8 | static_cast<std::uint32_t>(block[4 * i + 3]);
    for (unsigned i = 16; i < 64; ++i) {
        const std::uint32_t s0 = rotr(w[i - 15], 7) ^ rotr(w[i - 15], 18) ^ (w[i - 15] >> 3);
        const std::uint32_t s1 = rotr(w[i - 2], 17) ^ rotr(w[i - 2], 19) ^ (w[i - 2] >> 10);
        w[i] = w[i - 16] + s0 + w[i - 7] + s1;
    }
    std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4], f = h[5], g = h[6], hh = h[7];
    for (unsigned i = 0; i < 64; ++i) {
        const std::uint32_t t1 = hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k256[i] + w[i];
        const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
        hh = g;
        g = f;
        f = e;
        e = d + t1;
        d = c;
        c = b;
        b = a;
        a = t1 + t2;
    }
    h[0] += a;
    h[1] += b;
    h[2] += c;
    h[3] += d;
    h[4] += e;
    h[5] += f;
    h[6] += g;
    h[7] += hh;
}

}  // namespace

Sha256::Sha256() noexcept
    : h_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19},
      block_{} {}

void Sha256::update(std::string_view data) noexcept {
    const auto* p = reinterpret_cast<const unsigned char*>(data.data());
    std::size_t n = data.size();
    bytes_ += n;
    if (used_ != 0) {
        const std::size_t take = n < 64 - used_ ? n : 64 - used_;
        std::memcpy(block_.data() + used_, p, take);
        used_ += take;
        p += take;
        n -= take;
        if (used_ < 64) return;
        compress(h_, block_.data());
        used_ = 0;
    }
    for (; n >= 64; p += 64, n -= 64) compress(h_, p);
    if (n != 0) std::memcpy(block_.data(), p, n);
    used_ = n;
}

std::string Sha256::hex() {
    // the padding: 0x80, zeros, the length in bits as a big-endian 64-bit number
    const std::uint64_t bits = bytes_ * 8U;
    block_[used_++] = 0x80;
    if (used_ > 56) {
        std::memset(block_.data() + used_, 0, 64 - used_);
        compress(h_, block_.data());
        used_ = 0;
    }
    std::memset(block_.data() + used_, 0, 56 - used_);
    for (unsigned b = 0; b < 8; ++b) block_[63 - b] = static_cast<unsigned char>(bits >> (8 * b));
    compress(h_, block_.data());
    static constexpr char digits[] = "0123456789abcdef";
    std::string out;
    out.reserve(64);
    for (const std::uint32_t word : h_)
        for (int shift = 28; shift >= 0; shift -= 4) out += digits[(word >> shift) & 0xFU];
    return out;
}

std::string sha256_hex(std::string_view data) {
    Sha256 sha;
    sha.update(data);
    return sha.hex();
}

bool sha256_file(const std::string& path, std::string& hex, std::uint64_t& bytes, std::string* error) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        if (error) *error = quote(path) + ": cannot open the file: " + describe_errno(errno);
        return false;
    }
    Sha256 sha;
    bytes = 0;
    std::array<char, 65536> chunk;
    for (;;) {
        const ssize_t n = ::read(fd, chunk.data(), chunk.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            const int err = errno;
            ::close(fd);
            if (error) *error = quote(path) + ": cannot read: " + describe_errno(err);
            return false;
        }
        if (n == 0) break;
        sha.update(std::string_view(chunk.data(), static_cast<std::size_t>(n)));
        bytes += static_cast<std::uint64_t>(n);
    }
    ::close(fd);
    hex = sha.hex();
    return true;
}

}  // namespace srl::host
