"""The IK of docs/kinematics.md as a data-flow graph of CORDIC and arithmetic operations.

CORDIC-native: magnitudes and angles by vectoring, the n/o/a vectors brought into frame 3 by
two rotations each (by -theta1, then by psi = theta2 - theta3), no division anywhere.

Branch choice follows the current joints (the host writes them), one joint at a time, with
sign tests instead of angle comparisons:

- shoulder: theta1 or theta1 + pi, whichever is nearer the current theta1; that is the one
  with cos(theta1 - cur1) >= 0, i.e. the sign of u = c_cur1 pwx + s_cur1 pwy, and then
  H4 = +-sqrt(pwx^2 + pwy^2).
- elbow: the two solutions theta3 and pi - theta3 mirror about +-90 deg, so the nearer one
  has the sign of c3 equal to the sign of cos(cur3).
- wrist: theta4 or theta4 + pi, the one with cos(theta4 - cur4) >= 0.

Away from branch boundaries this is the golden model's nearest branch (tested).

Pose check (off the critical path; it needs only the pose and fills idle arithmetic slots):
R = [n o a] is a rotation exactly when n and o are orthonormal and a = n x o (this also
excludes reflections, det R = -1, which R^T R = I alone would not). The graph computes the
six residuals

    n.n - 1,  o.o - 1,  n.o,  a - n x o  (three components)

with MAC chains, their magnitudes by CNEG(e, e) = |e|, and the margins ``ortho_tol - |e|``;
SEL(m2, m1, m1) (m1 if m1 < 0 else m2) folds them into one value ``pose_margin`` that is
negative iff some residual exceeds ``ortho_tol``. That value is the flag ``invalid_pose``.
In fixed point the tolerance is ``ORTHO_TOL_LSB`` LSB (see ``ik.solvers``): a true
rotation rounded to the format gives residuals of at most about 3 LSB (each entry is off by
up to half an LSB, each MAC rounds once), so it is never refused, while any matrix whose
residuals exceed the tolerance is. The check nodes are ``covered``: a MAC saturates only for
entries so far from a unit vector that a residual is far outside the tolerance anyway, and
saturation keeps the sign the test needs.
"""

from __future__ import annotations

import math

from ikcordic.ik.dataflow import Graph, GraphBuilder, Op
from ikcordic.model.float_ik import ORTHO_TOL, SHOULDER_SINGULAR_TOL, WRIST_SINGULAR_TOL
from ikcordic.robot import Robot

__all__ = ["build_ik_graph", "POSE_INPUTS", "CURRENT_INPUTS", "POSE_CHECK_TOL"]

POSE_INPUTS = ("px", "py", "pz", "nx", "ny", "nz", "ox", "oy", "oz", "ax", "ay", "az")
CURRENT_INPUTS = ("cur1", "cur2", "cur3", "cur4", "cur5", "cur6")

#: Float tolerance of the graph's pose check. The float models refuse non-rotations before
#: the graph (``float_ik.pose_valid``, max |R^T R - I| <= ORTHO_TOL); a rotation that passes
#: that has residuals a - n x o of up to about 3 ORTHO_TOL, so the graph's check is wider.
POSE_CHECK_TOL = 4 * ORTHO_TOL


