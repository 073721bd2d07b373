# Firmware of the LiteX SoC (ikcordic.flows.litex_soc, `make litex`): README.md's host code
# (both drivers) on VexRiscv against ikcordic_wb on the SoC's Wishbone bus. Built with
# Debian's gcc-riscv64-unknown-elf and picolibc-riscv64-unknown-elf, from what the LiteX
# builder wrote for the SoC: its generated/variables.mak (the CPU's flags and LiteX's own
# directories), generated/csr.h, mem.h (IKCORDIC_BASE), soc.h (IKCORDIC_INTERRUPT) and
# regions.ld, linked with LiteX's own crt0.S (the CPU's start and trap entry, which calls
# isr()) and BIOS linker script. ikcordic.flows.litex_soc calls this with
#   LITEX_BUILD=  the LiteX builder's output directory (its software/include/generated/)
#   JOB=          job.h: the poses and the joints before the first one
#   O=            the output directory: ik_litex.elf and ik_litex.bin (the ROM's contents)

LITEX_BUILD ?= ../../build/litex/soc
O           ?= ../../build/litex/firmware
JOB         ?= $(O)/job.h
GEN         ?= ../../gen
README      ?= ../../README.md

include $(LITEX_BUILD)/software/include/generated/variables.mak

CC      := $(TRIPLE)-gcc
OBJCOPY := $(TRIPLE)-objcopy
# LiteX's CPUFLAGS name the ISA -march=rv32i2p0_m (I at version 2.0, whose CSR instructions
# crt0.S and irq.h use); Debian's GCC chooses its multilib (libgcc, picolibc) by the name
# rv32im, so the same ISA is asked for as -march=rv32im -misa-spec=2.2.
ARCH    := $(patsubst -march=rv32i2p0_%,-march=rv32i% -misa-spec=2.2,$(CPUFLAGS))
CFLAGS  := $(ARCH) --specs=picolibc.specs -O2 -std=gnu11 -Wall -Wextra -Werror \
           -ffunction-sections -fdata-sections \
           -I$(BUILDINC_DIRECTORY) -I$(SOC_DIRECTORY)/software/include -I$(CPU_DIRECTORY) \
           -I$(GEN) -I$(O) -I$(dir $(JOB))
LDFLAGS := -nostartfiles -Wl,--no-warn-rwx-segments -Wl,--gc-sections \
           -L$(BUILDINC_DIRECTORY) -T $(BIOS_DIRECTORY)/linker.ld

.PHONY: all clean
all: $(O)/ik_litex.bin

$(O):
	mkdir -p $@

# README.md's C blocks, extracted by the rule make system uses (firmware/Makefile).
$(O)/ikc_host.inc: $(README) ../Makefile | $(O)
	$(MAKE) -s -C .. O=$(abspath $(O)) README=$(abspath $(README)) $(abspath $(O))/ikc_host.inc

# LiteX's crt0 as an object named crt0.o: the linker script puts *crt0*(.text) first in ROM.
$(O)/crt0.o: $(CPU_DIRECTORY)/crt0.S | $(O)
	$(CC) $(ARCH) -c $< -o $@

$(O)/ik_litex.elf: ik_litex.c $(O)/crt0.o $(O)/ikc_host.inc $(JOB) $(GEN)/ikcordic_regs.h \
                   $(LITEX_BUILD)/software/include/generated/csr.h
	$(CC) $(CFLAGS) $(O)/crt0.o ik_litex.c $(LDFLAGS) -lm -o $@

$(O)/ik_litex.bin: $(O)/ik_litex.elf
	$(OBJCOPY) -O binary $< $@

clean:
	rm -rf $(O)
