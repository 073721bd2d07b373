/* What both programs share: the job the testbench loads, the result port, the cycle counter.

   Job (at SYS_JOB_BASE, written by ikcordic.rtlsim.host_system.write_job): the robot's links,
   the joints before the first pose, and the poses, each as the CSV's pose columns
   px py pz nx ny nz ox oy oz ax ay az (the co-processor's POSE_PX..POSE_AZ order).

   Results (to the result port's data register): per pose, one record of RECORD_WORDS words,
   index, status, cycles of the IK call (CPU cycle counter), then q1..q6 as the bit patterns
   of doubles, low word first (NaN where there is no solution). A mark before and after each
   IK call tells the testbench which bus accesses belong to it. ikcordic.rtlsim.host_system reads
   the numbers defined here. */
#ifndef SYSTEM_H
#define SYSTEM_H

#include <stdint.h>

#include "memmap.h"

#define JOB_MAGIC 0x4A4B4349u      /* "ICKJ" */
#define RESULT_MAGIC 0x524B4349u   /* "ICKR", the first data word */
#define RECORD_WORDS 15
#define MARK_BEGIN 1u
#define MARK_END 2u

struct job {
    uint32_t magic;
    uint32_t poses;
    double links[4];               /* l1 l2 l3 l4, metres */
    double q0[6];                  /* current joints of the first pose */
    double pose[][12];
};

#define JOB ((const struct job *)SYS_JOB_BASE)
#define JOB_MAX_POSES ((SYS_RAM_BASE + SYS_RAM_BYTES - SYS_JOB_BASE - sizeof(struct job)) \
                       / sizeof(double[12]))

static inline void result_word(uint32_t w)
{
    *(volatile uint32_t *)(SYS_RESULT_BASE + 0) = w;
}

static inline void result_mark(uint32_t w)
{
    *(volatile uint32_t *)(SYS_RESULT_BASE + 4) = w;
}

static inline void result_double(double x)
{
    union { double d; uint32_t w[2]; } u = { .d = x };
    result_word(u.w[0]);
    result_word(u.w[1]);
}

/* The low word of the CPU's cycle counter (RV32 rdcycle): enough for one IK call. The
   memory clobber keeps the IK's loads and stores between two readings. */
static inline uint32_t cycles(void)
{
    uint32_t c;
    __asm__ volatile ("rdcycle %0" : "=r"(c) : : "memory");
    return c;
}

/* PicoRV32's interrupt instructions (ENABLE_IRQ; written with .insn, the assembler does not
   know them): maskirq sets the mask of disabled lines (all of them after reset) and returns
   the old one; waitirq sleeps until a line is pending, masked or not, and returns them. */
static inline uint32_t irq_setmask(uint32_t mask)
{
    uint32_t old;
    __asm__ volatile (".insn r 0x0B, 6, 3, %0, %1, x0" : "=r"(old) : "r"(mask) : "memory");
    return old;
}

static inline uint32_t irq_wait(void)
{
    uint32_t pending;
    __asm__ volatile (".insn r 0x0B, 4, 4, %0, x0, x0" : "=r"(pending) : : "memory");
    return pending;
}

/* Exit codes of main() (the exit register). */
#define EXIT_OK 0             /* ran through the job */
#define EXIT_BAD_JOB 1        /* the job is malformed or too large */
#define EXIT_NO_COPROC 2      /* the co-processor's ID register does not read IKC_ID_MAGIC */

/* The job checked, the start marker sent, cur[] = the joints before the first pose. */
static inline int job_begin(double cur[6])
{
    if (JOB->magic != JOB_MAGIC || JOB->poses > JOB_MAX_POSES)
        return 0;
    result_word(RESULT_MAGIC);
    result_word(JOB->poses);
    for (int j = 0; j < 6; j++)
        cur[j] = JOB->q0[j];
    return 1;
}

/* Pose i's record; point to point: a solved pose's joints are the next one's current
   joints, an unsolved one's are NaN. */
static inline void job_record(uint32_t i, uint32_t status, uint32_t ik_cycles, int solved,
                              double q[6], double cur[6])
{
    for (int j = 0; j < 6; j++) {
        if (solved)
            cur[j] = q[j];
        else
            q[j] = __builtin_nan("");
    }
    result_word(i);
    result_word(status);
    result_word(ik_cycles);
    for (int j = 0; j < 6; j++)
        result_double(q[j]);
}

#endif
