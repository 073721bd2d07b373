/* Program (b): the IK through the co-processor, with gen/ikcordic_regs.h and README.md's
   ikc_solve() as they are (the Makefile extracts the function from README.md, so this is
   the code the README shows), polling STATUS. Follows the path point to point: a solved
   pose's joints are the next pose's current joints. Per pose it reports the STATUS word
   ikc_solve() returned (0: a value did not fit the format, nothing was started), the
   cycles of the call and the joints (system.h). */

#include "system.h"
#include "ikcordic_regs.h"

#define IKC_BASE SYS_IKC_BASE
/* A 32-bit bus: one 16-bit register per 32-bit word (sim/system/ikc_bridge.v). The README's
   IKC_REG is the 16-bit bus's, registers 2 bytes apart. */
#define IKC_REG(a) (((volatile uint16_t *)IKC_BASE)[2 * (a)])

#include "ikc_solve.inc"

int main(void)
{
    double cur[6], q[6];
    if (IKC_REG(IKC_ID) != IKC_ID_MAGIC)
        return EXIT_NO_COPROC;
    if (!job_begin(cur))
        return EXIT_BAD_JOB;
    for (uint32_t i = 0; i < JOB->poses; i++) {
        result_mark(MARK_BEGIN);
        uint32_t t0 = cycles();
        uint16_t st = ikc_solve(JOB->pose[i], cur, q);
        uint32_t t1 = cycles();
        result_mark(MARK_END);
        job_record(i, st, t1 - t0, (st & IKC_STATUS_DONE) != 0, q, cur);
    }
    return EXIT_OK;
}
