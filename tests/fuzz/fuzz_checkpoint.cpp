// SPDX-License-Identifier: MIT
// libFuzzer target for load_checkpoint (<srl/checkpoint.hpp>) in the four scalars (double,
// float, q16_16, q4_12) and the six learners. Any byte string must either be refused with
// invalid_checkpoint or incompatible_checkpoint and leave the agent exactly as it was, or be
// accepted; after an accepted load, 100 trials of random valid input (states and rewards in
// [0, 1]) must give ok from act() with finite actions in [0, 1] and ok from learn() (float and
// double saturate an update that would leave the range), the state must stay inside the range
// (validate()), and the agent's own checkpoint must load again. Any violation aborts, which
// libFuzzer reports as a crash. ASan and UBSan watch every step.
//
// Input: byte 0 chooses the scalar (bits 0-1) and how the rest becomes a checkpoint (bits 2-3),
// byte 1 the learner (mod 6), bytes 2.. the data. So that the CRC does not stop the fuzzer at
// the first check, three of the four modes recompute it:
//   0  the data as the checkpoint, unchanged (the CRC must be right by chance)
//   1  the data with its last 4 bytes replaced by the CRC of the rest (the header is fuzzed)
//   2  a valid header for the agent, the data as the payload (zero-padded), the CRC recomputed
//   3  as 2, but every value moved toward the range the loader accepts (floating point: each
//      exponent capped so that the values' norm is below the bound, or up to 4 times above it,
//      as the data's first byte says; sigma made non-negative, |eps| <= 8 sigma, r_hat in
//      [0, 1]): many accepted loads of extreme states, and refusals around the bound
// SRL_FUZZ_SCALAR=0..3 (environment) fixes the scalar (double, float, q16_16, q4_12), for runs
// per scalar; SRL_FUZZ_STATS=1 prints at exit how many loads were accepted, how many learn()
// calls there were after them and after how many a value was at the saturation bound.
#include <srl/checkpoint.hpp>
#include <srl/learners.hpp>
#include <srl/srl.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace {

void require(bool ok) {
    if (!ok) std::abort();
}

struct Stats {
    unsigned long long inputs[4] = {};
    unsigned long long accepted[4] = {};
    unsigned long long learned[4] = {};
    unsigned long long saturated[4] = {};
};
Stats stats;

void print_stats() {
    const char* names[4] = {"double", "float", "q16_16", "q4_12"};
    for (int s = 0; s < 4; ++s) {
        std::fprintf(stderr,
                     "fuzz_checkpoint: %s: %llu inputs, %llu accepted loads, then %llu learn() calls, all ok, "
                     "%llu of them with a value at the saturation bound\n",
                     names[s], stats.inputs[s], stats.accepted[s], stats.learned[s], stats.saturated[s]);
    }
}

int fixed_scalar() {
    static const int value = [] {
        const char* s = std::getenv("SRL_FUZZ_SCALAR");
        if (s != nullptr && *s >= '0' && *s <= '3' && s[1] == '\0') return *s - '0';
        return -1;
    }();
    return value;
}

// Two snapshots equal bit for bit, field by field (a memcmp of the whole struct would also
// compare its padding).
template <class S> bool same_bits(const S& a, const S& b) {
    return std::memcmp(a.v.data(), b.v.data(), sizeof a.v) == 0 && std::memcmp(a.w.data(), b.w.data(), sizeof a.w) == 0 &&
           std::memcmp(a.sigma.data(), b.sigma.data(), sizeof a.sigma) == 0 &&
           std::memcmp(a.eps.data(), b.eps.data(), sizeof a.eps) == 0 && std::memcmp(&a.r_hat, &b.r_hat, sizeof a.r_hat) == 0 &&
           a.rng == b.rng && a.dither == b.dither && a.trials == b.trials;
}

struct Rng {
    std::uint64_t s;
    std::uint32_t next() {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<std::uint32_t>(s >> 32);
    }
};

