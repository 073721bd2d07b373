/* Program (a), the paper's software baseline: the IK in software on the CPU, the golden
   model's algorithm (hdl/ikcordic/model/float_ik.py) in C, double precision with libm (soft
   float: RV32IM has no FPU), its branch rule included, following the path point to point as
   `ikcordic ik --follow` does. Every expression is the model's, in the model's order, so the
   joints agree with it to rounding (the test asks for 1e-9 rad).

   For robots without joint limits (the paper's): the model's limit handling is not here.
   Per pose it reports the Status flags of ikcordic.model.float_ik.Status, the cycles of the
   IK call and the joints (system.h). */

#include <math.h>

#include "system.h"

/* ikcordic.model.float_ik's constants (sim/test_system.py checks that they are the same). */
#define ORTHO_TOL 1e-6
#define REACH_TOL 1e-9
#define WRIST_SINGULAR_TOL 1e-6
#define SHOULDER_SINGULAR_TOL 1e-6
#define ST_WRIST_SINGULAR 1u
#define ST_SHOULDER_SINGULAR 2u
#define ST_UNREACHABLE 4u
#define ST_INVALID 8u

#define PI 3.141592653589793           /* np.pi */

static double max2(double a, double b)   /* np.maximum without NaN */
{
    return a >= b ? a : b;
}

/* ikcordic.angles.wrap_angle: pi - np.mod(pi - x, 2 pi), np.mod being floor-mod. */
static double wrap_angle(double x)
{
    const double b = 2 * PI;
    double m = fmod(PI - x, b);
    if (m != 0.0) {
        if ((m < 0) != (b < 0))
            m += b;
    } else {
        m = copysign(0.0, b);
    }
    return PI - m;
}

static double minus_pi_to_pi(double y)
{
    return y == -PI ? PI : y;
}

static double plus_pi(double x)  { return minus_pi_to_pi(x - copysign(PI, x)); }
static double pi_minus(double x) { return minus_pi_to_pi(copysign(PI, x) - x); }
static double neg(double x)      { return minus_pi_to_pi(-x); }

static double wrap2(double x)
{
    return x - (x > PI ? 2 * PI : 0.0) + (x <= -PI ? 2 * PI : 0.0);
}

/* _joint_distance without limits: |v - cur| wrapped by 2 pi (cur already wrapped). */
static double joint_distance(double v, double cur)
{
    double d = fabs(v - cur);
    double e = 2 * PI - d;
    return d <= e ? d : e;
}

