// SPDX-License-Identifier: MIT
// What the benchmark programs share besides the runners (bench_common.hpp): the timing of a
// figure (thread CPU time, the median of repetitions after a calibration) and the machine's
// description. Figures only: nothing here passes or fails.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <ctime>
#include <fstream>
#include <sched.h>
#include <string>
#include <unistd.h>
#include <vector>

// The build's flags and type, for the programs' headers (host/bench/CMakeLists.txt sets them).
#ifndef SRL_BENCH_FLAGS
#define SRL_BENCH_FLAGS "?"
#endif
#ifndef SRL_BENCH_BUILD_TYPE
#define SRL_BENCH_BUILD_TYPE "?"
#endif

namespace srl::bench {

// ------------------------------------------------------------------ timing
struct Options {
    int reps = 7;
    double seconds = 0.05;
    std::size_t rows = 20000;
};

inline double cpu_now() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// The compiler must assume `v` is read / may have changed (GCC and Clang inline asm).
template <class T> inline void keep(const T& v) noexcept { __asm__ __volatile__("" : : "m"(v) : "memory"); }
template <class T> inline T opaque(T v) noexcept {
    __asm__ __volatile__("" : "+m"(v) : : "memory");
    return v;
}

struct Timing {
    double median = 0, min = 0, max = 0;  // ns per unit
    double spread() const noexcept { return median > 0 ? (max - min) / median : 0; }
};

/// ns per unit of `run(k)`, which performs k calls of `units_per_call` units each:
/// k is calibrated so one repetition takes about opt.seconds, then opt.reps repetitions.
template <class Run> Timing measure(Run&& run, double units_per_call, const Options& opt) {
    std::uint64_t k = 1;
    for (;;) {
        const double t0 = cpu_now();
        run(k);
        const double t = cpu_now() - t0;
        if (t >= opt.seconds / 8 || k > (std::uint64_t{1} << 40)) {
            const double scale = opt.seconds / std::max(t, 1e-9);
            k = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(static_cast<double>(k) * scale));
            break;
        }
        k *= 2;
    }
    std::vector<double> ns;
    for (int r = 0; r < opt.reps; ++r) {
        const double t0 = cpu_now();
        run(k);
        const double t = cpu_now() - t0;
        ns.push_back(t * 1e9 / (static_cast<double>(k) * units_per_call));
    }
    std::sort(ns.begin(), ns.end());
    const std::size_t n = ns.size();
    Timing out;
    out.median = n % 2 == 1 ? ns[n / 2] : 0.5 * (ns[n / 2 - 1] + ns[n / 2]);
    out.min = ns.front();
    out.max = ns.back();
    return out;
}

// ------------------------------------------------------------------ the machine
inline std::string first_line_with(const char* path, const char* key) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(key, 0) == 0) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(colon + 2);
        }
    }
    return "?";
}

inline std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

inline long cores_available() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
    return sysconf(_SC_NPROCESSORS_ONLN);
}

}  // namespace srl::bench