def build_ik_graph(robot: Robot, shoulder_tol: float = SHOULDER_SINGULAR_TOL,
                   wrist_tol: float = WRIST_SINGULAR_TOL,
                   ortho_tol: float = POSE_CHECK_TOL) -> Graph:
    g = GraphBuilder()
    A = g.arith
    px, py, pz, nx, ny, nz, ox, oy, oz, ax, ay, az = g.input(*POSE_INPUTS)
    cur1, cur2, cur3, cur4, cur5, cur6 = g.input(*CURRENT_INPUTS)
    l1, l2, l3, l4 = robot.l1, robot.l2, robot.l3, robot.l4
    zero, one, mone = g.const("zero", 0.0), g.const("one", 1.0), g.const("minus_one", -1.0)
    k_l1 = g.const("l1", l1)
    k_ml4 = g.const("minus_l4", -l4)
    k_minus_K = g.const("minus_l2sq_plus_l3sq", -(l2 * l2 + l3 * l3))
    k_2l2l3 = g.const("two_l2_l3", 2 * l2 * l3)
    k_l2 = g.const("l2", l2)
    k_s3 = g.const("l3_over_two_l2l3", l3 / (2 * l2 * l3))    # H1 -> l3 s3, C3 -> l3 c3
    k_ms3 = g.const("minus_l3_over_two_l2l3", -l3 / (2 * l2 * l3))
    k_pi = g.const("pi", math.pi)
    k_stol = g.const("shoulder_tol", shoulder_tol)
    k_wtol = g.const("wrist_tol", wrist_tol)

    # Current joints as cosines/sines: the branch rules' references. Off the critical path.
    c1c, s1c = g.crot(one, zero, cur1, ("c_cur1", "s_cur1"))
    c3c, _ = g.crot(one, zero, cur3, ("c_cur3", None))
    s4c, mc4c = g.crot(zero, mone, cur4, ("s_cur4", "mc_cur4"), doc="(sin, -cos) of cur4")
    mny, moy, may = (A(Op.NEG, f"m{v}", v) for v in (ny, oy, ay))

    # Wrist centre (eq. 1). Saturation in the position terms (up to H1) means a wrist centre
    # farther than the format's range, which is beyond any reach the generator accepts.
    far = dict(on_err="unreachable", doc="saturates only for a wrist centre out of reach")
    pwx = A(Op.MAC, "pwx", k_ml4, ax, px, **far)
    pwy = A(Op.MAC, "pwy", k_ml4, ay, py, **far)
    pwz = A(Op.MAC, "pwz", k_ml4, az, pz, **far)
    l1_pwz = A(Op.SUB, "l1_minus_pwz", k_l1, pwz, **far)

    # Shoulder (eq. 2): vector (pwx, pwy) while u decides between phi1 and phi1 + pi.
    u = A(Op.MAC, "u_shoulder", pwx, c1c, A(Op.MUL, "pwy_s_cur1", pwy, s1c))
    rho, phi1 = g.cvec(pwx, pwy, zero, ("rho", "phi1"), on_err="covered",
                       doc="(0, 0) only at the shoulder singularity, where SEL takes cur1")
    t1_regular = A(Op.SEL, "theta1_reg", phi1, A(Op.ASUB, "phi1_flip", phi1, k_pi), u)
    shoulder_margin = A(Op.SUB, "shoulder_margin", rho, k_stol)
    t1 = A(Op.SEL, "theta1", t1_regular, cur1, shoulder_margin)
    H4 = A(Op.CNEG, "H4", rho, u)

    # Elbow (eq. 3): H1 = 2 l2 l3 s3, 2 l2 l3 |c3| by hyperbolic vectoring.
    # (l1 - pwz)^2 goes in last: it is one subtraction later than pwx and pwy.
    H1 = A(Op.MAC, "H1", l1_pwz, l1_pwz,
           A(Op.MAC, "H1_xy", pwx, pwx, A(Op.MAC, "H1_y", pwy, pwy, k_minus_K, **far), **far), **far)
    C3m, _ = g.hvec(k_2l2l3, H1, zero, ("C3_mag", None), on_err="unreachable",
                    doc="|H1| >= 2 l2 l3: the wrist centre is out of reach")
    C3 = A(Op.CNEG, "C3", C3m, c3c)
    _, t3 = g.cvec(C3, H1, zero, (None, "theta3"))
    H2 = A(Op.MAC, "H2", H1, k_s3, k_l2)
    H3 = A(Op.MUL, "H3", C3, k_s3)
    mH3 = A(Op.MUL, "minus_H3", C3, k_ms3)

    # Upper arm (eq. 4): theta2 = atan2(-H5, -H6).
    H5 = A(Op.MAC, "H5", H2, l1_pwz, A(Op.MUL, "minus_H3_H4", mH3, H4))
    H6 = A(Op.MAC, "H6", H2, H4, A(Op.MUL, "H3_g", H3, l1_pwz))
    mH5 = A(Op.NEG, "minus_H5", H5)
    mH6 = A(Op.NEG, "minus_H6", H6)
    _, t2 = g.cvec(mH6, mH5, zero, (None, "theta2"))
    psi = A(Op.ASUB, "psi", t2, t3)

    # n, o, a into frame 3: rotate (vx, -vy) by theta1 -> (v1x, v'_z), then (v1x, vz) by psi.
    H7, nbz = g.crot(nx, mny, t1, ("H7", "nb_z"))
    o1x, obz = g.crot(ox, moy, t1, ("o1x", "ob_z"))
    a1x, abz = g.crot(ax, may, t1, ("a1x", "ab_z"))
    H8, nby = g.crot(H7, nz, psi, ("H8", "nb_y"))
    obx, oby = g.crot(o1x, oz, psi, ("ob_x", "ob_y"))
    abx, aby = g.crot(a1x, az, psi, ("ab_x", "ab_y"))

    # Wrist (eqs. 5-7). sigma = sign(u4), u4 = -a'_x c_cur4 + a'_z s_cur4.
    u4 = A(Op.MAC, "u_wrist", abz, s4c, A(Op.MUL, "abx_mc_cur4", abx, mc4c))
    s5m, phi4 = g.cvec(A(Op.NEG, "minus_ab_x", abx), abz, zero, ("s5_mag", "phi4"),
                       on_err="covered",
                       doc="(0, 0) only at the wrist singularity, where SEL takes cur4")
    t4_regular = A(Op.SEL, "theta4_reg", phi4, A(Op.ASUB, "phi4_flip", phi4, k_pi), u4)
    S5 = A(Op.CNEG, "S5", s5m, u4)
    _, t5 = g.cvec(aby, S5, zero, (None, "theta5"))
    N = A(Op.CNEG, "wrist_n", nby, u4)
    O = A(Op.CNEG, "wrist_o", A(Op.NEG, "minus_ob_y", oby), u4)
    _, t6v = g.cvec(N, O, zero, (None, "theta6_vec"), on_err="covered",
                    doc="(0, 0) only at the wrist singularity")
    # Singular wrist: theta4 = cur4 and theta6 takes the rest:
    #   c5 > 0: theta6 = atan2(-o'_x, n'_x) - theta4;  c5 < 0: theta6 = theta4 - atan2(-o'_x, -n'_x)
    wrist_margin = A(Op.SUB, "wrist_margin", s5m, k_wtol)
    t4 = A(Op.SEL, "theta4", t4_regular, cur4, wrist_margin)
    Nx = A(Op.CNEG, "sing_n", H8, aby)      # H8 = n'_x
    _, phis = g.cvec(Nx, A(Op.NEG, "minus_ob_x", obx), zero, (None, "wrist_sum"))
    t6s = A(Op.CNEG, "theta6_sing", A(Op.ASUB, "wrist_rest", phis, cur4), aby)
    t6 = A(Op.SEL, "theta6", t6v, t6s, wrist_margin)

    margin = _pose_check(g, ortho_tol, (nx, ny, nz), (ox, oy, oz), (ax, ay, az), mny, mone)

    g.results.update(q1=t1, q2=t2, q3=t3, q4=t4, q5=t5, q6=t6)
    g.terms.update(pwx=pwx, pwy=pwy, pwz=pwz, H1=H1, H2=H2, H3=H3, H4=H4, H5=H5, H6=H6,
                   H7=H7, H8=H8)
    g.flags.update(shoulder_singular=shoulder_margin, wrist_singular=wrist_margin, invalid_pose=margin)
    del cur2, cur5, cur6   # the branch rules need only cur1, cur3, cur4
    return g.build()


