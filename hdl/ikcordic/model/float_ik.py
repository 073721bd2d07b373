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
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

import numpy as np

from ..robot import Robot

__all__ = ["Status", "status_names", "status_from_names", "IKResult", "Branches",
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
    UNREACHABLE = 4        # no branch reaches the pose (or all violate the limits): no joints
    INVALID = 8            # NaN/inf, or a rotation that is not orthonormal: no joints
    ERROR = 16             # fixed/RTL only: a core reported err outside the IK's rules: no joints


_FLAG_NAMES = [(Status.ERROR, "error"), (Status.INVALID, "invalid"),
               (Status.UNREACHABLE, "unreachable"),
               (Status.SHOULDER_SINGULAR, "shoulder_singular"),
               (Status.WRIST_SINGULAR, "wrist_singular")]


def status_names(flags) -> list[str]:
    """Status flags -> names such as ``ok`` or ``shoulder_singular+wrist_singular``."""
    out = []
    for f in np.asarray(flags).ravel():
        parts = [name for bit, name in _FLAG_NAMES if int(f) & bit]
        out.append("+".join(parts) if parts else "ok")
    return out


def status_from_names(names) -> np.ndarray:
    lookup = {name: int(bit) for bit, name in _FLAG_NAMES}
    return np.array([0 if s == "ok" else sum(lookup[p] for p in s.split("+")) for s in names])


def wrap_angle(x):
    """Wrap to (-pi, pi]."""
    x = np.asarray(x, dtype=np.float64)
    return np.pi - np.mod(np.pi - x, 2 * np.pi)


@dataclass
class Branches:
    """All eight branches. Branch index b = 4*shoulder + 2*elbow + wrist (bits: theta1 + pi,
    c3 < 0, sin theta5 < 0); the arm configuration of branch b is a = b // 2."""
    q: np.ndarray         # (N, 8, 6), joints wrapped into the limits (NaN where infeasible)
    feasible: np.ndarray  # (N, 8) bool
    wrist_singular: np.ndarray     # (N, 8) bool
    shoulder_singular: np.ndarray  # (N,) bool
    reachable: np.ndarray          # (N,) bool
    valid: np.ndarray              # (N,) bool: finite and orthonormal
    #: term name -> (N, 1), (N, 2) over the shoulder or (N, 4) over the arm configuration
    compact_terms: dict = None

    def terms_of(self, branch: np.ndarray) -> dict:
        """The H terms of one branch per pose, (N,)."""
        rows = np.arange(len(branch))
        out = {}
        for name, v in self.compact_terms.items():
            col = {1: 0 * branch, 2: branch // 4, 4: branch // 2}[v.shape[1]]
            out[name] = v[rows, col]
        return out

    @property
    def terms(self) -> dict:
        """name -> (N, 8): the H terms of every branch."""
        n = self.q.shape[0]
        return {k: np.repeat(v, 8 // v.shape[1], axis=1) if v.shape[1] > 1
                else np.broadcast_to(v, (n, 8)).copy() for k, v in self.compact_terms.items()}


@dataclass
class IKResult:
    q: np.ndarray       # (N, 6); rows of NaN where there is no solution
    status: np.ndarray  # (N,) int Status flags
    branch: np.ndarray  # (N,) int, -1 where there is no solution
    terms: dict         # name -> (N,), of the returned branch (NaN where none)

    @property
    def solved(self) -> np.ndarray:
        return (self.status & (Status.UNREACHABLE | Status.INVALID | Status.ERROR)) == 0


def _as_batch(robot, p, R, current):
    p = np.atleast_2d(np.asarray(p, dtype=np.float64))
    R = np.asarray(R, dtype=np.float64).reshape(-1, 3, 3)
    n = p.shape[0]
    if p.shape != (n, 3) or R.shape[0] != n:
        raise ValueError(f"need p (N, 3) and R (N, 3, 3), got {p.shape} and {R.shape}")
    if current is None:
        current = np.zeros((n, 6))
    current = np.broadcast_to(np.asarray(current, dtype=np.float64), (n, 6))
    return p, R, current


def pose_valid(p, R, current):
    """Finite, and R orthonormal within ORTHO_TOL with det R > 0 (per pose)."""
    finite = (np.isfinite(p).all(1) & np.isfinite(R).all((1, 2)) & np.isfinite(current).all(1))
    Rs = np.where(finite[:, None, None], R, np.eye(3))
    err = np.abs(np.einsum("nki,nkj->nij", Rs, Rs) - np.eye(3)).max((1, 2))
    return finite & (err <= ORTHO_TOL) & (np.linalg.det(Rs) > 0)


def _into_limits(q, cur, limits):
    """Pick, per joint, the representative q + 2 pi k inside the limits nearest the current
    joint; joints without (finite) limits keep their principal value in (-pi, pi]."""
    if limits is None:
        return q, np.ones(q.shape[:-1], bool)
    lo, hi = limits[:, 0], limits[:, 1]
    two_pi = 2 * np.pi
    eps = 1e-12
    with np.errstate(invalid="ignore"):
        kmin = np.ceil((lo - q) / two_pi - eps)
        kmax = np.floor((hi - q) / two_pi + eps)
        kn = np.round((cur - q) / two_pi)
    bounded = np.isfinite(lo) | np.isfinite(hi)
    k = np.where(bounded, np.clip(kn, np.where(np.isfinite(kmin), kmin, kn),
                                  np.where(np.isfinite(kmax), kmax, kn)), 0.0)
    ok = ~bounded | (kmin <= kmax)
    return q + two_pi * k, ok.all(-1)


def _wrap2(x):
    """Wrap to (-pi, pi] for x in (-3 pi, 3 pi] (cheaper than a modulo)."""
    return x - np.where(x > np.pi, 2 * np.pi, 0.0) + np.where(x <= -np.pi, 2 * np.pi, 0.0)


def ik_branches(robot: Robot, p, R, current=None) -> Branches:
    """All eight closed-form branches for N poses, vectorised.

    Only the four arm configurations (shoulder x elbow) are solved; each gives its two wrist
    branches, sigma = +1 directly and sigma = -1 as (theta4 + pi, -theta5, theta6 + pi).
    Arrays are (N, 1) where a value is common to all branches, (N, 2) over the shoulder,
    (N, 4) over the arm configuration a = 2*shoulder + elbow.
    """
    p, R, current = _as_batch(robot, p, R, current)
    valid = pose_valid(p, R, current)
    p = np.where(valid[:, None], p, 0.0)
    R = np.where(valid[:, None, None], R, np.eye(3))
    l1, l2, l3, l4 = robot.l1, robot.l2, robot.l3, robot.l4
    n_, o_, a_ = R[:, :, 0], R[:, :, 1], R[:, :, 2]
    arm = lambda v: np.repeat(v, 2, axis=1)          # (N, 2) over the shoulder -> (N, 4)
    elbow = np.array([[1.0, -1.0, 1.0, -1.0]])       # sign of c3 per arm configuration

    pw = p - l4 * a_                                  # eq. (1)
    pwx, pwy, pwz = (pw[:, i:i + 1] for i in range(3))
    r = np.hypot(pwx, pwy)
    shoulder_singular = r[:, 0] < SHOULDER_SINGULAR_TOL
    t1b = np.where(shoulder_singular[:, None], wrap_angle(current[:, 0:1]), np.arctan2(pwy, pwx))
    t1s = np.concatenate([t1b, _wrap2(t1b + np.pi)], axis=1)     # (N, 2)
    c1s, s1s = np.cos(t1s), np.sin(t1s)

    k = 2 * l2 * l3
    h = pwz - l1
    H1 = pwx ** 2 + pwy ** 2 + h ** 2 - (l2 ** 2 + l3 ** 2)
    reachable = (np.abs(H1[:, 0]) <= k * (1 + REACH_TOL)) & valid
    H1c = np.clip(H1, -k, k)
    C3 = elbow * np.sqrt(k * k - H1c * H1c)          # 2 l2 l3 c3 (hyperbolic vectoring in HW)
    t3 = np.arctan2(H1c, C3)                          # (N, 4)
    s3, c3 = H1c / k, C3 / k
    H2 = l2 + l3 * s3                                 # (N, 1)
    H3 = l3 * c3                                      # (N, 4)
    H4s = c1s * pwx + s1s * pwy                       # (N, 2)
    H4 = arm(H4s)
    H5 = H2 * (l1 - pwz) - H3 * H4
    H6 = H2 * H4 + H3 * (l1 - pwz)
    t2 = np.arctan2(-H5, -H6)

    psi = t2 - t3
    cp, sp = np.cos(psi), np.sin(psi)

    def to_frame3(v):  # R03^T v
        v1x = arm(c1s * v[:, 0:1] + s1s * v[:, 1:2])
        v1y = arm(-s1s * v[:, 0:1] + c1s * v[:, 1:2])
        vz = v[:, 2:3]
        return v1x, cp * v1x - sp * vz, sp * v1x + cp * vz, -v1y

    H7, nbx, nby, _ = to_frame3(n_)
    _, obx, oby, _ = to_frame3(o_)
    _, abx, aby, abz = to_frame3(a_)
    s5m = np.hypot(abx, abz)
    sing = s5m < WRIST_SINGULAR_TOL                   # (N, 4), the same for both sigma
    t4p = np.arctan2(abz, -abx)
    t5p = np.arctan2(s5m, aby)
    t6p = np.arctan2(-oby, nby)
    # Singular: W = RotY(t4 +- t6) (t5 = 0 or pi); keep t4 at its current value.
    t4c = np.broadcast_to(wrap_angle(current[:, 3:4]), t4p.shape)
    t6s = np.where(aby >= 0, np.arctan2(-obx, nbx) - t4c, t4c - np.arctan2(-obx, -nbx))
    t4 = np.stack([np.where(sing, t4c, t4p), np.where(sing, t4c, _wrap2(t4p + np.pi))], -1)
    t5 = np.stack([t5p, _wrap2(-t5p)], -1)
    t6 = np.stack([np.where(sing, t6s, t6p), np.where(sing, t6s, _wrap2(t6p + np.pi))], -1)

    n = p.shape[0]
    per_arm = [arm(t1s), t2, t3]
    q = np.empty((n, 4, 2, 6))
    for j, v in enumerate(per_arm):
        q[:, :, :, j] = v[:, :, None]
    q[:, :, :, 3], q[:, :, :, 4], q[:, :, :, 5] = t4, t5, _wrap2(t6)
    q = q.reshape(n, 8, 6)
    q, in_limits = _into_limits(q, current[:, None, :], robot.limits)
    feasible = reachable[:, None] & in_limits
    q = np.where(feasible[..., None], q, np.nan)

    compact = dict(zip(TERM_NAMES, (pwx, pwy, pwz, H1, H2, H3, H4s, H5, H6, H7, nbx)))
    return Branches(q=q, feasible=feasible, wrist_singular=np.repeat(sing, 2, axis=1),
                    shoulder_singular=shoulder_singular, reachable=reachable, valid=valid,
                    compact_terms=compact)


def branch_distance(q, current, limits=None):
    """Max-abs joint difference; 2 pi wrapped for joints without finite limits."""
    if limits is None:
        return np.abs(_wrap2(q - wrap_angle(current))).max(-1)   # both in (-pi, pi]
    unbounded = ~(np.isfinite(limits[:, 0]) | np.isfinite(limits[:, 1]))
    d = np.where(unbounded, _wrap2(q - wrap_angle(current)), q - current)
    return np.abs(d).max(-1)


def ik(robot: Robot, p, R, current=None) -> IKResult:
    """The branch nearest the current joints, per pose, with its status and H terms."""
    p, R, current = _as_batch(robot, p, R, current)
    br = ik_branches(robot, p, R, current)
    dist = branch_distance(np.nan_to_num(br.q), current[:, None, :], robot.limits)
    dist = np.where(br.feasible, dist, np.inf)
    best = np.argmin(dist, axis=1)        # ties: the lowest branch index
    solved = br.feasible.any(1)
    rows = np.arange(p.shape[0])
    q = np.where(solved[:, None], br.q[rows, best], np.nan)

    status = np.zeros(p.shape[0], dtype=np.int64)
    status |= np.where(~br.valid, int(Status.INVALID), 0)
    status |= np.where(br.valid & ~solved, int(Status.UNREACHABLE), 0)
    status |= np.where(solved & br.shoulder_singular, int(Status.SHOULDER_SINGULAR), 0)
    status |= np.where(solved & br.wrist_singular[rows, best], int(Status.WRIST_SINGULAR), 0)
    terms = {k: np.where(solved, v, np.nan) for k, v in br.terms_of(best).items()}
    return IKResult(q=q, status=status, branch=np.where(solved, best, -1), terms=terms)
