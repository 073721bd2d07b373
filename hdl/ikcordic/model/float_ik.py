"""Golden closed-form inverse kinematics (float64), derived from D-H Table 1.

The derivation, and where it differs from the paper's printed equations (2)-(7), is in
docs/kinematics.md. In short, with h = pwz - l1 and psi = theta2 - theta3 (the paper's
"2-3"):

    wrist centre      pw = p - l4 a                                       (eq. 1)
    shoulder          theta1 = atan2(pwy, pwx)  [+ pi]                    (eq. 2)
    elbow             H1 = pwx^2 + pwy^2 + h^2 - (l2^2 + l3^2) = 2 l2 l3 s3
                      theta3 = atan2(H1, +-sqrt((2 l2 l3)^2 - H1^2))      (eq. 3)
    upper arm         H2 = l2 + l3 s3, H3 = l3 c3, H4 = c1 pwx + s1 pwy,
                      H5 = H2 (l1 - pwz) - H3 H4, H6 = H2 H4 + H3 (l1 - pwz)
                      theta2 = atan2(-H5, -H6)                            (eq. 4)
    wrist             v' = R03^T v = RotZ(psi) RotX(-90deg) RotZ(-theta1) v  for v = n, o, a
                      H7 = c1 nx + s1 ny,  H8 = c_psi H7 - s_psi nz  (= n'_x)
                      theta4 = atan2(sg a'_z, -sg a'_x)                   (eq. 6)
                      theta5 = atan2(sg sqrt(a'_x^2 + a'_z^2), a'_y)      (eq. 7)
                      theta6 = atan2(-sg o'_y, sg n'_y)                   (eq. 5)

with sg = +1 / -1 for the two wrist branches. All eight branches are computed at once and
the one nearest the current joints is returned. Nothing here raises for a bad pose: every
pose gets a status.

Speed (``make bench``, > 10^6 poses/s on one core): only two of the four arm configurations
are solved, the other two and all wrist flips follow by exact identities (see
``ik_branches``); sines and cosines come from the arctangents' arguments; the poses are
processed in cache-sized chunks with the branches along the first axis, and the wrist flips'
joints are only formed for the chosen branch.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ikcordic.angles import wrap_angle
from ikcordic.branches import choose, joint_distance
from ikcordic.robot import N_JOINTS, Robot

__all__ = ["Status", "FAILED", "branch_status", "branch_distances", "only_solutions", "status_names", "status_from_names", "IKResult", "Branches",
           "ik", "ik_branches", "wrap_angle", "pose_valid", "TERM_NAMES",
           "ORTHO_TOL", "REACH_TOL", "WRIST_SINGULAR_TOL", "SHOULDER_SINGULAR_TOL"]

#: Rotation accepted as orthonormal when max |R^T R - I| <= ORTHO_TOL and det R > 0.
ORTHO_TOL = 1e-6
#: Wrist centre accepted as reachable when |H1| <= 2 l2 l3 (1 + REACH_TOL); s3 is then clamped.
REACH_TOL = 1e-9
#: Wrist singular when |sin theta5| < WRIST_SINGULAR_TOL (theta5 within ~1e-6 rad of 0 or pi).
WRIST_SINGULAR_TOL = 1e-6
#: Shoulder singular when the wrist centre is within SHOULDER_SINGULAR_TOL metres of the base axis.
SHOULDER_SINGULAR_TOL = 1e-6

TERM_NAMES = ("pwx", "pwy", "pwz", "H1", "H2", "H3", "H4", "H5", "H6", "H7", "H8")


class Status(enum.IntFlag):
    """Per-pose status flags; ``OK`` is no flag at all."""
    OK = 0
    WRIST_SINGULAR = 1     # theta4 kept at its current value, theta6 takes the sum
    SHOULDER_SINGULAR = 2  # theta1 kept at its current value
    UNREACHABLE = 4        # no branch reaches the pose: no joints
    INVALID = 8            # NaN/inf, or a rotation that is not orthonormal: no joints
    ERROR = 16             # fixed/RTL only: a core reported err outside the IK's rules: no joints
    OUT_OF_LIMITS = 32     # reachable, but every branch violates the joint limits: no joints
    FK_RESIDUAL = 64       # fixed/RTL with the self-check: the joints' forward kinematics is off
                           # the pose by more than its bound: not to be used

#: The statuses that mean "no joints".
FAILED = (Status.UNREACHABLE | Status.INVALID | Status.ERROR | Status.OUT_OF_LIMITS
          | Status.FK_RESIDUAL)


_FLAG_NAMES = [(Status.ERROR, "error"), (Status.FK_RESIDUAL, "fk_residual"),
               (Status.INVALID, "invalid"),
               (Status.UNREACHABLE, "unreachable"), (Status.OUT_OF_LIMITS, "out_of_limits"),
               (Status.SHOULDER_SINGULAR, "shoulder_singular"),
               (Status.WRIST_SINGULAR, "wrist_singular")]


def status_names(flags) -> list[str]:
    """Status flags -> names such as ``ok`` or ``shoulder_singular+wrist_singular``."""
    out = []
    for f in np.asarray(flags).ravel():
        parts = [name for bit, name in _FLAG_NAMES if int(f) & bit]
        out.append("+".join(parts) if parts else "ok")
    return out


def branch_status(status, feasible, wrist_singular) -> np.ndarray:
    """(N, 8) status of every branch: the pose's failure for all of them when the pose has
    none (unreachable, invalid, error); otherwise ``out_of_limits`` for a branch outside the
    limits, else its wrist singularity and the pose's shoulder singularity."""
    status = np.asarray(status, dtype=np.int64)[:, None]
    pose_failed = status & (Status.UNREACHABLE | Status.INVALID | Status.ERROR)
    per = np.where(feasible, 0, int(Status.OUT_OF_LIMITS))
    per |= np.where(feasible & wrist_singular, int(Status.WRIST_SINGULAR), 0)
    per |= np.where(feasible, status & int(Status.SHOULDER_SINGULAR), 0)
    return np.where(pose_failed != 0, pose_failed, per)