def _pose_check(g: GraphBuilder, tol: float, n, o, a, mny: str, mone: str) -> str:
    """The residuals of R = [n o a] against a rotation, folded into one margin that is < 0
    iff some |residual| > tol (see the module docstring)."""
    A = g.arith
    k_tol = g.const("ortho_tol", tol)
    chk = dict(on_err="covered", doc="pose check: saturates only far outside the tolerance")
    nx, ny, nz = n
    ox, oy, oz = o
    ax, ay, az = a
    mnx, mnz = A(Op.NEG, "mnx", nx), A(Op.NEG, "mnz", nz)
    res = [
        A(Op.MAC, "chk_nn", nx, nx, A(Op.MAC, "chk_nn_yz", ny, ny,
                                      A(Op.MAC, "chk_nn_z", nz, nz, mone, **chk), **chk), **chk),
        A(Op.MAC, "chk_oo", ox, ox, A(Op.MAC, "chk_oo_yz", oy, oy,
                                      A(Op.MAC, "chk_oo_z", oz, oz, mone, **chk), **chk), **chk),
        A(Op.MAC, "chk_no", nx, ox, A(Op.MAC, "chk_no_yz", ny, oy,
                                      A(Op.MUL, "chk_no_z", nz, oz, **chk), **chk), **chk),
        # a - n x o, one component each: a_x - ny oz + nz oy, a_y - nz ox + nx oz,
        # a_z - nx oy + ny ox
        A(Op.MAC, "chk_ax", mny, oz, A(Op.MAC, "chk_ax_1", nz, oy, ax, **chk), **chk),
        A(Op.MAC, "chk_ay", mnz, ox, A(Op.MAC, "chk_ay_1", nx, oz, ay, **chk), **chk),
        A(Op.MAC, "chk_az", mnx, oy, A(Op.MAC, "chk_az_1", ny, ox, az, **chk), **chk),
    ]
    margin = None
    for i, e in enumerate(res):
        m = A(Op.SUB, f"{e}_margin", k_tol, A(Op.CNEG, f"{e}_abs", e, e, **chk), **chk)
        name = "pose_margin" if i == len(res) - 1 else f"{e}_fold"
        margin = m if margin is None else A(Op.SEL, name, margin, m, m, **chk)
    return margin
