// Verilator testbench of system_top: clocks the system until the firmware writes the exit
// register, and logs, with the clock edge each happened on (counted from the end of reset):
//   R c word        a write to the result port's data register
//   M c word        a write to its mark register
//   X c code        the exit register: the run ends
//   A v r rw gab data edges s   one co-processor access: the CPU's request first seen at
//                   edge v, its answer at edge r; w/r, register address, data written or
//                   read, the edges the host-bus strobe was high for, the first of them s
//                   (a posted write's line comes when its strobe ends, after r)
//   D c / E c / I c the co-processor's done / err / irq line rose
//   V c text        a host-bus rule broken (ikcordic.coproc.top's protocol)
//   F c text        the run stopped: CPU trap, unmapped address, bridge misuse, time-out
// Plusargs: +firmware=HEX +job=HEX (read by system_top), +log=FILE, +max_cycles=N,
// +wait_states=N (the bridge's, to check the strobe length against), +wide_base=N and
// +wide_wait=N (an access of a float window may hold longer), +bus=native|axil (which
// top it was built with: system_top.v or system_axil_top.v, the same ports; only the meaning
// of bridge_misuse differs).
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "Vsystem_top.h"
#include "verilated.h"

namespace {

struct Sample {
    bool cs, rd, wr, hold, done, err, irq, valid, ready, result_valid, misuse, fault, trap;
    unsigned gab, gdb_w, gdb_r, result_reg;
    uint32_t result_data, fault_addr;
};

Sample sample(const Vsystem_top &t) {
    return Sample{t.ikc_cs != 0, t.ikc_rd != 0, t.ikc_wr != 0, t.ikc_hold != 0,
                  t.ikc_done != 0, t.ikc_err != 0, t.ikc_irq != 0, t.ikc_valid != 0, t.ikc_ready != 0,
                  t.result_valid != 0, t.bridge_misuse != 0, t.fault != 0, t.trap != 0,
                  t.ikc_gab, t.ikc_gdb_w, t.ikc_gdb_r, t.result_reg, t.result_data,
                  t.fault_addr};
}

std::string plusarg(VerilatedContext &ctx, const char *name) {
    std::string key = std::string("+") + name + "=";
    const char *m = ctx.commandArgsPlusMatch(name);
    if (!m || std::strncmp(m, key.c_str(), key.size()) != 0) return "";
    return std::string(m + key.size());
}

}  // namespace