static double dot(const double *u, const double *v)
{
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

/* The branch nearest the current joints; returns the status flags, q[] when solved. Not
   inlined, so that the cycle count around the call is the IK's alone. */
static __attribute__((noinline)) unsigned ik(const double links[4], const double pose[12],
                                              const double current[6], double q[6])
{
    const double *P = pose, *n = pose + 3, *o = pose + 6, *a = pose + 9;
    int finite = 1;
    for (int i = 0; i < 12; i++)
        finite &= isfinite(pose[i]);
    for (int i = 0; i < 6; i++)
        finite &= isfinite(current[i]);
    if (!finite)
        return ST_INVALID;
    double err = fabs(dot(n, n) - 1);
    err = max2(err, fabs(dot(o, o) - 1));
    err = max2(err, fabs(dot(a, a) - 1));
    err = max2(err, fabs(dot(n, o)));
    err = max2(err, fabs(dot(n, a)));
    err = max2(err, fabs(dot(o, a)));
    double det = (n[0] * (o[1] * a[2] - o[2] * a[1])
                  - n[1] * (o[0] * a[2] - o[2] * a[0])
                  + n[2] * (o[0] * a[1] - o[1] * a[0]));
    if (!(err <= ORTHO_TOL && det > 0))
        return ST_INVALID;

    const double l1 = links[0], l2 = links[1], l3 = links[2], l4 = links[3];
    double pwx = P[0] - l4 * a[0], pwy = P[1] - l4 * a[1], pwz = P[2] - l4 * a[2];   /* (1) */
    double r2 = pwx * pwx + pwy * pwy;
    int shoulder_singular = r2 < SHOULDER_SINGULAR_TOL * SHOULDER_SINGULAR_TOL;
    double t1 = atan2(pwy, pwx);                                                     /* (2) */
    double r = sqrt(r2);
    double c1 = pwx / r, s1 = pwy / r;
    if (shoulder_singular) {          /* keep the current theta1 */
        t1 = wrap_angle(current[0]);
        c1 = cos(t1);
        s1 = sin(t1);
    }

    double k = 2 * l2 * l3;
    double hp = l1 - pwz;
    double H1 = r2 + hp * hp - (l2 * l2 + l3 * l3);
    if (!(fabs(H1) <= k * (1 + REACH_TOL)))
        return ST_UNREACHABLE;
    double H1c = H1 < -k ? -k : H1 > k ? k : H1;
    double C3 = sqrt(k * k - H1c * H1c);
    double t3 = atan2(H1c, C3);                                                      /* (3) */
    double t3e[2] = {t3, pi_minus(t3)};
    double s3 = H1c / k, c3[2] = {C3 / k, -C3 / k};
    double H2 = l2 + l3 * s3;
    double H4 = c1 * pwx + s1 * pwy;
    double n1x = c1 * n[0] + s1 * n[1], o1x = c1 * o[0] + s1 * o[1];
    double a1x = c1 * a[0] + s1 * a[1];
    double abz = s1 * a[0] - c1 * a[1];

    /* Per elbow e of shoulder 0: theta2, theta3 and the sigma = +1 wrist. */
    double t2[2], t4[2], t5[2], t6[2], obx[2], nbx[2], aby[2];
    int sing[2];
    for (int e = 0; e < 2; e++) {
        double H3 = l3 * c3[e];
        double H5 = H2 * hp - H3 * H4;
        double H6 = H2 * H4 + H3 * hp;
        t2[e] = atan2(-H5, -H6);                                                     /* (4) */
        double rho = sqrt(H5 * H5 + H6 * H6);
        double c2 = -H6 / rho, s2 = -H5 / rho;
        if (rho == 0) {               /* the wrist centre on the shoulder (l2 = l3) */
            c2 = cos(t2[e]);
            s2 = sin(t2[e]);
        }
        double cp = c2 * c3[e] + s2 * s3, sp = s2 * c3[e] - c2 * s3;   /* psi = t2 - t3 */
        nbx[e] = cp * n1x - sp * n[2];
        double nby = sp * n1x + cp * n[2];
        obx[e] = cp * o1x - sp * o[2];
        double oby = sp * o1x + cp * o[2];
        double abx = cp * a1x - sp * a[2];
        aby[e] = sp * a1x + cp * a[2];
        double s5m = sqrt(abx * abx + abz * abz);
        sing[e] = s5m < WRIST_SINGULAR_TOL;
        t4[e] = atan2(abz, -abx);                                                    /* (6) */
        t5[e] = atan2(s5m, aby[e]);                                                  /* (7) */
        t6[e] = atan2(-oby, nby);                                                    /* (5) */
    }

    /* The four arm configurations a = 2 shoulder + elbow; a = 2, 3 are the shoulder flips
       of a = 1, 0. wrist[j][a] is theta4..6 of the sigma = +1 branch. */
    double t1s[2] = {t1, plus_pi(t1)};
    double t2a[4] = {t2[0], t2[1], pi_minus(t2[1]), pi_minus(t2[0])};
    double t3a[4] = {t3e[0], t3e[1], t3e[0], t3e[1]};
    int sing_a[4] = {sing[0], sing[1], sing[1], sing[0]};
    double wrist[3][4];
    for (int e = 0; e < 2; e++) {
        wrist[0][e] = t4[e];
        wrist[1][e] = t5[e];
        wrist[2][e] = t6[e];
        wrist[0][3 - e] = plus_pi(t4[e]);
        wrist[1][3 - e] = t5[e];
        wrist[2][3 - e] = t6[e];
    }
    for (int e = 0; e < 2; e++) {
        if (!sing[e])
            continue;
        /* W = RotY(t4 +- t6): keep t4 at its current value, theta6 takes the rest. */
        double t4c = wrap_angle(current[3]);
        double t6s = wrap2(aby[e] >= 0 ? atan2(-obx[e], nbx[e]) - t4c
                                       : t4c - atan2(-obx[e], -nbx[e]));
        wrist[0][e] = wrist[0][3 - e] = t4c;
        wrist[2][e] = t6s;
        wrist[2][3 - e] = plus_pi(t6s);
    }

    /* The branch b = 4 shoulder + 2 elbow + wrist flip nearest the current joints (max-abs
       joint difference; ties: the lowest b). The flip's distances follow from sigma = +1's:
       |wrap(t + pi - c)| = pi - |wrap(t - c)|. */
    double cur[6];
    for (int j = 0; j < 6; j++)
        cur[j] = wrap_angle(current[j]);
    int best = 0;
    double best_d = INFINITY;
    for (int b = 0; b < 8; b++) {
        int arm = b / 2;
        double d_arm = max2(joint_distance(t1s[arm / 2], cur[0]),
                            max2(joint_distance(t2a[arm], cur[1]),
                                 joint_distance(t3a[arm], cur[2])));
        double d4 = joint_distance(wrist[0][arm], cur[3]);
        double d5 = joint_distance(wrist[1][arm], cur[4]);
        double d6 = joint_distance(wrist[2][arm], cur[5]);
        double d;
        if (b & 1) {
            double f4 = sing_a[arm] ? d4 : PI - d4, f6 = sing_a[arm] ? d6 : PI - d6;
            double f5 = joint_distance(-wrist[1][arm], cur[4]);
            d = max2(max2(d_arm, f4), max2(f5, f6));
        } else {
            d = max2(max2(d_arm, d4), max2(d5, d6));
        }
        if (d < best_d) {
            best_d = d;
            best = b;
        }
    }

    int arm = best / 2;
    double w4 = wrist[0][arm], w5 = wrist[1][arm], w6 = wrist[2][arm];
    if (best & 1) {                   /* sigma = -1: (t4 + pi, -t5, t6 + pi) */
        if (!sing_a[arm]) {
            w4 = plus_pi(w4);
            w6 = plus_pi(w6);
        }
        w5 = neg(w5);
    }
    q[0] = t1s[best / 4];
    q[1] = t2a[arm];
    q[2] = t3a[arm];
    q[3] = w4;
    q[4] = w5;
    q[5] = w6;
    return (shoulder_singular ? ST_SHOULDER_SINGULAR : 0u)
         | (sing_a[arm] ? ST_WRIST_SINGULAR : 0u);
}

int main(void)
{
    double cur[6], q[6];
    if (!job_begin(cur))
        return EXIT_BAD_JOB;
    for (uint32_t i = 0; i < JOB->poses; i++) {
        result_mark(MARK_BEGIN);
        uint32_t t0 = cycles();
        unsigned st = ik(JOB->links, JOB->pose[i], cur, q);
        uint32_t t1 = cycles();
        result_mark(MARK_END);
        job_record(i, st, t1 - t0, !(st & (ST_UNREACHABLE | ST_INVALID)), q, cur);
    }
    return EXIT_OK;
}
