# Firmware of the system simulation (sim/system): program (a) ik_soft, the IK in software,
# and (b) ik_coproc_<api>, the IK through the co-processor (polling; _irq: the same source
# interrupt-driven; _pipe: pipelined, the next pose written while the co-processor works),
# for PicoRV32 (RV32IM, no FPU), built with Debian's gcc-riscv64-unknown-elf and
# picolibc-riscv64-unknown-elf. The top Makefile's `make system` calls this (through ikcordic.rtlsim.host_system) with O= the build directory.
# Outputs: $(O)/PROGRAM.elf and .bin (RAM images from address 0) for each program.

CROSS   ?= riscv64-unknown-elf-
CC      := $(CROSS)gcc
OBJCOPY := $(CROSS)objcopy
O       ?= ../build/system/firmware
GEN     ?= ../gen
README  ?= ../README.md

ARCH    := -march=rv32im -mabi=ilp32
CFLAGS  := $(ARCH) --specs=picolibc.specs -O2 -std=c11 -Wall -Wextra -Werror \
           -ffunction-sections -fdata-sections -I. -I$(GEN) -I$(O)
LDFLAGS := -nostartfiles -Wl,--no-warn-rwx-segments -T $(O)/link.ld -Wl,--gc-sections
COMMON  := start.S system.h memmap.h $(O)/link.ld

.PHONY: all clean
.SECONDARY:          # keep the .elf files
# (ikcordic.rtlsim.host_system passes its PROGRAMS; this default is the same list)
PROGRAMS ?= ik_soft $(foreach a,double float fixed,ik_coproc_$(a) ik_coproc_$(a)_irq ik_coproc_$(a)_pipe)
all: $(PROGRAMS:%=$(O)/%.bin) $(patsubst %,$(O)/check/%.elf,$(filter ik_coproc_%,$(PROGRAMS)))

$(O):
	mkdir -p $@

$(O)/link.ld: link.ld memmap.h | $(O)
	$(CC) -E -P -x c -I. link.ld -o $@

# README.md's host code in C: every ```c block of its section "The host's sequence, in C"
# (ikc_solve(), _f, _q polling, ikc_start()/ikc_irq_handler()/ikc_finish() interrupt-driven), each
# with a #line so that the compiler's messages point into README.md.
$(O)/ikc_host.inc: $(README) | $(O)
	@awk 'c && /^```$$/ { c = 0; next } c { print; next } \
	     /^### The host.s sequence, in C$$/ { s = 1; next } s && /^#/ { exit } \
	     s && /^```c$$/ { c = 1; printf "#line %d \"README.md\"\n", NR + 1 }' $(README) > $@.tmp
	@for f in 'static uint16_t ikc_solve(' 'static uint16_t ikc_solve_f(' \
	          'static uint16_t ikc_solve_q(' 'static uint16_t ikc_step(' \
	          'static uint16_t ikc_step_f(' 'static uint16_t ikc_step_q(' \
	          'static void ikc_start(' 'void ikc_irq_handler(' \
	          'static uint16_t ikc_finish('; do grep -qF "$$f" $@.tmp || { rm -f $@.tmp; \
	  echo "error: $(README) has no '$$f' in a C block of its section \"The host's sequence, in C\"" >&2; \
	  exit 1; }; done
	@mv $@.tmp $@

$(O)/ik_soft.elf: ik_soft.c $(COMMON)
	$(CC) $(CFLAGS) start.S $< $(LDFLAGS) -lm -o $@

# Program (b), once per API (double, float, fixed: the README's ikc_solve, _f, _q) and driver
# (polling; _irq: interrupt-driven; _pipe: ikc_step*), -O2 as everything else. And each again with -fno-inline
# into check/: the README's functions stay functions there, so that the soft-float check
# (ikcordic.tools.system) sees what each one calls; the same source, so the same code.
API_double := -DAPI_DOUBLE
API_float  := -DAPI_FLOAT
API_fixed  := -DAPI_FIXED
COPROC_DEPS := ik_coproc.c $(O)/ikc_host.inc $(GEN)/ikcordic_regs.h $(COMMON)
$(O)/ik_coproc_%_irq.elf: $(COPROC_DEPS)
	$(CC) $(CFLAGS) $(API_$*) -DUSE_IRQ start.S $< $(LDFLAGS) -lm -o $@
$(O)/ik_coproc_%_pipe.elf: $(COPROC_DEPS)
	$(CC) $(CFLAGS) $(API_$*) -DPIPELINED start.S $< $(LDFLAGS) -lm -o $@
$(O)/ik_coproc_%.elf: $(COPROC_DEPS)
	$(CC) $(CFLAGS) $(API_$*) start.S $< $(LDFLAGS) -lm -o $@
$(O)/check/ik_coproc_%_irq.elf: $(COPROC_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -fno-inline $(API_$*) -DUSE_IRQ start.S $< $(LDFLAGS) -lm -o $@
$(O)/check/ik_coproc_%_pipe.elf: $(COPROC_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -fno-inline $(API_$*) -DPIPELINED start.S $< $(LDFLAGS) -lm -o $@
$(O)/check/ik_coproc_%.elf: $(COPROC_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -fno-inline $(API_$*) start.S $< $(LDFLAGS) -lm -o $@

$(O)/%.bin: $(O)/%.elf
	$(OBJCOPY) -O binary $< $@

clean:
	rm -rf $(O)
