/* Program (b): the IK through the co-processor with gen/ikcordic_regs.h and README.md's host
   code as it is (the Makefile extracts its C blocks, so this is the code the README shows),
   on this 32-bit bus's register stride. Built twice: ik_coproc polls STATUS (ikc_solve());
   ik_coproc_irq (USE_IRQ) starts with ikc_start(), sleeps in PicoRV32's waitirq until the
   co-processor's irq, whose handler is the README's ikc_irq_handler(), and reads the result
   with ikc_finish(). Follows the path point to point: a solved pose's joints are the next
   pose's current joints. Per pose it reports the STATUS word (0: a value did not fit the
   format, nothing was started), the cycles of the IK and the joints (system.h). */

#include "system.h"

#define IKC_BASE SYS_IKC_BASE
#define IKC_REG_STRIDE SYS_IKC_STRIDE
#pragma GCC diagnostic ignored "-Wunused-function"   /* each build uses half the README's */
#include "ikc_host.inc"

#define IKC_LINE (1u << SYS_IKC_IRQ)

#ifdef USE_IRQ
/* Called by start.S's interrupt entry with the pending lines. */
void irq_handler(uint32_t pending)
{
    if (pending & IKC_LINE)
        ikc_irq_handler();
}

/* One pose as ikc_solve() does it, interrupt-driven. Interrupts stay masked but while the
   CPU waits: with them masked, test ikc_events, then waitirq (it returns once a line is
   pending, masked or not), so that an interrupt between the test and the sleep is not lost;
   unmasking lets the handler run at the next instruction. */
static uint16_t solve(const double pose[12], const double current[6], double joints[6])
{
    if (!ikc_start(pose, current))
        return 0;
    while (!ikc_events) {
        irq_wait();
        irq_setmask(~IKC_LINE);
        irq_setmask(~0u);
    }
    return ikc_finish(joints);
}
#else
#define solve ikc_solve
#endif

int main(void)
{
    double cur[6], q[6];
    if (IKC_REG(IKC_ID) != IKC_ID_MAGIC)
        return EXIT_NO_COPROC;
    if (!job_begin(cur))
        return EXIT_BAD_JOB;
#ifdef USE_IRQ
    ikc_irq_init();
#endif
    for (uint32_t i = 0; i < JOB->poses; i++) {
        result_mark(MARK_BEGIN);
        uint32_t t0 = cycles();
        uint16_t st = solve(JOB->pose[i], cur, q);
        uint32_t t1 = cycles();
        result_mark(MARK_END);
        job_record(i, st, t1 - t0, (st & IKC_STATUS_DONE) != 0, q, cur);
    }
    return EXIT_OK;
}
