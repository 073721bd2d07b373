# Firmware of the system simulation (sim/system): program (a) ik_soft, the IK in software,
# and (b) ik_coproc, the IK through the co-processor, for PicoRV32 (RV32IM, no FPU), built
# with Debian's gcc-riscv64-unknown-elf and picolibc-riscv64-unknown-elf. The top Makefile's
# `make system` calls this (through ikcordic.simulate.system) with O= the build directory.
# Outputs: $(O)/ik_soft.elf, .bin and $(O)/ik_coproc.elf, .bin (RAM images from address 0).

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
all: $(O)/ik_soft.bin $(O)/ik_coproc.bin

$(O):
	mkdir -p $@

$(O)/link.ld: link.ld memmap.h | $(O)
	$(CC) -E -P -x c -I. link.ld -o $@

# README.md's ikc_solve(), from its signature to the closing brace in column 0, with a #line
# so that the compiler's messages point into README.md.
$(O)/ikc_solve.inc: $(README) | $(O)
	@awk '/^static uint16_t ikc_solve\(/ { f = 1; printf "#line %d \"README.md\"\n", NR } \
	     f { print } f && /^}/ { exit }' $(README) > $@.tmp
	@grep -q '^}' $@.tmp || { rm -f $@.tmp; \
	  echo "error: $(README) has no 'static uint16_t ikc_solve(' function ending in a '}' line" >&2; \
	  exit 1; }
	@mv $@.tmp $@

$(O)/ik_soft.elf: ik_soft.c $(COMMON)
	$(CC) $(CFLAGS) start.S $< $(LDFLAGS) -lm -o $@

$(O)/ik_coproc.elf: ik_coproc.c $(O)/ikc_solve.inc $(GEN)/ikcordic_regs.h $(COMMON)
	$(CC) $(CFLAGS) start.S $< $(LDFLAGS) -lm -o $@

$(O)/%.bin: $(O)/%.elf
	$(OBJCOPY) -O binary $< $@

clean:
	rm -rf $(O)
