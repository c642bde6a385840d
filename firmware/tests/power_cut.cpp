// SPDX-License-Identifier: MIT
// Power-cut test of the checkpoint store on the target. The example application's learner
// (same build-time choices) runs over a data set and, every N trials, saves its checkpoint
// (srl::save_checkpoint) through srl::CheckpointStore into a flash-like host file
// (srl_fw::SemihostFlash), with the data set's offset of the next row. Told to, it loses power at a chosen point and exits at once, as a
// reset would; started again, it loads the newest complete checkpoint and continues from the
// trial after it. firmware/cmake/power_cut_test.cmake runs it repeatedly and checks that the
// pieces of trace make the uninterrupted trace, bit for bit.
//
// Usage under QEMU:  -kernel fw_power_cut.elf -append "DATA.csv flash=FILE every=N [cut=WHERE]"
//   flash=FILE   the host file standing in for the flash (created erased when missing)
//   every=N      save a checkpoint after every N-th trial
//   cut=C:erase | C:header | C:payload | C:marker | C:done
//                lose power in the C-th save of this run (1 = the first): half-way through
//                erasing its first sector, half-way through its header, its payload or its
//                commit marker, or just after it completed
//   cut=trial:T  lose power just after trial T (counted from 0 over the whole data set)
// Standard output: the reward trace (srl_io/trace.hpp's format) from the resumed trial on;
// its header line only when starting at trial 0, its end line only when the data set ran to
// its end. Standard error: where it resumed, and where the power went.
// Exit status: 0 the data set ran to its end; 1 the data set is malformed; 2 bad usage or a
// file that cannot be opened; 3 power lost (srl_fw::exit_power_lost); 4 a store or
// checkpoint error.
#include <cstdint>
#include <new>

#include <srl/checkpoint.hpp>
#include <srl/checkpoint_store.hpp>
#include <srl/srl.hpp>

#include "srl_fw/args.hpp"
#include "srl_fw/console.hpp"
#include "srl_fw/program.hpp"
#include "srl_fw/runtime.hpp"
#include "srl_fw/semihost.hpp"
#include "srl_fw/semihost_flash.hpp"
#include "srl_io/csv.hpp"
#include "srl_io/text.hpp"
#include "srl_io/trace.hpp"

