// SPDX-License-Identifier: MIT
// The files behind the srl tool (docs/RELIABILITY.md, "Files and the command line"): atomic
// writes that name the real file and the system's reason, bounded reads, SHA-256 against the
// standard's test vectors, part files checked before they are read, the CSV loader under a
// memory limit, and the worker pool catching a task's exception.
#include <srl/host/csv.hpp>
#include <srl/host/dataset.hpp>
#include <srl/host/experiment.hpp>
#include <srl/host/files.hpp>
#include <srl/host/pool.hpp>

#include <catch2/catch.hpp>

#include "temp_files.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <new>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define SRL_TEST_SANITIZED 1
#else
#define SRL_TEST_SANITIZED 0
#endif

using namespace srl::host;
namespace fs = std::filesystem;

namespace {

const fs::path& temp_dir() { return srl_test::temp_dir("srl_test_cli_files"); }
using srl_test::slurp;

std::size_t count_entries(const fs::path& dir) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
    return n;
}

// Runs `body` in a child process with its address space limited to `bytes`; returns the
// child's exit status (or 128 + signal).
template <class Body> int in_child_with_memory_limit(rlim_t bytes, Body body) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        const rlimit limit{bytes, bytes};
        if (::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(90);
        ::_exit(body());
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

TEST_CASE("cli files: SHA-256 of the FIPS 180-2 test vectors", "[cli][files]") {
    CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    // 55, 56 and 64 bytes: the padding's boundaries (one block, two blocks)
    CHECK(sha256_hex(std::string(55, 'a')) == "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318");
    CHECK(sha256_hex(std::string(56, 'a')) == "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a");
    CHECK(sha256_hex(std::string(64, 'a')) == "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb");
}

TEST_CASE("cli files: an atomic write replaces the file whole and leaves nothing else", "[cli][files]") {
    const fs::path dir = temp_dir() / "atomic";
    fs::create_directories(dir);
    const std::string path = (dir / "out.txt").string();
    std::string error;
    REQUIRE(write_file_atomic(path, "first", &error));
    REQUIRE(write_file_atomic(path, std::string(200000, 'x'), &error));
    CHECK(slurp(path) == std::string(200000, 'x'));
    CHECK(count_entries(dir) == 1);
}

TEST_CASE("cli files: a failed atomic write names the file and the system's reason, and leaves no temporary",
          "[cli][files]") {
    const fs::path dir = temp_dir() / "failing";
    fs::create_directories(dir / "taken");  // a folder where the file should go
    std::string error;
    CHECK_FALSE(write_file_atomic((dir / "taken").string(), "data", &error));
    CHECK_THAT(error, Catch::Contains((dir / "taken").string()) && Catch::Contains("EISDIR"));
    CHECK(count_entries(dir) == 1);  // the folder only: the temporary file was removed

    CHECK_FALSE(write_file_atomic((dir / "no-such-folder" / "f.csv").string(), "data", &error));
    CHECK_THAT(error, Catch::Contains("f.csv") && Catch::Contains("No such file or directory (ENOENT)"));
}

TEST_CASE("cli files: remove_temporaries removes only write_file_atomic's leftovers", "[cli][files]") {
    const fs::path dir = temp_dir() / "leftovers";
    fs::create_directories(dir);
    std::ofstream(dir / ".tmp-runs.csv-123-0") << "half";
    std::ofstream(dir / "runs.csv") << "whole";
    fs::create_directories(dir / ".tmp-a-folder");
    CHECK(remove_temporaries(dir.string()) == 1);
    CHECK(fs::exists(dir / "runs.csv"));
    CHECK(fs::exists(dir / ".tmp-a-folder"));
    CHECK_FALSE(fs::exists(dir / ".tmp-runs.csv-123-0"));
}

TEST_CASE("cli files: read_file refuses a folder, an oversized file before reading it, and an endless device",
          "[cli][files]") {
    ReadFileResult r = read_file(temp_dir().string(), 1000);
    CHECK_FALSE(r.content);
    CHECK(r.failure == ReadFailure::not_a_file);

    r = read_file((temp_dir() / "absent").string(), 1000);
    CHECK(r.failure == ReadFailure::missing);
    CHECK_THAT(r.error, Catch::Contains("absent") && Catch::Contains("ENOENT"));

    // a sparse 3 GiB file: refused from its size, at once
    const fs::path big = temp_dir() / "big.part";
    { std::ofstream(big) << ""; }
    fs::resize_file(big, std::uintmax_t{3} << 30);
    r = read_file(big.string(), 1 << 20);
    CHECK(r.failure == ReadFailure::too_large);
    CHECK_THAT(r.error, Catch::Contains("3221225472 bytes"));

    r = read_file("/dev/zero", 1 << 20);
    CHECK(r.failure == ReadFailure::too_large);
}

TEST_CASE("cli files: read_part tells a missing part, a folder in its place and a huge file apart", "[cli][files]") {
    const fs::path dir = temp_dir() / "parts";
    fs::create_directories(dir);
    const ExperimentConfig config{40, 3, "double"};
    const std::uint64_t hash = config_hash(config);
    std::string error;
    const auto task = run_task(config, {Arm::puma, Shape::s3x3}, 0, &error);
    REQUIRE(task);
    const fs::path good = dir / "good.part";
    REQUIRE(write_part(good.string(), hash, *task, &error));
    CHECK(fs::file_size(good) == part_size(40));

    PartRead r = read_part(good.string(), hash, 40);
    REQUIRE(r.state == PartState::ok);
    CHECK(r.result->learners[0].rewards == task->learners[0].rewards);

    CHECK(read_part((dir / "absent.part").string(), hash, 40).state == PartState::missing);
    CHECK(read_part(good.string(), hash ^ 1U, 40).state == PartState::invalid);  // another configuration

    fs::create_directories(dir / "folder.part");
    r = read_part((dir / "folder.part").string(), hash, 40);
    CHECK(r.state == PartState::blocked);
    CHECK_THAT(r.error, Catch::Contains("folder.part") && Catch::Contains("folder"));

    const fs::path huge = dir / "huge.part";
    { std::ofstream(huge) << ""; }
    fs::resize_file(huge, std::uintmax_t{3} << 30);
    r = read_part(huge.string(), hash, 40);
    CHECK(r.state == PartState::invalid);
    CHECK_THAT(r.error, Catch::Contains("huge.part") && Catch::Contains("wrong size (3221225472 bytes"));

    // a flipped byte in the rewards
    std::string bytes = slurp(good);
    bytes[bytes.size() - 20] ^= 0x40;
    std::ofstream(dir / "flipped.part", std::ios::binary) << bytes;
    r = read_part((dir / "flipped.part").string(), hash, 40);
    CHECK(r.state == PartState::invalid);
    CHECK_THAT(r.error, Catch::Contains("checksum"));
}

TEST_CASE("cli files: the source hash keys the parts", "[cli][files]") {
    const std::string h = source_hash();
    CHECK(h.size() == 16);
    CHECK(h.find_first_not_of("0123456789abcdef") == std::string::npos);
}

TEST_CASE("cli files: load_csv reads CR, LF and CRLF line ends alike", "[cli][files][loader]") {
    const Dataset d = generate(Arm::stanford, Shape::s6x3, 30, 5, 1);
    std::string lf = to_csv(d), cr = lf, crlf;
    for (char& c : cr)
        if (c == '\n') c = '\r';
    for (const char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    for (const std::string& text : {lf, cr, crlf}) {
        const LoadResult r = parse_csv(text, "mem");
        REQUIRE(r.ok());
        CHECK(r.dataset.rows() == 30);
        CHECK(r.dataset.values() == d.values());
    }
    // a row error after CR-only line ends names the right line
    std::string bad = cr;
    bad.replace(bad.find('\r', bad.find('\r') + 1) + 1, 1, "x");  // the first character of line 3
    const LoadResult r = parse_csv(bad, "mem");
    REQUIRE_FALSE(r.ok());
    CHECK(r.error->line == 3);
}

TEST_CASE("cli files: load_csv of an endless device stops at max_bytes with a clear error", "[cli][files][loader]") {
    LoadOptions small;
    small.max_bytes = 1 << 20;
    const LoadResult r = load_csv("/dev/zero", small);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error->message(), Catch::StartsWith("/dev/zero") && Catch::Contains("too large"));
}

// AddressSanitizer's allocator aborts instead of throwing when the address space runs out, so
// this case is compiled in the uninstrumented builds only (host-release runs it).
#if !SRL_TEST_SANITIZED
TEST_CASE("cli files: load_csv(\"/dev/zero\") under a memory limit reports an error, no exception escapes",
          "[cli][files][loader]") {
    // 256 MiB of address space, far below the default max_bytes (1 GiB): the read runs out of
    // memory before the bound, and must say so.
    const int status = in_child_with_memory_limit(rlim_t{256} << 20, [] {
        try {
            const LoadResult r = load_csv("/dev/zero");
            if (r.ok()) return 2;
            const std::string m = r.error->message();
            return m.find("/dev/zero") == 0 && (m.find("out of memory") != std::string::npos ||
                                                m.find("too large") != std::string::npos)
                       ? 0
                       : 3;
        } catch (...) {
            return 4;  // an exception escaped
        }
    });
    CHECK(status == 0);
}
#endif

TEST_CASE("cli files: an exception in a pool task is caught, names the task, and the finished tasks stay done",
          "[cli][pool]") {
    constexpr std::size_t tasks = 40;
    std::vector<std::atomic<int>> finished(tasks);
    TaskPool pool(
        tasks,
        [&](std::size_t i, std::string&) {
            if (i == 17) throw std::bad_alloc();
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            finished[i] = 1;
            return true;
        },
        [](std::size_t i) { return "task " + std::to_string(i); });
    CHECK(pool.start(3) == 3);
    pool.join();
    CHECK(pool.finished());
    CHECK(pool.failed());
    CHECK_THAT(pool.error(), Catch::StartsWith("task 17: ") && Catch::Contains("out of memory"));
    std::size_t done = 0;
    for (const auto& f : finished) done += static_cast<std::size_t>(f.load());
    CHECK(done == pool.done());
    CHECK(done >= 17);    // every task before the failing one was taken and finished
    CHECK(done < tasks);  // and the pool stopped taking new ones
}

TEST_CASE("cli files: a pool task's own error and a non-standard exception are failures too", "[cli][pool]") {
    TaskPool a(5, [](std::size_t i, std::string& why) {
        if (i == 2) {
            why = "disk full";
            return false;
        }
        return true;
    }, [](std::size_t i) { return "t" + std::to_string(i); });
    a.start(1);
    a.join();
    CHECK(a.error() == "t2: disk full");
    CHECK(a.done() == 2);

    TaskPool b(3, [](std::size_t, std::string&) -> bool { throw 42; }, nullptr);
    b.start(2);
    b.join();
    CHECK(b.failed());
    CHECK(b.error() == "unexpected exception");
}

TEST_CASE("cli files: stop() lets the running tasks finish and starts no other", "[cli][pool]") {
    std::atomic<bool> release{false};
    std::atomic<int> started{0};
    TaskPool pool(100, [&](std::size_t, std::string&) {
        ++started;
        while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return true;
    }, nullptr);
    pool.start(2);
    while (started < 2) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    CHECK(pool.running().size() == 2);
    pool.stop();
    release = true;
    pool.join();
    CHECK_FALSE(pool.failed());
    CHECK(pool.done() == 2);
    CHECK(started == 2);
}

TEST_CASE("cli files: the background writer writes every file, and after a failure nothing more", "[cli][pool]") {
    const fs::path dir = temp_dir() / "writer";
    fs::create_directories(dir / "f3");  // a folder where file 3 should go
    BackgroundWriter writer(100);        // room for one file at a time beyond the first
    for (int i = 0; i < 3; ++i) CHECK(writer.put((dir / ("f" + std::to_string(i))).string(), std::string(80, static_cast<char>('a' + i))));
    writer.flush();
    CHECK(writer.written() == 3);
    CHECK_FALSE(writer.failed());
    for (int i = 0; i < 3; ++i) CHECK(slurp(dir / ("f" + std::to_string(i))) == std::string(80, static_cast<char>('a' + i)));

    writer.put((dir / "f3").string(), "x");
    writer.flush();
    CHECK(writer.failed());
    CHECK_THAT(writer.error(), Catch::Contains((dir / "f3").string()));
    CHECK_FALSE(writer.put((dir / "f4").string(), "y"));
    writer.finish();
    CHECK_FALSE(fs::exists(dir / "f4"));
    CHECK(writer.written() == 3);
}

TEST_CASE("cli files: SHA-256 fed in pieces, and of a file, equals SHA-256 of the whole", "[cli][files]") {
    std::string text;
    for (int i = 0; i < 5000; ++i) text += static_cast<char>((i * 7919) & 0xFF);
    const std::string whole = sha256_hex(text);
    for (const std::size_t piece : {std::size_t{1}, std::size_t{63}, std::size_t{64}, std::size_t{65}, std::size_t{1000}}) {
        Sha256 sha;
        for (std::size_t i = 0; i < text.size(); i += piece) sha.update(std::string_view(text).substr(i, piece));
        CHECK(sha.hex() == whole);
    }
    const fs::path f = temp_dir() / "hashed";
    std::ofstream(f, std::ios::binary) << text;
    std::string hex;
    std::uint64_t bytes = 0;
    REQUIRE(sha256_file(f.string(), hex, bytes));
    CHECK(hex == whole);
    CHECK(bytes == text.size());
    std::string error;
    CHECK_FALSE(sha256_file((temp_dir() / "absent").string(), hex, bytes, &error));
    CHECK_THAT(error, Catch::Contains("absent") && Catch::Contains("ENOENT"));
}