int main(int argc, char **argv) {
    auto ctx = std::make_unique<VerilatedContext>();
    ctx->commandArgs(argc, argv);
    std::string log_name = plusarg(*ctx, "log");
    std::string max_arg = plusarg(*ctx, "max_cycles");
    std::string ws_arg = plusarg(*ctx, "wait_states");
    const bool axil = plusarg(*ctx, "bus") == "axil";
    if (log_name.empty() || max_arg.empty() || ws_arg.empty()) {
        std::fprintf(stderr, "usage: %s +firmware=HEX +job=HEX +log=FILE +max_cycles=N "
                     "+wait_states=N\n", argv[0]);
        return 2;
    }
    const uint64_t max_cycles = std::strtoull(max_arg.c_str(), nullptr, 10);
    const unsigned wait_states = std::strtoul(ws_arg.c_str(), nullptr, 10);
    // an access of a float window's part (gab >= +wide_base) may hold the host +wide_wait
    // cycles more (ikcordic.coproc.floatwin.READ_WAIT, WRITE_WAIT)
    const std::string wide_arg = plusarg(*ctx, "wide_base"), ww_arg = plusarg(*ctx, "wide_wait");
    const unsigned wide_base = wide_arg.empty() ? ~0u : std::strtoul(wide_arg.c_str(), nullptr, 10);
    const unsigned wide_wait = ww_arg.empty() ? 0 : std::strtoul(ww_arg.c_str(), nullptr, 10);
    FILE *log = std::fopen(log_name.c_str(), "w");
    if (!log) {
        std::perror(log_name.c_str());
        return 2;
    }
    auto top = std::make_unique<Vsystem_top>(ctx.get());
    top->rst = 1;
    for (int i = 0; i < 8; i++) {
        top->clk = 0;
        top->eval();
        top->clk = 1;
        top->eval();
    }
    top->rst = 0;

    uint64_t cycle = 0, violations = 0;
    Sample prev{};
    bool in_access = false;
    unsigned acc_gab = 0, acc_data = 0, acc_edges = 0, acc_read = 0;
    uint64_t acc_first = 0;
    bool acc_wr = false, acc_rd = false;
    uint64_t valid_since = 0;
    bool valid_seen = false;
    bool posted = false;               // a write answered before its access ended
    uint64_t posted_valid = 0, posted_ready = 0;
    int rc = -1;
    auto access_line = [&](uint64_t v, uint64_t r) {
        std::fprintf(log, "A %" PRIu64 " %" PRIu64 " %c %03X %04X %u %" PRIu64 "\n", v, r,
                     acc_wr ? 'w' : 'r', acc_gab, acc_wr ? acc_data : acc_read, acc_edges,
                     acc_first);
    };
    auto violation = [&](const char *what) {
        std::fprintf(log, "V %" PRIu64 " %s\n", cycle, what);
        violations++;
    };
    while (rc < 0) {
        top->clk = 0;
        top->eval();
        const Sample s = sample(*top);   // what the coming rising edge samples
        top->clk = 1;
        top->eval();
        cycle++;

        const bool strobe = s.cs && (s.rd || s.wr);
        if (s.rd && s.wr) violation("rd and wr both high");
        if (strobe && !(prev.cs && (prev.rd || prev.wr))) {
            in_access = true;
            acc_gab = s.gab;
            acc_data = s.gdb_w;
            acc_wr = s.wr;
            acc_rd = s.rd;
            acc_edges = 0;
            acc_first = cycle;
            if (!s.hold) violation("hold low in the first cycle of an access");
        }
        if (strobe) {
            const unsigned longest = acc_gab >= wide_base ? 1 + wide_wait : 1;
            if (acc_edges >= longest && s.hold) violation("hold high after the first cycle");
            if (s.gab != acc_gab || s.wr != acc_wr || s.rd != acc_rd ||
                (s.wr && s.gdb_w != acc_data))
                violation("gab, gdb_w or the strobe changed during an access");
            acc_read = s.gdb_r;
            acc_edges++;
        } else if (in_access) {
            in_access = false;
            if (acc_edges < 1 + wait_states) violation("strobe shorter than 1 + wait states");
            // a posted write's line once its last strobe is over (a float word: two)
            const bool low_part = acc_gab >= wide_base && ((acc_gab - wide_base) & 1) == 0;
            if (posted && !low_part) {
                access_line(posted_valid, posted_ready);
                posted = false;
            }
        }
        if (s.valid && !valid_seen) {
            valid_seen = true;
            valid_since = cycle;
        }
        if (s.ready && valid_seen) {
            if (in_access && acc_wr) {       // answered while its strobe runs: posted
                posted = true;
                posted_valid = valid_since;
                posted_ready = cycle;
            } else {
                access_line(valid_since, cycle);
            }
            valid_seen = false;
        }
        if (s.done && !prev.done) std::fprintf(log, "D %" PRIu64 "\n", cycle);
        if (s.err && !prev.err) std::fprintf(log, "E %" PRIu64 "\n", cycle);
        if (s.irq && !prev.irq) std::fprintf(log, "I %" PRIu64 "\n", cycle);
        if (s.result_valid) {
            const char kind = s.result_reg == 0 ? 'R' : s.result_reg == 1 ? 'M' : 'X';
            std::fprintf(log, "%c %" PRIu64 " %08" PRIX32 "\n", kind, cycle, s.result_data);
            if (kind == 'X') rc = violations ? 1 : (s.result_data ? 3 : 0);
        }
        if (s.trap) {
            std::fprintf(log, "F %" PRIu64 " the CPU trapped (illegal instruction, misaligned "
                         "access or ebreak)\n", cycle);
            rc = 4;
        } else if (s.fault) {
            std::fprintf(log, "F %" PRIu64 " access to the unmapped address 0x%08" PRIX32 "\n",
                         cycle, s.fault_addr);
            rc = 4;
        } else if (s.misuse) {
            std::fprintf(log, "F %" PRIu64 " %s\n", cycle, axil
                         ? "the co-processor answered an access with SLVERR"
                         : "a store to the co-processor that does not cover the low halfword "
                           "of its word");
            rc = 4;
        } else if (rc < 0 && cycle >= max_cycles) {
            std::fprintf(log, "F %" PRIu64 " time-out: no exit after %" PRIu64 " cycles\n",
                         cycle, max_cycles);
            rc = 5;
        }
        prev = s;
    }
    std::fclose(log);
    top->final();
    return rc;
}
