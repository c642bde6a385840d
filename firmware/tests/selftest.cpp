// SPDX-License-Identifier: MIT
// Firmware self-test: the runtime (startup, .data/.bss, static constructors, libgcc
// arithmetic), the text formatting, the CSV parser and semihosting file reading, each
// checked against values derived by hand (IEEE-754 encodings, decimal expansions).
// Usage under QEMU: -append "<path of tests/data/hello.txt>"
// Prints one "ok"/"FAIL" line per check to standard output; exits with the failure count.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "srl/srl.hpp"
#include "srl_fw/console.hpp"
#include "srl_io/csv.hpp"
#include "srl_fw/runtime.hpp"
#include "srl_io/text.hpp"

namespace {

srl_fw::OutputFile out;
int failures = 0;

void check(bool passed, const char* name) {
    srl_io::Line line;
    line.str(passed ? "ok   " : "FAIL ").str(name).put('\n');
    out.write(line);
    if (!passed) {
        ++failures;
    }
}

template <std::size_t N>
bool same(const srl_io::BasicLine<N>& line, const char* expected) {
    const char* s = line.c_str();
    while (*s != '\0' && *s == *expected) {
        ++s;
        ++expected;
    }
    return *s == *expected;
}

// Startup code: .data gets its initial value, .bss is zero, constructors run.
volatile std::uint32_t data_word = 0x12345678U;
volatile std::uint32_t bss_words[32];
struct Constructed {
    Constructed() { value = 0xC0FFEEU; }
    volatile std::uint32_t value;
};
Constructed constructed;

// Values hidden from the optimiser so the arithmetic really runs on the target.
volatile float f_one_tenth = 0.1f;
volatile float f_two_tenths = 0.2f;
volatile float f_one = 1.0f;
volatile float f_three = 3.0f;
volatile double d_one = 1.0;
volatile double d_ten = 10.0;
volatile std::uint64_t u64_max = 0xFFFFFFFFFFFFFFFFULL;
volatile std::int32_t i32_neg = -7;

struct StringSource {
    const char* p;
    int get() { return *p == '\0' ? -1 : static_cast<unsigned char>(*p++); }
};

void test_runtime() {
    check(data_word == 0x12345678U, "startup: .data initialised from flash");
    bool zero = true;
    for (auto& w : bss_words) {
        zero = zero && w == 0U;
    }
    check(zero, "startup: .bss zeroed");
    check(constructed.value == 0xC0FFEEU, "startup: static constructor ran");
    check(u64_max / 10U == 1844674407370955161ULL, "libgcc: 64-bit unsigned division");
    check(u64_max % 10U == 5U, "libgcc: 64-bit unsigned remainder");
    check(i32_neg / 2 == -3 && i32_neg % 2 == -1, "libgcc: 32-bit signed division truncates");
}

void test_text() {
    srl_io::Line l;
    check(same(l.dec(0), "0"), "text: dec 0");
    l.clear();
    check(same(l.dec(18446744073709551615ULL), "18446744073709551615"), "text: dec 2^64-1");
    l.clear();
    check(same(l.dec_signed(INT64_MIN), "-9223372036854775808"), "text: dec_signed INT64_MIN");
    l.clear();
    check(same(l.dec_signed(-42), "-42"), "text: dec_signed -42");
    l.clear();
    check(same(l.hex(0xDEADBEEFU, 8), "deadbeef"), "text: hex 8 digits");
    l.clear();
    check(same(l.hex(0x1U, 4), "0001"), "text: hex zero padding");
    srl_io::BasicLine<4> small;
    small.str("abcdef");
    check(same(small, "abc") && small.overflowed(), "text: overflow truncates and is flagged");
    // IEEE-754 single: 1 = 0x3f800000, -2.5 = 0xc0200000, 0.1 rounds to 0x3dcccccd.
    check(srl_io::raw_bits(1.0f) == 0x3f800000U, "bits: 1.0f");
    check(srl_io::raw_bits(-2.5f) == 0xc0200000U, "bits: -2.5f");
    check(srl_io::raw_bits(static_cast<float>(f_one_tenth)) == 0x3dcccccdU, "bits: 0.1f");
    check(srl_io::raw_bits(static_cast<double>(d_one)) == 0x3ff0000000000000ULL, "bits: 1.0 (double)");
    // 0.1f + 0.2f = 0x3e99999a (rounded to nearest even); 1/3 = 0x3eaaaaab; 1.0/10.0 = 0x3fb999999999999a.
    check(srl_io::raw_bits(static_cast<float>(f_one_tenth + f_two_tenths)) == 0x3e99999aU, "float: 0.1f + 0.2f");
    check(srl_io::raw_bits(static_cast<float>(f_one / f_three)) == 0x3eaaaaabU, "float: 1.0f / 3.0f");
    check(srl_io::raw_bits(static_cast<double>(d_one / d_ten)) == 0x3fb999999999999aULL, "double: 1.0 / 10.0");
}

void test_csv() {
    StringSource good{"# comment\nx1,x2,t1\n0.5, 0.25 ,1\r\n\n-1.5e-1,2E2,.125\n1e-3,0.1,00007\n"};
    srl_io::CsvReader<StringSource> csv(good);
    std::array<double, 3> row{};
    bool ok = csv.read_row(row) == srl_io::CsvResult::row;
    check(ok && srl_io::raw_bits(row[0]) == 0x3fe0000000000000ULL && srl_io::raw_bits(row[1]) == 0x3fd0000000000000ULL &&
              srl_io::raw_bits(row[2]) == 0x3ff0000000000000ULL,
          "csv: header and comment skipped, 0.5 0.25 1");
    ok = csv.read_row(row) == srl_io::CsvResult::row;
    // -0.15 = 0xbfc3333333333333, 200 = 0x4069000000000000, 0.125 = 0x3fc0000000000000
    check(ok && srl_io::raw_bits(row[0]) == 0xbfc3333333333333ULL && srl_io::raw_bits(row[1]) == 0x4069000000000000ULL &&
              srl_io::raw_bits(row[2]) == 0x3fc0000000000000ULL,
          "csv: blank line skipped, -1.5e-1 2E2 .125");
    ok = csv.read_row(row) == srl_io::CsvResult::row;
    // 0.001 = 0x3f50624dd2f1a9fc, 0.1 = 0x3fb999999999999a, 7 = 0x401c000000000000
    check(ok && srl_io::raw_bits(row[0]) == 0x3f50624dd2f1a9fcULL && srl_io::raw_bits(row[1]) == 0x3fb999999999999aULL &&
              srl_io::raw_bits(row[2]) == 0x401c000000000000ULL,
          "csv: 1e-3 0.1 00007");
    check(csv.read_row(row) == srl_io::CsvResult::end, "csv: end of input");

    StringSource bad{"0.5,0.5,0.5\n0.5,x,0.5\n"};
    srl_io::CsvReader<StringSource> csv_bad(bad);
    ok = csv_bad.read_row(row) == srl_io::CsvResult::row && csv_bad.read_row(row) == srl_io::CsvResult::error;
    check(ok && csv_bad.error().line == 2 && csv_bad.error().column == 5, "csv: bad number reported at line 2 column 5");

    StringSource short_row{"0.5,0.5\n"};
    srl_io::CsvReader<StringSource> csv_short(short_row);
    check(csv_short.read_row(row) == srl_io::CsvResult::error && csv_short.error().line == 1, "csv: too few fields is an error");

    StringSource long_row{"1,2,3,4\n"};
    srl_io::CsvReader<StringSource> csv_long(long_row);
    check(csv_long.read_row(row) == srl_io::CsvResult::error && csv_long.error().column == 7, "csv: too many fields is an error");
}

void test_file(const char* path) {
    srl_fw::InputFile file;
    if (path == nullptr || !file.open(path)) {
        check(false, "semihosting: open the file named on the command line");
        return;
    }
    // The file holds "srl semihosting read test\nline 2: 0123456789\n": 26 + 19 = 45 bytes.
    std::size_t count = 0;
    std::uint32_t sum = 0;
    srl_io::Line first;
    for (int c = file.get(); c >= 0; c = file.get()) {
        if (count < 25) {
            first.put(static_cast<char>(c));
        }
        sum += static_cast<std::uint32_t>(c);
        ++count;
    }
    check(count == 45, "semihosting: read 45 bytes");
    check(same(first, "srl semihosting read test"), "semihosting: first line read back");
    // Byte sum of the ASCII codes of that text: 3628.
    check(sum == 3628U, "semihosting: byte sum");
    srl_fw::InputFile missing;
    check(!missing.open("/nonexistent/srl-no-such-file.csv"), "semihosting: opening a missing file fails");
}

// The core's finiteness check on this target (on a scalar FPU it is marks += x * 0, on the
// others the exponent-carry bits): every value kind, inf and NaN in every position.
template <class F> bool finiteness_marks_work() {
    using lim = std::numeric_limits<F>;
    volatile F kinds[] = {F(0), -F(0), F(1), -F(2.5), lim::max(), lim::lowest(), lim::min(), lim::denorm_min()};
    F a[8] = {};
    for (std::size_t i = 0; i < 8; ++i) a[i] = kinds[i];
    bool ok = srl::all_finite(a, 8);
    volatile F bad[] = {lim::infinity(), -lim::infinity(), lim::quiet_NaN()};
    for (std::size_t b = 0; b < 3; ++b) {
        for (std::size_t i = 0; i < 8; ++i) {
            const F keep = a[i];
            a[i] = bad[b];
            ok = ok && !srl::all_finite(a, 8);
            a[i] = keep;
        }
    }
    return ok;
}

// The range check of the learned values on this target (a scalar FPU: the sum of squares in
// learn()'s update loops; elsewhere the exponent carry, then the sum) and the saturation behind
// it: REINFORCE N 1x1x1 with eta_w = 1 and the other rates 0, from w = a 2^(K-1) and
// eps = e 2^(K-1), K = 48 (float) or 496 (double), reward 1 over r_hat 0: the new w is
// (a + e) 2^(K-1), in range when (a + e)^2 / 4 (plus sigma's tiny square) is below 1. a = 1,
// e = 0.5 learns w = 1.5 2^(K-1); a = 1.5, e = 1 leaves the range and saturates w at the bound
// B = 2^(K-2) (docs/RELIABILITY.md: 4 values), sigma and v unchanged; validate() draws the line
// at w = 2^K.
template <class F, int K> bool range_check_works() {
    using A = srl::ReinforceN<F, 1, 1, 1>;
    srl::Params<F> p;
    p.eta_w = F(1);
    p.eta_v = F(0);
    p.eta_sigma = F(0);
    static A agent(p, 3);
    volatile F half = F(1);  // 2^(K-1), computed on the target
    for (int i = 0; i < K - 1; ++i) half = half * F(2);
    auto attempt = [&](F a, F e) {
        auto st = agent.snapshot();
        st.v = {F(0), F(0)};
        st.w = {a * half};
        st.sigma = {half / F(16)};  // |eps| <= 16 sigma for e <= 1
        st.eps = {e * half};
        st.r_hat = F(0);
        if (agent.restore(st) != srl::Status::ok) return srl::Status::invalid_snapshot;
        agent.act(std::array<F, 1>{F(0.5)});
        return agent.learn(F(1));
    };
    bool ok = attempt(F(1), F(0.5)) == srl::Status::ok && agent.output_weight(0, 0) == F(1.5) * half;
    ok = ok && attempt(F(1.5), F(1)) == srl::Status::ok && agent.output_weight(0, 0) == half / F(2) &&
         agent.sigma(0, 0) == half / F(16) && agent.hidden_weight(0, 0) == F(0) && agent.hidden_weight(0, 1) == F(0) &&
         A::validate(agent.snapshot()) == srl::Status::ok;
    auto st = agent.snapshot();
    st.sigma = {F(0)};
    st.eps = {F(0)};
    st.w = {F(2) * half};
    ok = ok && A::validate(st) == srl::Status::invalid_snapshot;
    st.w = {F(2) * half * (F(1) - std::numeric_limits<F>::epsilon() / F(2))};
    return ok && A::validate(st) == srl::Status::ok;
}

// An update that overflows float (eta_w = 3e38, eps = 100) saturates every w at the bound 2^45
// (14 values: 2^(48 - floor((4 + 3) / 2))) and returns ok; v, sigma and the next noise are those
// of a twin with the default eta_w, whose update stays inside the range.
bool overflow_saturates() {
    srl::Params<float> p;
    p.eta_w = 3e38f;
    using A = srl::SSRL<float, 2, 2, 2>;
    static A agent(p, 3);
    static A twin(srl::Params<float>{}, 3);
    auto st = agent.snapshot();
    for (float& e : st.eps) e = 100.0f;
    for (float& s : st.sigma) s = 10.0f;  // |eps| <= 16 sigma, as a draw gives
    if (agent.restore(st) != srl::Status::ok || twin.restore(st) != srl::Status::ok) return false;
    agent.act(std::array<float, 2>{0.5f, 0.5f});
    twin.act(std::array<float, 2>{0.5f, 0.5f});
    if (agent.learn(1.0f) != srl::Status::ok || twin.learn(1.0f) != srl::Status::ok) return false;
    const auto after = agent.snapshot();
    const auto expected = twin.snapshot();
    for (float w : after.w) {
        if (w != 35184372088832.0f) return false;  // 2^45
    }
    return after.v == expected.v && after.sigma == expected.sigma && after.eps == expected.eps &&
           A::validate(after) == srl::Status::ok;
}

void test_core() {
    check(finiteness_marks_work<float>(), "core: finiteness marks find inf and NaN (float)");
    check(finiteness_marks_work<double>(), "core: finiteness marks find inf and NaN (double)");
    check(range_check_works<float, 48>(), "core: learn() saturates an update past the range, 2^48 (float)");
    check(range_check_works<double, 496>(), "core: learn() saturates an update past the range, 2^496 (double)");
    check(overflow_saturates(), "core: an overflowing float update saturates at 2^45");
}

}  // namespace

int main() {
    if (!out.open_stdout()) {
        srl_fw::eprint("selftest: cannot open the semihosting console\n");
        return 63;
    }
    srl_fw::CommandLine cmd;
    const bool have_cmdline = cmd.read();
    check(have_cmdline && cmd.argc() == 2, "semihosting: command line has the program and one argument");
    test_runtime();
    test_text();
    test_csv();
    test_file(cmd.arg(1));
    test_core();
    srl_io::Line summary;
    summary.str("selftest: ").dec(static_cast<std::uint64_t>(failures)).str(" failures\n");
    out.write(summary);
    out.close();
    srl_io::Line ram;
    ram.str("selftest: static RAM ").dec(srl_fw::static_ram_bytes()).str(" B, stack peak ").dec(srl_fw::stack_peak_bytes()).str(" B\n");
    srl_fw::eprint(ram);
    return failures;
}
