/* Program (b): the IK through the co-processor with gen/ikcordic_regs.h and README.md's host
   code as it is (the Makefile extracts its C blocks, so this is the code the README shows),
   on this 32-bit bus's register stride. Built once per API and driver: API_DOUBLE (the
   README's ikc_solve(), binary64 through the float windows), API_FLOAT (ikc_solve_f(),
   binary32) or API_FIXED (ikc_solve_q(), the codes), polling STATUS, or with USE_IRQ:
   ikc_write_inputs*(), ikc_start(), sleep in PicoRV32's waitirq until the co-processor's irq,
   whose handler is the README's ikc_irq_handler(), ikc_finish() and ikc_read_joints*(),
   or with PIPELINED: ikc_step*() (the current joints, Start, the next pose written while
   the co-processor works, the wait, the joints; the first pose written before the first
   call). Follows the path point to point: a solved pose's joints are the next pose's current
   joints. Per pose it reports the STATUS word (0: the codes API's value did not fit, nothing
   sent), the cycles of the IK call (the API's call,
   in the API's format: the job's doubles are put into it before the clock starts and the
   joints taken back after it stops) and the joints (system.h). */

#include "system.h"

#define IKC_BASE SYS_IKC_BASE
#define IKC_REG_STRIDE SYS_IKC_STRIDE
#pragma GCC diagnostic ignored "-Wunused-function"   /* each build uses part of the README's */
#include "ikc_host.inc"

#define IKC_LINE (1u << SYS_IKC_IRQ)

#if defined(API_FLOAT)
typedef float value_t;
#define WRITE_INPUTS ikc_write_inputs_f
#define WRITE_POSE ikc_write_pose_f
#define READ_JOINTS ikc_read_joints_f
#define SOLVE ikc_solve_f
#define STEP ikc_step_f
#define TO_VALUE(x) ((float)(x))
#define TO_DOUBLE(v) ((double)(v))
#elif defined(API_FIXED)
typedef ikc_word_t value_t;
#define WRITE_INPUTS ikc_write_inputs_q
#define WRITE_POSE ikc_write_pose_q
#define READ_JOINTS ikc_read_joints_q
#define SOLVE ikc_solve_q
#define STEP ikc_step_q
#define TO_VALUE(x) ikc_to_fixed((x), &fits)
#define TO_DOUBLE(v) ikc_to_double(v)
#else
typedef double value_t;
#define WRITE_INPUTS ikc_write_inputs
#define WRITE_POSE ikc_write_pose
#define READ_JOINTS ikc_read_joints
#define SOLVE ikc_solve
#define STEP ikc_step
#define TO_VALUE(x) (x)
#define TO_DOUBLE(v) (v)
#endif

#ifdef USE_IRQ
/* Called by start.S's interrupt entry with the pending lines. */
void irq_handler(uint32_t pending)
{
    if (pending & IKC_LINE)
        ikc_irq_handler();
}

/* One pose as SOLVE does it, interrupt-driven. Interrupts stay masked but while the CPU
   waits: with them masked, test ikc_events, then waitirq (it returns once a line is
   pending, masked or not), so that an interrupt between the test and the sleep is not lost;
   unmasking lets the handler run at the next instruction. */
static uint16_t solve(const value_t pose[12], const value_t current[6], value_t joints[6])
{
    WRITE_INPUTS(pose, current);
    ikc_start();
    while (!ikc_events) {
        irq_wait();
        irq_setmask(~IKC_LINE);
        irq_setmask(~0u);
    }
    uint16_t st = ikc_finish();
    if (st & IKC_STATUS_DONE)
        READ_JOINTS(joints);
    return st;
}
#else
#define solve SOLVE
#endif

/* Job pose i in the API's format; 0 if the codes API cannot hold it (the host rounds). */
static int convert_pose(uint32_t i, value_t pose[12])
{
    int fits = 1;
    for (int j = 0; j < 12; j++)
        pose[j] = TO_VALUE(JOB->pose[i][j]);
    (void)fits;
    return fits;
}

int main(void)
{
    double cur[6], q[6];
    value_t current[6], joints[6];
    if (IKC_REG(IKC_ID) != IKC_ID_MAGIC)
        return EXIT_NO_COPROC;
    if (!job_begin(cur))
        return EXIT_BAD_JOB;
#ifdef USE_IRQ
    ikc_irq_init();
#endif
#ifdef PIPELINED
    value_t next[12];
    int next_fits = JOB->poses ? convert_pose(0, next) : 0;
    if (next_fits)
        WRITE_POSE(next);
#endif
    for (uint32_t i = 0; i < JOB->poses; i++) {
        int fits = 1;      /* the codes API: the host rounds, and does not send what does not fit */
        for (int j = 0; j < 6; j++)
            current[j] = TO_VALUE(cur[j]);
#ifdef PIPELINED
        int sent = fits && next_fits;           /* this pose is in the registers */
        int more = i + 1 < JOB->poses;
        next_fits = more ? convert_pose(i + 1, next) : 0;
        result_mark(MARK_BEGIN);
        uint32_t t0 = cycles();
        uint16_t st = 0;                        /* 0: not sent */
        if (sent)
            st = STEP(current, next_fits ? next : 0, joints);
        else if (next_fits)                     /* not started: the next pose all the same */
            WRITE_POSE(next);
        uint32_t t1 = cycles();
#else
        value_t pose[12];
        fits = fits && convert_pose(i, pose);
        result_mark(MARK_BEGIN);
        uint32_t t0 = cycles();
        uint16_t st = fits ? solve(pose, current, joints) : 0;   /* 0: not sent */
        uint32_t t1 = cycles();
#endif
        result_mark(MARK_END);
        for (int j = 0; j < 6; j++)
            q[j] = TO_DOUBLE(joints[j]);
        job_record(i, st, t1 - t0, (st & IKC_STATUS_DONE) != 0, q, cur);
    }
    return EXIT_OK;
}