namespace {

using srl_fw::parse_u64;
using srl_fw::starts_with;
using srl_fw::program::AgentType;
using srl_fw::program::learner_name;
using srl_fw::program::Scalar;
constexpr const char* program_name = "power_cut";

// What is saved: the run's counters (trials done, learned, rejected, and the data set's byte
// offset of the next row: 4 x u64, little-endian), then the Agent's checkpoint.
constexpr std::size_t counters_size = 32;
constexpr std::size_t record_size = counters_size + srl::checkpoint_size<AgentType>;

// The flash: 1 KiB sectors written in 32-bit words, as the micro:bit's nRF51 (SRL_FW_FLASH_*
// override them), as many sectors as two slots of one record take.
#ifndef SRL_FW_FLASH_SECTOR
#define SRL_FW_FLASH_SECTOR 1024
#endif
#ifndef SRL_FW_FLASH_PROGRAM
#define SRL_FW_FLASH_PROGRAM 4
#endif
template <std::size_t Sectors>
using FlashOf = srl_fw::SemihostFlash<SRL_FW_FLASH_SECTOR, SRL_FW_FLASH_PROGRAM, Sectors>;
// A slot's sectors, from the store's geometry (on a flash of ample size).
constexpr std::size_t slot_sectors =
    srl::CheckpointStore<FlashOf<1024>, record_size>::slot_size / SRL_FW_FLASH_SECTOR;
using Flash = FlashOf<2 * slot_sectors>;
using Store = srl::CheckpointStore<Flash, record_size>;

alignas(AgentType) unsigned char agent_storage[sizeof(AgentType)];
Flash flash;
Store store(flash);
std::uint8_t record[record_size];

enum class Cut { none, erase, header, payload, marker, done, trial };

// The data set as the CSV reader's byte source, opened at a byte offset (a resumed run starts
// at the row after its checkpoint's instead of reading the rows before it again), counting the
// bytes the reader takes. The reader holds one byte past each row (the next line's first), so
// the next row starts one byte before what it has taken, or where the file ends.
class DataFile {
public:
    bool open(const char* path, std::uint64_t offset) {
        std::size_t length = 0;
        while (path[length] != '\0') ++length;
        handle_ = srl_fw::semihost::open(path, length, srl_fw::semihost::Mode::read_binary);
        taken_ = offset;
        return handle_ >= 0 && srl_fw::semihost_seek(handle_, static_cast<std::size_t>(offset));
    }
    int get() {
        if (next_ == end_) {
            const std::size_t not_read = srl_fw::semihost::read(handle_, buffer_, sizeof buffer_);
            next_ = 0;
            end_ = not_read > sizeof buffer_ ? 0 : sizeof buffer_ - not_read;
            if (end_ == 0U) {
                at_end_ = true;
                return -1;
            }
        }
        ++taken_;
        return buffer_[next_++];
    }
    std::uint64_t next_row_offset() const { return at_end_ ? taken_ : taken_ - 1U; }

private:
    int handle_ = -1;
    std::uint8_t buffer_[256] = {};
    std::size_t next_ = 0;
    std::size_t end_ = 0;
    std::uint64_t taken_ = 0;
    bool at_end_ = false;
};

bool same(const char* a, const char* b) {
    while (*a != '\0' && *a == *b) {
        ++a;
        ++b;
    }
    return *a == *b;
}

// "trial:T" or "C:<phase>".
bool parse_cut(const char* s, Cut& cut, std::uint64_t& number) {
    if (starts_with(s, "trial:")) {
        cut = Cut::trial;
        return parse_u64(s + 6, number);
    }
    const char* colon = s;
    while (*colon != '\0' && *colon != ':') ++colon;
    if (*colon != ':' || !parse_u64(s, number, ':') || number == 0U) return false;
    const char* phase = colon + 1;
    const struct {
        const char* name;
        Cut cut;
    } phases[] = {{"erase", Cut::erase}, {"header", Cut::header}, {"payload", Cut::payload},
                  {"marker", Cut::marker}, {"done", Cut::done}};
    for (const auto& p : phases) {
        if (same(phase, p.name)) {
            cut = p.cut;
            return true;
        }
    }
    return false;
}

void put_u64(std::uint8_t* p, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
std::uint64_t get_u64(const std::uint8_t* p) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

void fail(const char* what, const char* detail) { srl_fw::program::fail(program_name, what, detail); }

[[noreturn]] void lose_power(const char* where) {
    srl_io::Line line;
    line.str("power_cut: power lost ").str(where).put('\n');
    srl_fw::eprint(line);
    srl_fw::semihost::exit(srl_fw::exit_power_lost);
}

}  // namespace

int main() {
    const char* data_path = nullptr;
    const char* flash_path = nullptr;
    std::uint64_t every = 0;
    Cut cut = Cut::none;
    std::uint64_t cut_number = 0;  // the save (C) or the trial (T) of the cut

    srl_fw::CommandLine cmd;
    if (!cmd.read()) {
        fail("no command line", "");
        return 2;
    }
    for (std::size_t i = 1; i < cmd.argc(); ++i) {
        const char* a = cmd.arg(i);
        if (starts_with(a, "flash=")) {
            flash_path = a + 6;
        } else if (starts_with(a, "every=")) {
            if (!parse_u64(a + 6, every) || every == 0U) {
                fail("every= needs a positive decimal number, got: ", a);
                return 2;
            }
        } else if (starts_with(a, "cut=")) {
            if (!parse_cut(a + 4, cut, cut_number)) {
                fail("cut= needs trial:T or C:erase|header|payload|marker|done (C >= 1), got: ", a);
                return 2;
            }
        } else if (i == 1) {
            data_path = a;
        } else {
            fail("unexpected argument (usage: DATA.csv flash=FILE every=N [cut=WHERE]): ", a);
            return 2;
        }
    }
    if (data_path == nullptr || flash_path == nullptr || every == 0U) {
        fail("usage: DATA.csv flash=FILE every=N [cut=WHERE]", "");
        return 2;
    }
    if (!flash.open(flash_path)) {
        fail("cannot open the flash file ", flash_path);
        return 2;
    }

    // Resume from the newest complete checkpoint, if any.
    const srl::Params<Scalar> params{};
    AgentType* agent = ::new (static_cast<void*>(agent_storage)) AgentType(params, SRL_FW_SEED);
    srl_io::TraceResult result;
    std::uint64_t data_offset = 0;
    std::size_t size = 0;
    const srl::StoreStatus loaded = store.load(record, sizeof record, size);
    srl_io::Line line;
    if (loaded == srl::StoreStatus::ok) {
        if (size != record_size) {
            fail("the store returned a record of another size", "");
            return 4;
        }
        const srl::Status s = srl::load_checkpoint(*agent, record + counters_size, size - counters_size);
        if (s != srl::Status::ok) {
            fail("the checkpoint is refused: ", srl::to_string(s));
            return 4;
        }
        result.rows = get_u64(record);
        result.learned = get_u64(record + 8);
        result.rejected = get_u64(record + 16);
        data_offset = get_u64(record + 24);
        line.str("power_cut: resume at trial ").dec(result.rows).str(" (slot ").put(store.slot() == 0 ? 'A' : 'B');
        line.str(", sequence ").dec(store.sequence()).str(")\n");
    } else if (loaded == srl::StoreStatus::empty) {
        line.str("power_cut: resume at trial 0 (no checkpoint)\n");
    } else {
        fail("loading the checkpoint: ", srl::to_string(loaded));
        return 4;
    }
    srl_fw::eprint(line);

    DataFile data;
    if (!data.open(data_path, data_offset)) {
        fail("cannot open the data set ", data_path);
        return 2;
    }
    srl_fw::OutputFile out;
    if (!out.open_stdout()) {
        fail("cannot open the semihosting console", "");
        return 2;
    }

    // The trial loop of srl_io::run_trace, started at trial result.rows, with a checkpoint
    // every `every` rows.
    srl_io::CsvReader<DataFile> csv(data);  // on a resumed run, its line numbers count from the offset
    if (result.rows == 0U) {
        line.clear();
        srl_io::trace_header<AgentType>(line, learner_name, SRL_FW_SEED);
        out.write(line);
    }
    typename AgentType::state_type state{};
    typename AgentType::action_type target{};
    std::uint64_t saves = 0;
    while (srl_io::next_trial<AgentType>(csv, state, target, result)) {
        srl_io::trace_trial(*agent, state, target, line, result);
        out.write(line);

        if (cut == Cut::trial && result.rows == cut_number + 1U) lose_power("between checkpoints");
        if (result.rows % every != 0U) continue;

        // A checkpoint: the trace so far is out first, then the record is saved.
        out.flush();
        put_u64(record, result.rows);
        put_u64(record + 8, result.learned);
        put_u64(record + 16, result.rejected);
        put_u64(record + 24, data.next_row_offset());
        const srl::Status s = srl::save_checkpoint(*agent, record + counters_size, sizeof record - counters_size);
        if (s != srl::Status::ok) {
            fail("save_checkpoint: ", srl::to_string(s));
            return 4;
        }
        ++saves;
        const bool this_save = cut != Cut::none && cut != Cut::trial && saves == cut_number;
        if (this_save) {
            switch (cut) {
                case Cut::erase: flash.lose_power_in_next_erase(); break;
                case Cut::header: flash.lose_power_after_programming(Store::header_size / 2); break;
                case Cut::payload: flash.lose_power_after_programming(Store::header_size + record_size / 2); break;
                case Cut::marker:
                    flash.lose_power_after_programming(Store::marker_offset(record_size) + Store::marker_size / 2);
                    break;
                default: break;
            }
        }
        const srl::StoreStatus saved = store.save(record, sizeof record);
        if (saved != srl::StoreStatus::ok) {
            fail("saving the checkpoint: ", srl::to_string(saved));
            return 4;
        }
        if (this_save && cut == Cut::done) lose_power("just after a checkpoint completed");
        if (this_save) {
            fail("the power cut did not happen in this save", "");
            return 4;
        }
    }

    srl_io::trace_end(line, result);
    out.write(line);
    out.close();
    flash.close();

    srl_fw::program::describe(line, program_name)
        .dec(result.rows)
        .str(" trials, ")
        .dec(saves)
        .str(" checkpoints of ")
        .dec(record_size)
        .str(" B in ")
        .dec(Store::slot_size)
        .str(" B slots; ");
    srl_fw::program::print_memory(line);
    if (cut != Cut::none) {
        fail("the run ended before the power cut", "");
        return 4;
    }
    return srl_fw::program::finish(program_name, out, result, data_path);
}