// A value's bits moved into the loader's range (mode 3): floating types keep sign and
// mantissa and take an exponent below the limit; fixed point is in range as it is.
template <class T> T into_range(T x, int limit_log2) {
    if constexpr (std::is_floating_point_v<T>) {
        using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
        constexpr int mant = std::numeric_limits<T>::digits - 1;
        constexpr int bias = std::numeric_limits<T>::max_exponent - 1;
        U u = 0;
        std::memcpy(&u, &x, sizeof u);
        const auto e = static_cast<int>((u >> mant) & ((U{1} << (sizeof(T) * 8 - 1 - mant)) - 1U));
        const int top = bias + limit_log2 - 1;  // the largest exponent field below 2^limit
        const int e2 = e % (top + 1);
        u = static_cast<U>((u & ~(((U{1} << (sizeof(T) * 8 - 1 - mant)) - 1U) << mant)) | (static_cast<U>(e2) << mant));
        std::memcpy(&x, &u, sizeof u);
        return x;
    } else {
        (void)limit_log2;
        return x;
    }
}

template <class A> void make_in_range(typename A::Snapshot& st, unsigned over) {
    using T = typename A::scalar_type;
    constexpr std::size_t n = A::hidden * A::fan_in + A::outputs * A::hidden + A::sigma_count;
    constexpr int log2_n = [] {
        int c = 0;
        while ((std::size_t{1} << c) < n) ++c;
        return c;
    }();
    // n values below 2^(K - (log2_n + 1) / 2 - 1) have a norm below 2^K; `over` (0-2) raises the cap
    const int value_log2 = [over] {
        if constexpr (srl::detail::state_range<T>::bounded) {
            return srl::detail::state_range<T>::value_log2 - (log2_n + 1) / 2 - 1 + static_cast<int>(over);
        } else {
            (void)over;
            return 0;
        }
    }();
    for (auto& x : st.v) x = into_range(x, value_log2);
    for (auto& x : st.w) x = into_range(x, value_log2);
    const T zero{};
    const T one = srl::scalar_traits<T>::from_double(1.0);
    for (std::size_t s = 0; s < A::sigma_count; ++s) {
        T sg = into_range(st.sigma[s], value_log2);
        if (sg < zero) sg = -sg;  // fixed point: -lowest() saturates to max()
        st.sigma[s] = sg;
        // eps: sigma times a factor in [-8, 8) from eps's own bits
        T e = st.eps[s];
        if constexpr (std::is_floating_point_v<T>) {
            std::uint32_t b = 0;
            std::memcpy(&b, &e, sizeof b);
            e = sg * (static_cast<T>(b >> 8) / T(16777216.0) * T(16) - T(8));
        } else {
            constexpr auto max_raw = static_cast<std::int64_t>(std::numeric_limits<typename T::rep>::max());
            const std::int64_t eight_sigma = 8 * static_cast<std::int64_t>(sg.raw());
            const std::int64_t lim = eight_sigma < max_raw ? eight_sigma : max_raw;
            const auto r = static_cast<std::int64_t>(e.raw());
            e = T::from_raw(static_cast<typename T::rep>(lim == 0 ? 0 : r % (lim + 1)));  // |eps| <= 8 sigma
        }
        st.eps[s] = e;
    }
    T r = st.r_hat;
    if (!(r >= zero && r <= one)) {
        if constexpr (std::is_floating_point_v<T>) {
            r = std::isfinite(r) ? std::fabs(std::fmod(r, T(1))) : T(0.5);
        } else {
            r = T::from_raw(static_cast<typename T::rep>(static_cast<std::uint32_t>(r.raw()) % static_cast<std::uint32_t>(one.raw())));
        }
    }
    st.r_hat = r;
}

// Whether a v, w or sigma of st is at the saturation bound of docs/RELIABILITY.md,
// B = 2^(K - floor((ceil(log2 N) + 3) / 2)) (float and double; fixed point: never).
template <class A> bool at_saturation(const typename A::Snapshot& st) {
    using T = typename A::scalar_type;
    if constexpr (std::is_floating_point_v<T>) {
        constexpr std::size_t n = A::hidden * A::fan_in + A::outputs * A::hidden + A::sigma_count;
        int c = 0;
        while ((std::size_t{1} << c) < n) ++c;
        const T b = std::ldexp(T(1), srl::detail::state_range<T>::value_log2 - (c + 3) / 2);
        bool at = false;
        for (T x : st.v) at = at || std::fabs(x) == b;
        for (T x : st.w) at = at || std::fabs(x) == b;
        for (T x : st.sigma) at = at || x == b;
        return at;
    } else {
        (void)st;
        return false;
    }
}

