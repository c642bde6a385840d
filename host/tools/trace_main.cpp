// SPDX-License-Identifier: MIT
// srl_trace: the host half of the firmware parity test. Runs one learner over a data-set CSV
// and prints the reward trace in exactly the format of the firmware app (firmware/app),
// using the same parser and loop (io/include/srl_io/{csv,text,trace}.hpp), so
// the two outputs can be compared byte for byte.
//
//   srl_trace --learner SSRL --scalar float --shape 6x7x6 --seed 1 --data FILE [--trials N]
//             [--from N [--save-checkpoint FILE | --load-checkpoint FILE]]
//
// --from N prints the trace from row N on (srl_io/trace.hpp); with --save-checkpoint the
// agent's checkpoint (<srl/checkpoint.hpp>) just before row N is written to FILE, with
// --load-checkpoint the agent is loaded from FILE and the rows before N are only read: the
// two traces are the same when the checkpoint continues bit for bit (the firmware's resume
// test compares a target's resumed trace with the host's uninterrupted one).
//
// Every learner of the registry (<srl/learners.def>, by its alias) is compiled in, and in float
// the hybrid schedules (<srl/host/extra_learners.def>'s SRL_HYBRID: HybridU2S, ..., with
// srl::default_switch_at, as the firmware app builds them; float only: 4.6 s more compile time,
// against 6.9 s with double too); the scalar/shape combinations
// come from compile definitions (X-macro lists that
// host/CMakeLists.txt sets from SRL_TRACE_SCALARS and SRL_TRACE_SHAPES, by default the
// registry's scalars and shapes). Exit status: 0 the whole data set ran; 1 the data set is
// malformed, has no data row, or cannot be read (a folder, a read error); 2 bad usage or a file
// that cannot be opened (as the firmware app).
#include <srl/learners.hpp>
#include <srl/srl.hpp>

#include <type_traits>

#include "srl_io/csv.hpp"
#include "srl_io/text.hpp"
#include "srl_io/trace.hpp"

#include "../cli/options.hpp"

#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#ifndef SRL_TRACE_SCALARS
#error "SRL_TRACE_SCALARS (X(name, type) list) must be defined by the build"
#endif
#ifndef SRL_TRACE_SHAPES
#error "SRL_TRACE_SHAPES (X(in, hidden, out) list) must be defined by the build"
#endif

namespace {

struct Options {
    std::string learner = "SSRL";
    std::string scalar = "float";
    std::string shape = "6x7x6";
    std::uint64_t seed = 1;
    std::uint64_t trials = 0;
    std::string data;
    std::uint64_t from = 0;
    std::string save_checkpoint;
    std::string load_checkpoint;
};

// A byte source over a stdio file, for srl_io::CsvReader: -1 at the end of the file, -2 on a
// read error (a folder, an I/O error), whose errno it keeps.
class FileSource {
   public:
    explicit FileSource(std::FILE* f) : f_(f) {}
    int get() {
        const int c = std::fgetc(f_);
        if (c != EOF) return c;
        if (std::ferror(f_) != 0) {
            if (errno_ == 0) errno_ = errno != 0 ? errno : EIO;
            return -2;
        }
        return -1;
    }
    int read_errno() const { return errno_; }

   private:
    std::FILE* f_;
    int errno_ = 0;
};

// A line sink to standard output, for srl_io::run_trace.
struct StdoutSink {
    bool ok = true;
    void write(const srl_io::Line& line) {
        if (std::fwrite(line.c_str(), 1, line.size(), stdout) != line.size()) {
            ok = false;
        }
    }
};

// The hybrid schedules' aliases (in float only).
constexpr const char* hybrid_aliases[] = {
#define SRL_HYBRID(alias, slug, name) #alias,
#include <srl/host/extra_learners.def>
};

// "SSRL, SURL, ..." (separator ", ") or "SSRL, SURL, ... or ReinforceN" (last " or "), then the hybrids'.
std::string learner_aliases(const char* last) {
    std::string s;
    for (std::size_t l = 0; l < srl::learner_count; ++l) s += std::string(l == 0 ? "" : ", ") + srl::learners[l].alias;
    for (std::size_t h = 0; h < std::size(hybrid_aliases); ++h)
        s += std::string(h + 1 == std::size(hybrid_aliases) ? last : ", ") + hybrid_aliases[h];
    return s + " (the hybrid schedules in float only)";
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};

// The whole of a (small) file; false if it cannot be read.
bool read_file(const std::string& path, std::vector<std::uint8_t>& out) {
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "rb"));
    if (!f) return false;
    out.clear();
    std::uint8_t buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) out.insert(out.end(), buffer, buffer + n);
    return std::ferror(f.get()) == 0;
}

bool write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return false;
    const bool wrote = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    return std::fclose(f) == 0 && wrote;
}

