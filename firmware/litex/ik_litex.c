/* The LiteX SoC's firmware (ikcordic.flows.litex_soc): README.md's host code as it is (the
   Makefile extracts its C blocks) on VexRiscv, against ikcordic_wb on the SoC's Wishbone bus
   at LiteX's IKCORDIC_BASE (generated/mem.h), its irq on LiteX's line IKCORDIC_INTERRUPT
   (generated/soc.h). From ROM, with LiteX's crt0.S (whose trap entry calls isr()).

   The poses of job.h (written by the flow) are solved twice, following the path point to
   point (a solved pose's joints are the next pose's current joints, as
   `ikcordic ik --follow` does): first polling (ikc_solve(), the interrupt masked), then
   interrupt-driven (ikc_irq_init(), ikc_start(), the README's ikc_irq_handler() called by
   isr(), ikc_finish()). Each pose is one line on the UART,

       IKC <polling|irq> <i> <STATUS, 4 hex digits> <interrupts taken> <q1> ... <q6>

   q as the 16 hex digits of the double's bits (NaN where there is no solution; the
   co-processor converts the doubles: a value the format cannot hold ends the Start with ERR);
   "timeout" instead of the status: the
   interrupt-driven wait saw no interrupt. Then "IKC end" and the simulation is finished
   (LiteX's SimFinish CSR). */

#include <stdint.h>

#include <irq.h>
#include <generated/csr.h>
#include <generated/mem.h>
#include <generated/soc.h>

#define IKC_BASE IKCORDIC_BASE
#define IKC_REG_STRIDE 4      /* ikcordic_wb: register a at byte 4 a */
#pragma GCC diagnostic ignored "-Wunused-function"
#include "ikc_host.inc"

#include "job.h"              /* JOB_POSES, job_q0[6], job_pose[JOB_POSES][12] */

#define IKC_LINE (1u << IKCORDIC_INTERRUPT)
/* Iterations of the interrupt-driven wait before it gives up: Start -> End is a few hundred
   cycles, this some hundred thousand. */
#define SPIN_LIMIT (1u << 16)

static volatile uint32_t ikc_irqs;    /* co-processor interrupts taken by isr() */

void isr(void);
void isr(void)
{
    uint32_t pending = irq_pending() & irq_getmask();
    if (pending & IKC_LINE) {
        ikc_irqs++;
        ikc_irq_handler();
    }
}

static void out_char(char c)
{
    while (uart_txfull_read())
        ;
    uart_rxtx_write((uint8_t)c);
}

static void out_str(const char *s)
{
    while (*s)
        out_char(*s++);
}

static void out_hex(uint32_t v, int digits)
{
    for (int i = digits - 1; i >= 0; i--)
        out_char("0123456789abcdef"[(v >> (4 * i)) & 0xf]);
}

static void out_dec(uint32_t v)
{
    char buf[11];
    int n = 0;
    do
        buf[n++] = (char)('0' + v % 10);
    while (v /= 10);
    while (n)
        out_char(buf[--n]);
}

static void out_double(double x)
{
    union { double d; uint32_t w[2]; } u = { .d = x };
    out_hex(u.w[1], 8);
    out_hex(u.w[0], 8);
}

static void finish(void)
{
#ifdef CSR_SIM_FINISH_BASE
    sim_finish_finish_write(1);
#endif
    for (;;)
        ;
}

/* ikc_solve(), interrupt-driven: *timeout when no interrupt came. */
static uint16_t solve_irq(const double pose[12], const double current[6], double joints[6],
                          int *timeout)
{
    ikc_write_inputs(pose, current);
    ikc_start();
    for (uint32_t n = 0; !ikc_events; n++)
        if (n == SPIN_LIMIT) {
            *timeout = 1;
            return 0;
        }
    uint16_t st = ikc_finish();
    if (st & IKC_STATUS_DONE)
        ikc_read_joints(joints);
    return st;
}

static void run(int use_irq)
{
    double cur[6], q[6];
    for (int j = 0; j < 6; j++)
        cur[j] = job_q0[j];
    for (uint32_t i = 0; i < JOB_POSES; i++) {
        int timeout = 0;
        uint32_t irqs0 = ikc_irqs;
        uint16_t st = use_irq ? solve_irq(job_pose[i], cur, q, &timeout)
                              : ikc_solve(job_pose[i], cur, q);
        int solved = (st & IKC_STATUS_DONE) != 0;
        for (int j = 0; j < 6; j++) {
            if (solved)
                cur[j] = q[j];
            else
                q[j] = __builtin_nan("");
        }
        out_str(use_irq ? "IKC irq " : "IKC polling ");
        out_dec(i);
        out_char(' ');
        if (timeout)
            out_str("timeout");
        else
            out_hex(st, 4);
        out_char(' ');
        out_dec(ikc_irqs - irqs0);
        for (int j = 0; j < 6; j++) {
            out_char(' ');
            out_double(q[j]);
        }
        out_char('\n');
    }
}

int main(void)
{
    out_str("IKC begin ");
    out_dec(JOB_POSES);
    out_char('\n');
    if (IKC_REG(IKC_ID) != IKC_ID_MAGIC) {
        out_str("IKC no co-processor at IKCORDIC_BASE\n");
        finish();
    }
    irq_setmask(0);
    run(0);
    ikc_irq_init();
    irq_setmask(IKC_LINE);
    irq_setie(1);
    run(1);
    out_str("IKC end\n");
    finish();
    return 0;
}
