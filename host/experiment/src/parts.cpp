// SPDX-License-Identifier: MIT
// Part files: one completed task, so an interrupted or sharded replication can
// be resumed or merged without recomputing anything. Little-endian, versioned,
// with an FNV-1a checksum over everything before it; written atomically and durably
// (write_file_atomic). The configuration hash covers the source hash, so parts of other code
// are never reused. The envelope (magic, checksum, the checked read) is shared with the
// studies' parts (part_bytes.hpp).
//
//   "SRLPART1" | u64 config hash | u8 arm | u8 shape | u32 run | u32 trials | u32 learners
//   | learners x 3 windows x (f64 mean, f64 sd) | learners x trials x u32 reward | u64 checksum
#include <srl/host/experiment.hpp>

#include "part_bytes.hpp"

#include <cerrno>
#include <cstring>
#include <iterator>

#include <sys/stat.h>

namespace srl::host {
namespace detail {

std::uint64_t fnv1a(const std::string& bytes, std::size_t n) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::size_t i = 0; i < n; ++i) {
        h ^= static_cast<unsigned char>(bytes[i]);
        h *= 0x100000001b3ULL;
    }
    return h;
}

PartBytes read_part_bytes(const std::string& path, std::string_view magic, std::uint64_t expected) {
    PartBytes out;
    auto fail = [&](PartState state, const std::string& why) {
        out.state = state;
        out.error = "'" + path + "': " + why;
        return out;
    };
    struct stat st{};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return fail(PartState::missing, "missing");
        return fail(PartState::blocked, "cannot read it: " + describe_errno(errno));
    }
    if (!S_ISREG(st.st_mode))
        return fail(PartState::blocked, std::string(S_ISDIR(st.st_mode) ? "a folder" : "not a regular file") +
                                            " has the name of a part file; remove it");
    if (static_cast<std::uint64_t>(st.st_size) != expected)
        return fail(PartState::invalid, "wrong size (" + std::to_string(st.st_size) + " bytes, expected " +
                                            std::to_string(expected) + "): truncated or from another configuration");
    ReadFileResult file = read_file(path, static_cast<std::size_t>(expected));
    if (!file.content) {
        return fail(file.failure == ReadFailure::missing ? PartState::missing : PartState::invalid, file.reason);
    }
    if (file.content->size() != expected)
        return fail(PartState::invalid, "wrong size (" + std::to_string(file.content->size()) + " bytes, expected " +
                                            std::to_string(expected) + "): changed while read");
    if (magic.size() != 8 || file.content->compare(0, 8, magic) != 0) return fail(PartState::invalid, "not an srl part file");
    out.bytes = std::move(*file.content);
    out.state = PartState::ok;
    return out;
}

}  // namespace detail

namespace {

constexpr std::string_view magic = "SRLPART1";
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr bool little_endian = true;  // a u32 in memory is its little-endian bytes
#else
constexpr bool little_endian = false;
#endif
using detail::put;
using detail::put_f64;
using detail::Reader;

}  // namespace

std::string part_name(DataSetId dataset, std::size_t run) {
    return std::string(to_string(dataset.arm)) + "-" + std::string(to_string(dataset.shape)) + "-run" +
           std::to_string(run) + ".part";
}

std::uint64_t part_size(std::size_t trials, std::size_t learners) noexcept {
    return 8 + 8 + 1 + 1 + 4 + 4 + 4 + static_cast<std::uint64_t>(learners) * window_count * 16 +
           static_cast<std::uint64_t>(learners) * trials * 4 + 8;
}

std::string encode_part(std::uint64_t hash, const TaskResult& r) {
    std::string b(magic);
    const std::size_t trials = r.learners.empty() ? 0 : r.learners[0].rewards.size();
    b.reserve(static_cast<std::size_t>(part_size(trials, r.learners.size())));
    put(b, hash, 8);
    put(b, static_cast<std::uint64_t>(r.dataset.arm), 1);
    put(b, static_cast<std::uint64_t>(r.dataset.shape), 1);
    put(b, r.run, 4);
    put(b, trials, 4);
    put(b, r.learners.size(), 4);
    for (const LearnerResult& l : r.learners)
        for (const WindowStats& w : l.windows) {
            put_f64(b, w.mean);
            put_f64(b, w.sd);
        }
    // the rewards, little-endian, written in place (a push_back per byte was a fifth of a
    // replication's time outside the learners)
    std::size_t at = b.size();
    b.resize(at + r.learners.size() * trials * 4);
    for (const LearnerResult& l : r.learners) {
        if (little_endian && l.rewards.size() == trials) {  // the bytes as they are in memory
            std::memcpy(&b[at], l.rewards.data(), trials * 4);
            at += trials * 4;
            continue;
        }
        for (std::size_t t = 0; t < trials; ++t, at += 4) {
            const std::uint32_t v = t < l.rewards.size() ? l.rewards[t] : 0U;
            b[at] = static_cast<char>(v & 0xFFU);
            b[at + 1] = static_cast<char>((v >> 8) & 0xFFU);
            b[at + 2] = static_cast<char>((v >> 16) & 0xFFU);
            b[at + 3] = static_cast<char>(v >> 24);
        }
    }
    detail::seal(b);
    return b;
}

bool write_part(const std::string& path, std::uint64_t hash, const TaskResult& r, std::string* error) {
    for (const LearnerResult& l : r.learners) {
        if (l.rewards.size() != r.learners[0].rewards.size()) {
            if (error) *error = "internal: learners with different trial counts";
            return false;
        }
    }
    return write_file_atomic(path, encode_part(hash, r), error);
}

PartRead read_part(const std::string& path, std::uint64_t hash, std::size_t trials, std::size_t learner_total) {
    PartRead out;
    auto fail = [&](PartState state, const std::string& why) {
        out.state = state;
        out.error = "'" + path + "': " + why;
        return out;
    };
    detail::PartBytes file = detail::read_part_bytes(path, magic, part_size(trials, learner_total));
    if (file.state != PartState::ok) {
        out.state = file.state;
        out.error = std::move(file.error);
        return out;
    }
    const std::string& b = file.bytes;
    Reader rd(b);
    std::uint64_t h = 0, arm = 0, shape = 0, run = 0, n = 0, learners = 0;
    rd.get(h, 8);
    rd.get(arm, 1);
    rd.get(shape, 1);
    rd.get(run, 4);
    rd.get(n, 4);
    rd.get(learners, 4);
    if (h != hash)
        return fail(PartState::invalid,
                    "from another configuration (trials, seed, scalar, learners, version or source code differ)");
    if (n != trials || learners != learner_total || arm >= std::size(all_arms) || shape >= std::size(all_shapes))
        return fail(PartState::invalid, "header does not match");
    TaskResult r;
    r.dataset = {static_cast<Arm>(arm), static_cast<Shape>(shape)};
    r.run = static_cast<std::size_t>(run);
    r.learners.resize(learner_total);
    for (LearnerResult& l : r.learners)
        for (WindowStats& w : l.windows) {
            rd.get_f64(w.mean);
            rd.get_f64(w.sd);
        }
    for (LearnerResult& l : r.learners) {
        l.rewards.resize(trials);
        for (std::uint32_t& q : l.rewards) {
            std::uint64_t v = 0;
            rd.get(v, 4);
            q = static_cast<std::uint32_t>(v);
        }
    }
    if (!rd.checksum_ok()) return fail(PartState::invalid, "checksum mismatch: the file is corrupt");
    out.state = PartState::ok;
    out.result = std::move(r);
    return out;
}

}  // namespace srl::host