def only_solutions(sols, bst) -> np.ndarray:
    """(N, 8, 6) joints with NaN for the branches whose status (``branch_status``) says they
    are no solution."""
    return np.where(((np.asarray(bst) & FAILED) != 0)[..., None], np.nan, sols)


def status_from_names(names) -> np.ndarray:
    lookup = {name: int(bit) for bit, name in _FLAG_NAMES}
    return np.array([0 if s == "ok" else sum(lookup[p] for p in s.split("+")) for s in names])


@dataclass
class IKResult:
    q: np.ndarray       # (N, 6); rows of NaN where there is no solution
    status: np.ndarray  # (N,) int Status flags
    branch: np.ndarray  # (N,) int, -1 where there is no solution
    terms: dict         # name -> (N,), of the returned branch (NaN where none)

    @property
    def solved(self) -> np.ndarray:
        return (self.status & FAILED) == 0


def _as_batch(robot, p, R, current):
    p = np.atleast_2d(np.asarray(p, dtype=np.float64))
    R = np.asarray(R, dtype=np.float64).reshape(-1, 3, 3)
    n = p.shape[0]
    if p.shape != (n, 3) or R.shape[0] != n:
        raise ValueError(f"need p (N, 3) and R (N, 3, 3), got {p.shape} and {R.shape}")
    if current is None:
        current = np.zeros((n, N_JOINTS))
    current = np.broadcast_to(np.asarray(current, dtype=np.float64), (n, N_JOINTS))
    return p, R, current