template <class AgentType>
int run(const char* learner_name, const Options& o) {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(o.data.c_str(), "rb"));
    if (!file) {
        std::fprintf(stderr, "srl_trace: error: cannot open the data set %s\n", o.data.c_str());
        return 2;
    }
    FileSource source(file.get());
    srl_io::CsvReader<FileSource> csv(source);
    StdoutSink sink;
    const srl::Params<typename AgentType::scalar_type> params{};
    auto agent = std::make_unique<AgentType>(params, o.seed);
    if (!o.load_checkpoint.empty()) {
        std::vector<std::uint8_t> bytes;
        if (!read_file(o.load_checkpoint, bytes)) {
            std::fprintf(stderr, "srl_trace: error: cannot read the checkpoint %s\n", o.load_checkpoint.c_str());
            return 2;
        }
        const srl::Status s = srl::load_checkpoint(*agent, bytes.data(), bytes.size());
        if (s != srl::Status::ok) {
            std::fprintf(stderr, "srl_trace: error: %s: %s\n", o.load_checkpoint.c_str(), srl::to_string(s));
            return 1;
        }
    }
    bool saved = true;
    auto save = [&o, &saved](AgentType& a) {
        if (o.save_checkpoint.empty()) return;
        std::vector<std::uint8_t> bytes(srl::checkpoint_size<AgentType>);
        saved = srl::save_checkpoint(a, bytes.data(), bytes.size()) == srl::Status::ok && write_file(o.save_checkpoint, bytes);
    };
    const srl_io::TraceStart start{o.from, !o.load_checkpoint.empty()};
    const srl_io::TraceResult result = srl_io::run_trace(*agent, learner_name, o.seed, csv, sink, o.trials, start, save);
    if (!saved) {
        std::fprintf(stderr, "srl_trace: error: cannot write the checkpoint %s\n", o.save_checkpoint.c_str());
        return 2;
    }
    if (!o.save_checkpoint.empty() && !result.started && !result.data_error) {
        std::fprintf(stderr, "srl_trace: error: --from %llu: the data set %s has only %llu rows\n",
                     static_cast<unsigned long long>(o.from), o.data.c_str(), static_cast<unsigned long long>(result.rows));
        return 2;
    }
    if (std::fflush(stdout) != 0 || !sink.ok) {
        std::fprintf(stderr, "srl_trace: error: writing the trace failed\n");
        return 2;
    }
    if (result.data_error) {
        srl_io::Line line;
        srl_io::format_data_error(line, o.data.c_str(), result.error);
        if (csv.read_error()) {
            std::fprintf(stderr, "srl_trace: error: %s: %s\n", line.c_str(), std::strerror(source.read_errno()));
        } else {
            std::fprintf(stderr, "srl_trace: error: %s\n", line.c_str());
        }
        return 1;
    }
    return 0;
}

template <class T, std::size_t In, std::size_t H, std::size_t Out>
int dispatch_learner(const Options& o) {
    int rc = -1;
    srl::for_each_learner([&](auto id) {
        constexpr srl::LearnerId L = decltype(id)::value;
        const char* alias = srl::learner_info(L).alias;
        if (rc == -1 && o.learner == alias) rc = run<srl::AgentOf<L, T, In, H, Out>>(alias, o);
    });
    if constexpr (std::is_same_v<T, float>) {
#define SRL_HYBRID(alias, slug, name) \
    if (rc == -1 && o.learner == #alias) rc = run<srl::alias<T, In, H, Out>>(#alias, o);
#include <srl/host/extra_learners.def>
    }
    if (rc != -1) return rc;
    std::fprintf(stderr, "srl_trace: error: unknown learner '%s' (%s)\n", o.learner.c_str(),
                 learner_aliases(", ").c_str());
    return 2;
}

template <class T>
int dispatch_shape(const Options& o) {
#define X(in, hidden, out) \
    if (o.shape == #in "x" #hidden "x" #out) return dispatch_learner<T, in, hidden, out>(o);
    SRL_TRACE_SHAPES
#undef X
    std::string known;
#define X(in, hidden, out) known += " " #in "x" #hidden "x" #out;
    SRL_TRACE_SHAPES
#undef X
    std::fprintf(stderr, "srl_trace: error: shape '%s' is not built in (built in:%s; add it to SRL_TRACE_SHAPES)\n",
                 o.shape.c_str(), known.c_str());
    return 2;
}

int dispatch(const Options& o) {
#define X(name, type) \
    if (o.scalar == #name) return dispatch_shape<type>(o);
    SRL_TRACE_SCALARS
#undef X
    std::string known;
#define X(name, type) known += " " #name;
    SRL_TRACE_SCALARS
#undef X
    std::fprintf(stderr, "srl_trace: error: scalar '%s' is not built in (built in:%s; add it to SRL_TRACE_SCALARS)\n",
                 o.scalar.c_str(), known.c_str());
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"srl_trace: a learner's reward trace over a data set, in the firmware app's format (parity test)",
                 "srl_trace"};
    Options o;
    app.add_option("--learner", o.learner, learner_aliases(" or "))->capture_default_str();
    app.add_option("--scalar", o.scalar, "Scalar type (float, double, ...)")->capture_default_str();
    app.add_option("--shape", o.shape, "<inputs>x<hidden>x<outputs>")->capture_default_str();
    app.add_option("--seed", o.seed, "The Agent's seed")->capture_default_str()->check(srl::cli::any_u64());
    app.add_option("--trials", o.trials, "Stop after this many rows (0 = every row)")
        ->capture_default_str()
        ->check(srl::cli::any_u64());
    app.add_option("--data", o.data, "Data-set CSV file (inputs then targets per row)")
        ->required()
        ->check(srl::cli::non_empty_path);
    app.add_option("--from", o.from, "Print the trace from this row on")->capture_default_str()->check(srl::cli::any_u64());
    auto* save = app.add_option("--save-checkpoint", o.save_checkpoint, "Write the agent's checkpoint just before row --from to this file");
    app.add_option("--load-checkpoint", o.load_checkpoint,
                   "Load the agent from this checkpoint and only read the rows before --from")
        ->excludes(save);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }
    return dispatch(o);
}