template <class A> void exercise(const std::uint8_t* data, std::size_t size, unsigned mode, int scalar) {
    using T = typename A::scalar_type;
    using tr = srl::scalar_traits<T>;
    constexpr std::size_t n = srl::checkpoint_size<A>;
    A agent(srl::Params<T>{}, 1);
    std::vector<std::uint8_t> bytes;
    switch (mode) {
        case 0:
        case 1:
            bytes.assign(data, data + size);
            if (mode == 1 && bytes.size() >= 4) {
                const std::uint32_t c = srl::crc32(bytes.data(), bytes.size() - 4);
                for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(c >> (8 * i));
            }
            break;
        default: {
            bytes.assign(n, 0);
            A fresh(srl::Params<T>{}, 2);
            require(srl::save_checkpoint(fresh, bytes.data(), bytes.size()) == srl::Status::ok);
            const std::size_t payload = n - srl::checkpoint_format::header_size - srl::checkpoint_format::crc_size;
            std::memcpy(bytes.data() + srl::checkpoint_format::header_size, data, size < payload ? size : payload);
            if (mode == 3) {
                // decode, move into range, encode again (through a scratch agent's snapshot layout)
                typename A::Snapshot st{};
                srl::detail::ckpt::layout<A>::read_payload(bytes.data() + srl::checkpoint_format::header_size, st);
                make_in_range<A>(st, size > 0 ? data[0] % 3U : 0U);
                st.dither = std::is_floating_point_v<T> ? 0U : st.dither;
                srl::detail::ckpt::layout<A>::write_payload(bytes.data() + srl::checkpoint_format::header_size, st);
            }
            const std::uint32_t c = srl::crc32(bytes.data(), n - 4);
            for (int i = 0; i < 4; ++i) bytes[n - 4 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(c >> (8 * i));
        }
    }

    const typename A::Snapshot before = agent.snapshot();
    const srl::Status status_before = agent.status();
    const srl::Status s = srl::load_checkpoint(agent, bytes.data(), bytes.size());
    if (s != srl::Status::ok) {
        require(s == srl::Status::invalid_checkpoint || s == srl::Status::incompatible_checkpoint);
        require(same_bits(agent.snapshot(), before));
        require(agent.status() == status_before);
        return;
    }
    ++stats.accepted[scalar];
    Rng g{srl::crc32(data, size) | 1ULL};
    for (int t = 0; t < 100; ++t) {
        typename A::state_type x{};
        for (T& v : x) v = tr::uniform01(g.next());
        typename A::action_type o{};
        require(agent.act(x, o) == srl::Status::ok);
        for (T v : o) require(tr::is_finite(v) && v >= T{} && v <= tr::from_double(1.0));
        require(agent.learn(tr::uniform01(g.next())) == srl::Status::ok);
        const typename A::Snapshot now = agent.snapshot();
        require(A::validate(now) == srl::Status::ok);
        ++stats.learned[scalar];
        if (at_saturation<A>(now)) ++stats.saturated[scalar];
    }
    // the agent's own checkpoint loads again
    std::vector<std::uint8_t> again(n);
    require(srl::save_checkpoint(agent, again.data(), again.size()) == srl::Status::ok);
    A other(srl::Params<T>{}, 3);
    require(srl::load_checkpoint(other, again.data(), again.size()) == srl::Status::ok);
}

template <class T> void dispatch_learner(const std::uint8_t* data, std::size_t size, unsigned mode, unsigned learner, int scalar) {
    unsigned index = 0;
    srl::for_each_learner([&](auto id) {
        constexpr srl::LearnerId L = decltype(id)::value;
        if (index++ == learner) exercise<srl::AgentOf<L, T, 2, 3, 2>>(data, size, mode, scalar);
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool registered = [] {
        const char* s = std::getenv("SRL_FUZZ_STATS");
        if (s != nullptr && *s == '1') std::atexit(print_stats);
        return true;
    }();
    (void)registered;
    if (size < 2) return 0;
    const int fixed = fixed_scalar();
    const int scalar = fixed >= 0 ? fixed : static_cast<int>(data[0] & 3U);
    const unsigned mode = (data[0] >> 2) & 3U;
    const unsigned learner = data[1] % 6U;
    ++stats.inputs[scalar];
    switch (scalar) {
        case 0: dispatch_learner<double>(data + 2, size - 2, mode, learner, scalar); break;
        case 1: dispatch_learner<float>(data + 2, size - 2, mode, learner, scalar); break;
        case 2: dispatch_learner<srl::q16_16>(data + 2, size - 2, mode, learner, scalar); break;
        default: dispatch_learner<srl::q4_12>(data + 2, size - 2, mode, learner, scalar); break;
    }
    return 0;
}