def _pose_arrays(p, R, current):
    """Validity per pose, and the pose as contiguous (N,) rows: position (3, N), rotation
    columns (3, 3, N) indexed [column][row], current joints (6, N). Invalid poses become the
    identity at the origin so that nothing downstream computes with NaN."""
    P = np.ascontiguousarray(p.T)
    C = np.ascontiguousarray(R.transpose(2, 1, 0))
    cur = np.ascontiguousarray(current.T)
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    with np.errstate(invalid="ignore", over="ignore"):
        # NaN/inf anywhere in R makes err NaN/inf; in p or the current joints, their sum.
        err = np.abs(dot(C[0], C[0]) - 1)
        for u, v in ((1, 1), (2, 2)):
            np.maximum(err, np.abs(dot(C[u], C[v]) - 1), out=err)
        for u, v in ((0, 1), (0, 2), (1, 2)):
            np.maximum(err, np.abs(dot(C[u], C[v])), out=err)
        det = (C[0][0] * (C[1][1] * C[2][2] - C[1][2] * C[2][1])
               - C[0][1] * (C[1][0] * C[2][2] - C[1][2] * C[2][0])
               + C[0][2] * (C[1][0] * C[2][1] - C[1][1] * C[2][0]))
        valid = ((err <= ORTHO_TOL) & (det > 0) & np.isfinite(P[0] + P[1] + P[2])
                 & np.isfinite(cur.sum(0)))
    if not valid.all():
        P = np.where(valid, P, 0.0)
        C = np.where(valid, C, np.eye(3)[:, :, None])
        cur = np.where(valid, cur, 0.0)
    return valid, P, C, cur


def pose_valid(p, R, current):
    """Finite, and R orthonormal within ORTHO_TOL with det R > 0 (per pose)."""
    return _pose_arrays(p, R, current)[0]


# Wrapping into (-pi, pi] of x + pi, pi - x and -x for x already in (-pi, pi], branch-free
# (np.where with a random mask is several times slower); only a signed zero can land on -pi.
def _plus_pi(x):
    return _minus_pi_to_pi(x - np.copysign(np.pi, x))


def _pi_minus(x):
    return _minus_pi_to_pi(np.copysign(np.pi, x) - x)


def _neg(x):
    return _minus_pi_to_pi(-x)


def _minus_pi_to_pi(y):
    y[y == -np.pi] = np.pi
    return y


def _wrap2(x):
    """Wrap to (-pi, pi] for x in (-3 pi, 3 pi] (cheaper than a modulo)."""
    return x - np.where(x > np.pi, 2 * np.pi, 0.0) + np.where(x <= -np.pi, 2 * np.pi, 0.0)


def _into_limits(q, cur, lo, hi):
    """Per value, the representative q + 2 pi k inside [lo, hi] nearest the current joint,
    and whether there is one; a joint without (finite) limits keeps its principal value."""
    if not (np.isfinite(lo) or np.isfinite(hi)):
        return q, np.ones(q.shape, bool)
    two_pi = 2 * np.pi
    eps = 1e-12
    with np.errstate(invalid="ignore"):
        kmin = np.ceil((lo - q) / two_pi - eps) if np.isfinite(lo) else -np.inf
        kmax = np.floor((hi - q) / two_pi + eps) if np.isfinite(hi) else np.inf
        k = np.clip(np.round((cur - q) / two_pi), kmin, kmax)
    return q + two_pi * k, kmin <= kmax


