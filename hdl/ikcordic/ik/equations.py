"""The IK of docs/kinematics.md as a data-flow graph of CORDIC and arithmetic operations.

CORDIC-native: magnitudes and angles by vectoring, the n/o/a vectors brought into frame 3 by
two rotations each (by -theta1, then by psi = theta2 - theta3), no division anywhere.

All eight branches (``ikcordic.branches``: b = 4 shoulder + 2 elbow + wrist) are computed.
Only shoulder 0's two arm configurations (both elbows) go through the CORDIC; shoulder 1's
follow by identities (theta1 + pi, pi - theta2, pi - theta3, wrist (theta4 + pi, theta5,
theta6)), and every wrist flip is (theta4 + pi, -theta5, theta6 + pi), or keeps theta4 and
theta6 at the wrist singularity: so the second arm costs 4 CORDIC passes of its own (theta2
and the three rotations by psi are shared per elbow, the wrist's four vectorings per arm),
and the flips are angle subtractions in idle arithmetic slots.

For the branch rule the graph computes, per branch, each joint's distance from the current
joint (``graph.distances``); the choice among them is the rule's (``branches.choose``),
made by the co-processor's chooser as the distances are written (``coproc.chooser``).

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

from ikcordic.branches import N_BRANCHES, branch_bits, branch_index, hw_limits
from ikcordic.ik.dataflow import Graph, GraphBuilder, Op
from ikcordic.ik.fkcheck import FK_INPUTS, add_fk_check
from ikcordic.ik.inputs import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.model.float_ik import ORTHO_TOL, SHOULDER_SINGULAR_TOL, WRIST_SINGULAR_TOL
from ikcordic.robot import Robot

__all__ = ["build_ik_graph", "POSE_INPUTS", "CURRENT_INPUTS", "POSE_CHECK_TOL"]


#: Float tolerance of the graph's pose check. The float models refuse non-rotations before
#: the graph (``float_ik.pose_valid``, max |R^T R - I| <= ORTHO_TOL); a rotation that passes
#: that has residuals a - n x o of up to about 3 ORTHO_TOL, so the graph's check is wider.
POSE_CHECK_TOL = 4 * ORTHO_TOL


def build_ik_graph(robot: Robot, shoulder_tol: float = SHOULDER_SINGULAR_TOL,
                   wrist_tol: float = WRIST_SINGULAR_TOL,
                   ortho_tol: float = POSE_CHECK_TOL, fk_tol: tuple | None = None) -> Graph:
    """``fk_tol``: (position, direction) tolerances of the forward-kinematics check of the
    joints in the inputs ``ik.fkcheck.FK_INPUTS`` (the co-processor's self-check: flag
    ``fk_residual``), or None for none."""
    g = GraphBuilder()
    A = g.arith
    px, py, pz, nx, ny, nz, ox, oy, oz, ax, ay, az = g.input(*POSE_INPUTS)
    zero = g.const("zero", 0.0)
    # The current joints wrapped once into (-pi, pi] (a host may write any angle the format
    # holds): every use below is modulo 2 pi, off the critical path.
    cur = tuple(A(Op.ASUB, f"{c}_wrapped", c, "zero") for c in g.input(*CURRENT_INPUTS))
    cur1, cur4 = cur[0], cur[3]
    l1, l2, l3, l4 = robot.l1, robot.l2, robot.l3, robot.l4
    mone = g.const("minus_one", -1.0)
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
    mny, moy, may = (A(Op.NEG, f"m{v}", v) for v in (ny, oy, ay))

    # Wrist centre (eq. 1). Saturation in the position terms (up to H1) means a wrist centre
    # farther than the format's range, which is beyond any reach the generator accepts.
    far = dict(on_err="unreachable", doc="saturates only for a wrist centre out of reach")
    pwx = A(Op.MAC, "pwx", k_ml4, ax, px, **far)
    pwy = A(Op.MAC, "pwy", k_ml4, ay, py, **far)
    pwz = A(Op.MAC, "pwz", k_ml4, az, pz, **far)
    l1_pwz = A(Op.SUB, "l1_minus_pwz", k_l1, pwz, **far)

    # Shoulder 0 (eq. 2): theta1 = atan2(pwy, pwx), H4 = +sqrt(pwx^2 + pwy^2); at the
    # singularity theta1 keeps the current one. Shoulder 1 follows by identities (below).
    rho, phi1 = g.cvec(pwx, pwy, zero, ("rho", "phi1"), on_err="covered",
                       doc="(0, 0) only at the shoulder singularity, where SEL takes cur1")
    shoulder_margin = A(Op.SUB, "shoulder_margin", rho, k_stol)
    t1 = A(Op.SEL, "theta1", phi1, cur1, shoulder_margin)
    H4 = rho

    # Elbow (eq. 3): H1 = 2 l2 l3 s3, 2 l2 l3 |c3| by hyperbolic vectoring; elbow 0 has
    # c3 >= 0, elbow 1 is pi - theta3 with -C3 (so H3 and -H3 swap).
    # (l1 - pwz)^2 goes in last: it is one subtraction later than pwx and pwy.
    H1 = A(Op.MAC, "H1", l1_pwz, l1_pwz,
           A(Op.MAC, "H1_xy", pwx, pwx, A(Op.MAC, "H1_y", pwy, pwy, k_minus_K, **far), **far), **far)
    C3, _ = g.hvec(k_2l2l3, H1, zero, ("C3", None), on_err="unreachable",
                   doc="|H1| >= 2 l2 l3: the wrist centre is out of reach")
    _, t3 = g.cvec(C3, H1, zero, (None, "theta3"))
    t3_1 = A(Op.ASUB, "theta3_e1", k_pi, t3)
    H2 = A(Op.MAC, "H2", H1, k_s3, k_l2)
    H3 = A(Op.MUL, "H3", C3, k_s3)
    mH3 = A(Op.MUL, "minus_H3", C3, k_ms3)

    # n, o, a rotated by -theta1 (shared by both elbows): (vx, -vy) by theta1 -> (v1x, v'_z).
    H7, nbz = g.crot(nx, mny, t1, ("H7", "nb_z"))
    o1x, obz = g.crot(ox, moy, t1, ("o1x", "ob_z"))
    a1x, abz = g.crot(ax, may, t1, ("a1x", "ab_z"))
    del nbz, obz

    arms = []
    for e, (h3, mh3, th3) in enumerate(((H3, mH3, t3), (mH3, H3, t3_1))):
        x = "" if e == 0 else "_e1"
        # Upper arm (eq. 4): theta2 = atan2(-H5, -H6).
        H5 = A(Op.MAC, f"H5{x}", H2, l1_pwz, A(Op.MUL, f"minus_H3_H4{x}", mh3, H4))
        H6 = A(Op.MAC, f"H6{x}", H2, H4, A(Op.MUL, f"H3_g{x}", h3, l1_pwz))
        _, t2 = g.cvec(A(Op.NEG, f"minus_H6{x}", H6), A(Op.NEG, f"minus_H5{x}", H5), zero,
                       (None, f"theta2{x}"))
        psi = A(Op.ASUB, f"psi{x}", t2, th3)
        # into frame 3: (v1x, vz) rotated by psi.
        H8, nby = g.crot(H7, nz, psi, (f"H8{x}", f"nb_y{x}"))
        obx, oby = g.crot(o1x, oz, psi, (f"ob_x{x}", f"ob_y{x}"))
        abx, aby = g.crot(a1x, az, psi, (f"ab_x{x}", f"ab_y{x}"))
        arms.append(dict(t2=t2, t3=th3, H3=h3, H5=H5, H6=H6, H8=H8,
                         wrist=_wrist(g, x, cur4, zero, k_pi, k_wtol, H8, nby, obx, oby,
                                      abx, aby, abz)))

    solutions = _solutions(g, t1, k_pi, arms)
    margin = _pose_check(g, ortho_tol, (nx, ny, nz), (ox, oy, oz), (ax, ay, az), mny, mone)
    _choose(g, robot, solutions, cur, arms)

    a0 = arms[0]
    g.terms.update(pwx=pwx, pwy=pwy, pwz=pwz, H1=H1, H2=H2, H3=a0["H3"], H4=H4, H5=a0["H5"],
                   H6=a0["H6"], H7=H7, H8=a0["H8"])
    g.flags.update(shoulder_singular=shoulder_margin, invalid_pose=margin)
    if fk_tol is not None:           # in slots the IK leaves free, never delaying it
        pose = dict(zip(POSE_INPUTS, (px, py, pz, nx, ny, nz, ox, oy, oz, ax, ay, az)))
        g.background = True
        g.flags["fk_residual"] = add_fk_check(g, robot, pose, g.input(*FK_INPUTS),
                                              (pwx, pwy, pwz), *fk_tol)
        g.background = False
    return g.build()


def _wrist(g: GraphBuilder, x, cur4, zero, k_pi, k_wtol, H8, nby, obx, oby, abx, aby, abz):
    """Eqs. 5-7 for one arm configuration, both wrist branches. sigma = +1: theta4 =
    atan2(a'_z, -a'_x), theta5 = atan2(|s5|, a'_y), theta6 = atan2(-o'_y, n'_y); sigma = -1 is
    (theta4 + pi, -theta5, theta6 + pi). At the wrist singularity theta4 = cur4 and theta6
    takes the rest:
    c5 > 0: theta6 = atan2(-o'_x, n'_x) - theta4;  c5 < 0: theta6 = theta4 - atan2(-o'_x, -n'_x)
    Returns the values each joint takes (see :func:`_solutions`) and the singular margin."""
    A = g.arith
    s5m, phi4 = g.cvec(A(Op.NEG, f"minus_ab_x{x}", abx), abz, zero, (f"s5_mag{x}", f"phi4{x}"),
                       on_err="covered",
                       doc="(0, 0) only at the wrist singularity, where SEL takes cur4")
    _, t5 = g.cvec(aby, s5m, zero, (None, f"theta5{x}"))
    _, t6v = g.cvec(nby, A(Op.NEG, f"minus_ob_y{x}", oby), zero, (None, f"theta6_vec{x}"),
                    on_err="covered", doc="(0, 0) only at the wrist singularity")
    margin = A(Op.SUB, f"wrist_margin{x}", s5m, k_wtol)
    Nx = A(Op.CNEG, f"sing_n{x}", H8, aby)      # H8 = n'_x
    _, phis = g.cvec(Nx, A(Op.NEG, f"minus_ob_x{x}", obx), zero, (None, f"wrist_sum{x}"))
    t6s = A(Op.CNEG, f"theta6_sing{x}", A(Op.ASUB, f"wrist_rest{x}", phis, cur4), aby)
    phi4f = A(Op.ASUB, f"phi4_flip{x}", phi4, k_pi)
    t6vf = A(Op.ASUB, f"theta6_vec_flip{x}", t6v, k_pi)
    t6sf = A(Op.ASUB, f"theta6_sing_flip{x}", t6s, k_pi)
    sel = lambda name, regular, singular: A(Op.SEL, name + x, regular, singular, margin)  # noqa: E731
    return dict(
        margin=margin,
        t4=(sel("theta4", phi4, cur4), sel("theta4_flip", phi4f, cur4)),
        t5=(t5, A(Op.ASUB, f"theta5_flip{x}", zero, t5)),
        # [shoulder flip][wrist flip]: the shoulder flip adds pi to theta6 only when singular
        t6=((sel("theta6", t6v, t6s), sel("theta6_w", t6vf, t6s)),
            (sel("theta6_s", t6v, t6sf), sel("theta6_sw", t6vf, t6sf))))


def _solutions(g: GraphBuilder, t1, k_pi, arms) -> list[tuple[str, ...]]:
    """The six joint values of every branch b = 4 shoulder + 2 elbow + wrist (``branches``).
    The two arm configurations of shoulder 1 are those of shoulder 0 with the other elbow,
    flipped: (theta1 + pi, pi - theta2, pi - theta3), wrist (theta4 + pi, theta5, theta6)
    (docs/kinematics.md), so only shoulder 0's are computed."""
    A = g.arith
    t1f = A(Op.ASUB, "theta1_flip", t1, k_pi)
    sol = [None] * N_BRANCHES
    for e, arm in enumerate(arms):
        w = arm["wrist"]
        t2f = A(Op.ASUB, f"theta2_flip{'' if e == 0 else '_e1'}", k_pi, arm["t2"])
        other = arms[1 - e]["t3"]           # pi - theta3 of this elbow = the other's theta3
        for wf in (0, 1):
            sol[branch_index(0, e, wf)] = (t1, arm["t2"], arm["t3"], w["t4"][wf], w["t5"][wf],
                                          w["t6"][0][wf])
            # the shoulder flip: its wrist is (theta4 + pi, theta5, theta6), and the flip
            # of theta4 is the other wrist branch's theta4
            sol[branch_index(1, 1 - e, wf)] = (t1f, t2f, other, w["t4"][1 - wf], w["t5"][wf],
                                              w["t6"][1][wf])
    return sol


def _choose(g: GraphBuilder, robot: Robot, solutions, cur, arms) -> None:
    """What the branch rule of :mod:`ikcordic.branches` needs from the data flow: every
    joint value's distance from the current joint (ADIST, wrapped; |q - cur| for a joint with
    limits), listed per branch in ``graph.distances``, and the per-branch masks. The rule
    itself (the largest distance per branch, the nearest feasible branch, the lowest index on
    a tie) is not operations: the co-processor's chooser applies it to the distances as the
    arithmetic core writes them (``coproc.chooser``), the models with ``branches.choose``."""
    A = g.arith
    limits = hw_limits(robot)
    dist: dict[tuple[int, str], str] = {}
    inside: dict[tuple[int, str], str] = {}
    mcur = {}

    def joint_dist(j, v):
        if (j, v) not in dist:
            if limits[j] is not None:
                diff = A(Op.SUB, f"dq_{v}", v, cur[j])
                dist[j, v] = A(Op.CNEG, f"d_{v}", diff, diff)
            elif v.startswith("theta5_flip"):
                # |wrap(-t5 - cur5)| = |wrap(t5 + cur5)|: one step earlier than via -t5
                if j not in mcur:
                    mcur[j] = A(Op.NEG, f"minus_{cur[j]}", cur[j])
                dist[j, v] = A(Op.ADIST, f"d_{v}", v.replace("_flip", ""), mcur[j])
            else:
                dist[j, v] = A(Op.ADIST, f"d_{v}", v, cur[j])
        return dist[j, v]

    def in_limits(j, v):        # < 0 iff v is outside joint j's limits
        if (j, v) not in inside:
            lo, hi = (g.const(f"q{j + 1}_{k}", val) for k, val in zip(("lo", "hi"), limits[j]))
            m_lo = A(Op.SUB, f"lo_{v}", v, lo)
            inside[j, v] = A(Op.SEL, f"in_{v}", A(Op.SUB, f"hi_{v}", hi, v), m_lo, m_lo)
        return inside[j, v]

    out_of_limits = []
    for b, q in enumerate(solutions):
        g.distances.append(tuple(joint_dist(j, v) for j, v in enumerate(q)))
        bounded = [in_limits(j, v) for j, v in enumerate(q) if limits[j] is not None]
        if bounded:
            ok = bounded[0]
            for k, m in enumerate(bounded[1:]):
                ok = A(Op.SEL, f"in_b{b}" if k == len(bounded) - 2 else f"in_b{b}_{k}",
                       m, ok, ok)
            out_of_limits.append(ok)
    g.solutions = solutions
    arm_of = [e if s == 0 else 1 - e for s, e, _ in map(branch_bits, range(N_BRANCHES))]
    g.masks["wrist_singular"] = [arms[arm_of[b]]["wrist"]["margin"] for b in range(N_BRANCHES)]
    if out_of_limits:
        g.masks["out_of_limits"] = out_of_limits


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