def _expand(v, m: int = 8):
    """(k, N) with one value per group of m // k consecutive rows -> (m, N)."""
    return np.repeat(v, m // v.shape[0], axis=0)


def _with_flip(direct, flipped):
    """Arm configurations a = 2 shoulder + elbow: (2, N) of shoulder 0 over the elbow and the
    (2, N) of their shoulder flips (which have the opposite elbow) -> (4, N) in a order."""
    return np.concatenate([direct, flipped[::-1]])


@dataclass
class Branches:
    """All eight branches of N poses. Branch index b = 4*shoulder + 2*elbow + wrist (bits:
    theta1 + pi, c3 < 0, sin theta5 < 0); the arm configuration of branch b is a = b // 2.

    Stored compactly, rows over branches and columns over poses: theta1 per shoulder (2, N),
    theta2/theta3 per arm configuration (4, N), and the wrist (theta4-6) of the sigma = +1
    branch per arm configuration, ``wrist`` (3, 4, N); the sigma = -1 branch is
    (theta4 + pi, -theta5, theta6 + pi), or with theta4 and theta6 unchanged where the wrist
    is singular. ``joints``, ``q``, ``feasible`` and ``terms`` expand this per branch.
    """
    t1: np.ndarray                 # (2, N)
    t2: np.ndarray                 # (4, N)
    t3: np.ndarray                 # (4, N)
    wrist: np.ndarray              # (3, 4, N)
    wrist_singular_a: np.ndarray   # (4, N) bool, per arm configuration
    shoulder_singular: np.ndarray  # (N,) bool
    reachable: np.ndarray          # (N,) bool
    valid: np.ndarray              # (N,) bool: finite and orthonormal
    current: np.ndarray            # (6, N), the current joints (0 for invalid poses)
    limits: np.ndarray | None      # the robot's
    #: name -> (kind, values, sign): kind "pose" (N,) common to all branches; "shoulder" (N,)
    #: of shoulder 0, times sign for shoulder 1; "arm" (2, N) of the arm configurations
    #: a = 0, 1, times sign for their shoulder flips a = 3, 2.
    term_values: dict

    @cached_property
    def _per_branch(self) -> tuple[list, np.ndarray]:
        """(joints, feasible_t), formed on first use."""
        T4, T5, T6 = self.wrist
        F4, F5, F6 = _wrist_flip(self.wrist, self.wrist_singular_a)
        joints = [self.t1, self.t2, self.t3] + [_interleave(d, f) for d, f in
                                                 ((T4, F4), (T5, F5), (T6, F6))]
        feasible = np.broadcast_to(self.reachable, (8, len(self.valid)))
        if self.limits is not None:
            for j, (lo, hi) in enumerate(self.limits):
                joints[j], ok = _into_limits(joints[j], self.current[j], lo, hi)
                feasible = feasible & _expand(ok)
        return joints, feasible

    @property
    def joints(self) -> list:
        """Six (m, N) arrays with one value per group of 8 // m branches (theta1 per
        shoulder, theta2/theta3 per arm configuration, theta4-6 per branch), moved into the
        joint limits."""
        return self._per_branch[0]

    @property
    def feasible_t(self) -> np.ndarray:
        """(8, N) bool: reachable and, with joint limits, within them."""
        return self._per_branch[1]

    @property
    def feasible(self) -> np.ndarray:
        """(N, 8) bool."""
        return self.feasible_t.T

    @property
    def wrist_singular(self) -> np.ndarray:
        """(N, 8) bool."""
        return _expand(self.wrist_singular_a).T

    @property
    def q(self) -> np.ndarray:
        """(N, 8, 6) joints, NaN where the branch is infeasible."""
        q = np.stack([_expand(v) for v in self.joints], axis=-1)      # (8, N, 6)
        return np.where(self.feasible_t[..., None], q, np.nan).transpose(1, 0, 2)

    def terms_of(self, branch: np.ndarray) -> dict:
        """The H terms of one branch per pose, (N,)."""
        n = len(branch)
        arm = branch // 2
        flipped_arm = arm >= 2
        direct = np.where(flipped_arm, 3 - arm, arm) * n + np.arange(n)
        out = {}
        for name, (kind, v, sign) in self.term_values.items():
            if kind == "shoulder":
                v = np.where(branch >= 4, sign * v, v)
            elif kind == "arm":
                v = v.ravel()[direct]
                v = np.where(flipped_arm, sign * v, v)
            out[name] = v
        return out

    @property
    def compact_terms(self) -> dict:
        """name -> (N,), (2, N) over the shoulder or (4, N) over the arm configuration."""
        expand = {"pose": lambda v, s: v, "shoulder": lambda v, s: np.stack([v, s * v]),
                  "arm": lambda v, s: _with_flip(v, s * v)}
        return {k: expand[kind](v, s) for k, (kind, v, s) in self.term_values.items()}

    @property
    def terms(self) -> dict:
        """name -> (N, 8): the H terms of every branch."""
        n = len(self.valid)
        return {k: (np.broadcast_to(v[:, None], (n, 8)) if v.ndim == 1 else _expand(v).T).copy()
                for k, v in self.compact_terms.items()}


def _interleave(even, odd):
    """Rows 0, 2, 4, ... from ``even`` and 1, 3, 5, ... from ``odd``."""
    out = np.empty((2 * even.shape[0],) + even.shape[1:])
    out[0::2], out[1::2] = even, odd
    return out


def _wrist_flip(wrist, singular):
    """The sigma = -1 wrist (theta4 + pi, -theta5, theta6 + pi) of a sigma = +1 wrist; where
    the wrist is singular theta4 (the current one) and theta6 are shared by both."""
    t4, t5, t6 = wrist
    f4, f6 = _plus_pi(t4), _plus_pi(t6)
    if singular.any():
        i = np.nonzero(singular)
        f4[i], f6[i] = t4[i], t6[i]
    return f4, _neg(t5), f6


def ik_branches(robot: Robot, p, R, current=None) -> Branches:
    """All eight closed-form branches for N poses, vectorised.

    Only the two arm configurations of shoulder 0 are solved. The other two follow exactly:
    (theta1 + pi, pi - theta2, pi - theta3) with the opposite elbow reaches the same wrist
    centre, and R03 changes by RotY(pi), v' -> (-v'_x, v'_y, -v'_z); so its wrist is
    (theta4 + pi, theta5, theta6) and H3, H4, H6, H7, H8 change sign. Sines and cosines of
    theta1 and psi come from the arctangents' arguments. The FK round trip of every branch
    (tests/model/test_kinematics.py) checks all of it.
    """
    p, R, current = _as_batch(robot, p, R, current)
    n = p.shape[0]
    valid, P, (n_, o_, a_), cur = _pose_arrays(p, R, current)
    l1, l2, l3, l4 = robot.l1, robot.l2, robot.l3, robot.l4

    pwx, pwy, pwz = P[0] - l4 * a_[0], P[1] - l4 * a_[1], P[2] - l4 * a_[2]    # eq. (1)
    r2 = pwx * pwx + pwy * pwy
    shoulder_singular = r2 < SHOULDER_SINGULAR_TOL ** 2
    t1 = np.arctan2(pwy, pwx)                 # eq. (2)
    with np.errstate(invalid="ignore", divide="ignore"):
        r = np.sqrt(r2)
        c1, s1 = pwx / r, pwy / r             # shoulder 1: (-c1, -s1)
    if shoulder_singular.any():               # keep the current theta1
        i = np.nonzero(shoulder_singular)[0]
        t1[i] = wrap_angle(cur[0, i])
        c1[i], s1[i] = np.cos(t1[i]), np.sin(t1[i])

    k = 2 * l2 * l3
    hp = l1 - pwz
    H1 = r2 + hp * hp - (l2 * l2 + l3 * l3)
    reachable = (np.abs(H1) <= k * (1 + REACH_TOL)) & valid
    H1c = np.clip(H1, -k, k)
    C3 = np.sqrt(k * k - H1c * H1c)           # 2 l2 l3 c3 of elbow 0 (elbow 1: -C3)
    t3 = np.arctan2(H1c, C3)                  # eq. (3)
    t3e = np.stack([t3, _pi_minus(t3)])       # (2, N) over the elbow
    s3, c3 = H1c / k, np.stack([C3, -C3]) / k
    H2 = l2 + l3 * s3
    H3 = l3 * c3
    H4 = c1 * pwx + s1 * pwy
    H5 = H2 * hp - H3 * H4                    # (2, N) over the elbow
    H6 = H2 * H4 + H3 * hp
    t2 = np.arctan2(-H5, -H6)                 # eq. (4)
    with np.errstate(invalid="ignore", divide="ignore"):
        rho = np.sqrt(H5 * H5 + H6 * H6)
        c2, s2 = -H6 / rho, -H5 / rho
    if not rho.all():                          # the wrist centre on the shoulder (l2 = l3)
        i = np.nonzero(rho == 0)
        c2[i], s2[i] = np.cos(t2[i]), np.sin(t2[i])
    cp, sp = c2 * c3 + s2 * s3, s2 * c3 - c2 * s3      # psi = theta2 - theta3

    def to_frame3(v):                          # R03^T v, shoulder 0, both elbows
        v1x = c1 * v[0] + s1 * v[1]
        return v1x, cp * v1x - sp * v[2], sp * v1x + cp * v[2], s1 * v[0] - c1 * v[1]

    H7, nbx, nby, _ = to_frame3(n_)
    _, obx, oby, _ = to_frame3(o_)
    _, abx, aby, abz = to_frame3(a_)
    s5m = np.sqrt(abx * abx + abz * abz)
    sing = s5m < WRIST_SINGULAR_TOL           # (2, N), the same for both sigma and the flip
    t4 = np.arctan2(abz, -abx)                 # eq. (6)
    t5 = np.arctan2(s5m, aby)                  # eq. (7)
    t6 = np.arctan2(-oby, nby)                 # eq. (5)
    # Rows a = 2, 3 are the shoulder flips of a = 1, 0.
    wrist = np.empty((3, 4, n))
    wrist[:, :2] = t4, t5, t6
    wrist[:, 2:] = _plus_pi(t4[::-1]), t5[::-1], t6[::-1]
    if sing.any():
        # Wrist singular: W = RotY(t4 +- t6) (t5 = 0 or pi); keep t4 at its current value,
        # theta6 takes the rest (+ pi on the shoulder flip).
        e, i = np.nonzero(sing)
        t4c = wrap_angle(cur[3, i])
        t6s = _wrap2(np.where(aby[e, i] >= 0, np.arctan2(-obx[e, i], nbx[e, i]) - t4c,
                              t4c - np.arctan2(-obx[e, i], -nbx[e, i])))
        wrist[0, e, i] = wrist[0, 3 - e, i] = t4c
        wrist[2, e, i], wrist[2, 3 - e, i] = t6s, _plus_pi(t6s)

    terms = dict(pwx=("pose", pwx, 1), pwy=("pose", pwy, 1), pwz=("pose", pwz, 1),
                 H1=("pose", H1, 1), H2=("pose", H2, 1), H3=("arm", H3, -1),
                 H4=("shoulder", H4, -1), H5=("arm", H5, 1), H6=("arm", H6, -1),
                 H7=("shoulder", H7, -1), H8=("arm", nbx, -1))
    return Branches(t1=np.stack([t1, _plus_pi(t1)]), t2=_with_flip(t2, _pi_minus(t2)),
                    t3=np.concatenate([t3e, t3e]), wrist=wrist,
                    wrist_singular_a=_with_flip(sing, sing), shoulder_singular=shoulder_singular,
                    reachable=reachable, valid=valid, current=cur, limits=robot.limits,
                    term_values=terms)


def _joint_distance(v, cur, lo=-np.inf, hi=np.inf):
    """The rule's joint distance (``branches.joint_distance``) of a joint with these limits."""
    return joint_distance(v, cur, bool(np.isfinite(lo) or np.isfinite(hi)))


def branch_distances(br: Branches) -> np.ndarray:
    """(8, N): max-abs joint difference of every branch from the current joints, inf where
    the branch is infeasible."""
    cur = br.current
    if br.limits is None:
        cur = wrap_angle(cur)
        # Without limits the wrist flip's distances follow from the sigma = +1 branch's:
        # |wrap(t + pi - c)| = pi - |wrap(t - c)|.
        arm = np.maximum(_expand(_joint_distance(br.t1, cur[0]), 4),
                         np.maximum(_joint_distance(br.t2, cur[1]),
                                    _joint_distance(br.t3, cur[2])))
        d4, d5, d6 = (_joint_distance(br.wrist[j], cur[3 + j]) for j in range(3))
        f4, f6 = np.pi - d4, np.pi - d6
        if br.wrist_singular_a.any():
            i = np.nonzero(br.wrist_singular_a)
            f4[i], f6[i] = d4[i], d6[i]
        f5 = _joint_distance(-br.wrist[1], cur[4])
        dist = _interleave(np.maximum(np.maximum(arm, d4), np.maximum(d5, d6)),
                           np.maximum(np.maximum(arm, f4), np.maximum(f5, f6)))
        feasible = br.reachable
    else:
        bounded = np.isfinite(br.limits).any(1)
        d = [_joint_distance(v, cur[j] if bounded[j] else wrap_angle(cur[j]), *br.limits[j])
             for j, v in enumerate(br.joints)]
        dist = _expand(np.maximum(_expand(d[0], 4), np.maximum(d[1], d[2])))
        dist = np.maximum(np.maximum(dist, d[3]), np.maximum(d[4], d[5]), out=dist)
        feasible = br.feasible_t
    return np.where(feasible, dist, np.inf)


def _joints_of(br: Branches, branch: np.ndarray) -> np.ndarray:
    """(N, 6): the joints of one branch per pose."""
    n = len(branch)
    rows = np.arange(n)
    take = lambda v, group: v.ravel()[group * n + rows]    # v (m, N): row group per pose
    if br.limits is not None:
        return np.stack([take(v, branch // (8 // v.shape[0])) for v in br.joints], axis=1)
    arm = branch // 2
    wrist = [take(br.wrist[j], arm) for j in range(3)]
    flip = (branch & 1).astype(bool)
    if flip.any():
        i = np.nonzero(flip)[0]
        for j, f in enumerate(_wrist_flip([w[i] for w in wrist],
                                          take(br.wrist_singular_a, arm)[i])):
            wrist[j][i] = f
    return np.stack([take(br.t1, branch // 4), take(br.t2, arm), take(br.t3, arm)] + wrist,
                    axis=1)


#: ik() works through the poses in chunks of this many: the arrays stay in cache.
CHUNK = 16384


def ik(robot: Robot, p, R, current=None) -> IKResult:
    """The branch nearest the current joints (max-abs joint difference), per pose, with its
    status and H terms."""
    p, R, current = _as_batch(robot, p, R, current)
    n = p.shape[0]
    if n <= CHUNK:
        return _ik_chunk(robot, p, R, current)
    parts = [_ik_chunk(robot, p[i:i + CHUNK], R[i:i + CHUNK], current[i:i + CHUNK])
             for i in range(0, n, CHUNK)]
    cat = lambda xs: np.concatenate(xs)
    return IKResult(q=cat([r.q for r in parts]), status=cat([r.status for r in parts]),
                    branch=cat([r.branch for r in parts]),
                    terms={k: cat([r.terms[k] for r in parts]) for k in parts[0].terms})


def _ik_chunk(robot: Robot, p, R, current) -> IKResult:
    br = ik_branches(robot, p, R, current)
    dist = branch_distances(br)
    best = choose(dist)                    # ties: the lowest branch index
    rows = np.arange(p.shape[0])
    solved = np.isfinite(dist[best, rows])
    q = _joints_of(br, best)
    q[~solved] = np.nan

    status = np.where(br.valid, 0, int(Status.INVALID))
    status |= np.where(br.valid & ~br.reachable, int(Status.UNREACHABLE), 0)
    status |= np.where(br.reachable & ~solved, int(Status.OUT_OF_LIMITS), 0)
    status |= np.where(solved & br.shoulder_singular, int(Status.SHOULDER_SINGULAR), 0)
    status |= np.where(solved & br.wrist_singular_a[best // 2, rows],
                       int(Status.WRIST_SINGULAR), 0)
    terms = br.terms_of(best)
    if not solved.all():
        terms = {k: np.where(solved, v, np.nan) for k, v in terms.items()}
    return IKResult(q=q, status=status, branch=np.where(solved, best, -1), terms=terms)
