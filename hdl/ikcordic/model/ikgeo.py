"""IK-Geo (Elias & Wen, PyPI ``ik-geo``) as a second independent judge of the golden model.

IK-Geo solves the IK of a 6R arm by subproblem decomposition from its product-of-exponentials
(POE) form: joint axes ``h`` (6, 3) and offsets ``p`` (7, 3), both in the base frame at
q = 0, with the tool frame's rotation R_6T = I. :func:`poe` derives that form from the
robot's D-H table through :func:`ikcordic.model.fk.link_transforms` at q = 0 (the D-H table
has no joint offsets, so IK-Geo's q is our theta); nothing here uses the closed-form IK.

The paper's arm has a spherical wrist (axes 4, 5, 6 meet in the wrist centre), intersecting
axes 1 and 2 and parallel axes 2 and 3, so two of IK-Geo's decompositions apply
(:data:`KINDS`); both are used as judges. IK-Geo's general ``spherical`` decomposition (no
assumption on axes 1-3) returns no solution at all on this arm (its subproblem 5 degenerates
when axes 1 and 2 intersect): it is not used.

Two conventions of the ``ik_geo`` 1.0.3 Python binding, found by checking its FK against
ours (:func:`fk_error`): ``get_ik`` reads the rotation's nested list as *columns*
(``rotation[(i, j)] = rot_matrix[j][i]`` in its Rust source), and ``forward_kinematics``
returns the rotation as a list of columns; so R is passed and read back transposed.

``python -m ikcordic.model.ikgeo [--poses N] [--seed S]`` prints the comparison of
:func:`compare` for every robot of ``hdl/ikcordic/robots/``. The test is
``tests/model/test_ikgeo.py``; ``make bench`` times IK-Geo beside the float model.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from importlib import resources

import numpy as np

from ikcordic.angles import wrap_angle
from ikcordic.model.fk import fk, link_transforms
from ikcordic.model.float_ik import ik_branches
from ikcordic.robot import Robot

__all__ = ["KINDS", "IKGeoError", "poe", "tool_rotation", "solver", "solve", "fk_error",
           "regular_mask", "compare", "repo_robots", "main"]

#: IK-Geo decompositions that fit the arm (spherical wrist; h1, h2 intersect; h2 || h3).
KINDS = ("spherical_two_parallel", "spherical_two_intersecting")
#: Geometry tolerance of the structure checks of :func:`poe` (metres, unit vectors).
GEOM_TOL = 1e-12


class IKGeoError(ValueError):
    """IK-Geo is missing, or the robot does not have the structure its solvers assume."""


def _ik_geo():
    try:
        import ik_geo
    except ImportError as exc:
        raise IKGeoError(f"the ik-geo package is missing ({exc}): it is a test dependency, "
                         "install it with .venv/bin/python -m pip install -e '.[test]'") from None
    return ik_geo


def _frames(robot: Robot) -> list[np.ndarray]:
    """Base-to-frame-i transforms (4, 4) at q = 0, i = 1..6."""
    out, T = [], np.eye(4)
    for Ti in link_transforms(robot, np.zeros((1, 6))):
        T = T @ Ti[0]
        out.append(T)
    return out


def _off_axis(point, origin, axis) -> float:
    """Distance of ``point`` from the line through ``origin`` along the unit ``axis``."""
    return float(np.linalg.norm(np.cross(point - origin, axis)))


def poe(robot: Robot) -> tuple[np.ndarray, np.ndarray]:
    """IK-Geo's (h (6, 3), p (7, 3)) of the robot, from its D-H frames at q = 0.

    h_i is frame i's z axis. The offsets run from point to point along the chain: frame 1's
    origin, frame 2's, frame 3's, the wrist centre (frame 5's origin, where axes 4, 5 and 6
    meet) for joints 4, 5 and 6 (so p_45 = p_56 = 0, as IK-Geo's spherical solvers want),
    then the tool point (frame 6's origin). Raises :class:`IKGeoError` if the wrist is not
    spherical or axes 1, 2 do not intersect or 2, 3 are not parallel."""
    F = _frames(robot)
    h = np.array([T[:3, 2] for T in F])
    o = np.array([T[:3, 3] for T in F])
    wc = o[4]
    for j in (3, 5):
        if _off_axis(wc, o[j], h[j]) > GEOM_TOL:
            raise IKGeoError(f"robot {robot.name}: axis {j + 1} misses the wrist centre by "
                             f"{_off_axis(wc, o[j], h[j]):.3g} m: not a spherical wrist")
    if _off_axis(o[0], o[1], h[1]) > GEOM_TOL or _off_axis(o[1], o[0], h[0]) > GEOM_TOL:
        raise IKGeoError(f"robot {robot.name}: axes 1 and 2 do not intersect")
    if np.linalg.norm(np.cross(h[1], h[2])) > GEOM_TOL:
        raise IKGeoError(f"robot {robot.name}: axes 2 and 3 are not parallel")
    points = [o[0], o[1], o[2], wc, wc, wc, o[5]]
    p = np.diff(np.vstack([np.zeros(3), points]), axis=0)
    return h, p


def tool_rotation(robot: Robot) -> np.ndarray:
    """Our tool frame's rotation at q = 0 (IK-Geo's R is ours times its transpose)."""
    return _frames(robot)[-1][:3, :3]


def solver(robot: Robot, kind: str = KINDS[0]):
    """An ``ik_geo.Robot`` of the arm with decomposition ``kind`` (one of :data:`KINDS`)."""
    if kind not in KINDS:
        raise IKGeoError(f"IK-Geo decomposition {kind!r}: use one of {', '.join(KINDS)}")
    h, p = poe(robot)
    return getattr(_ik_geo().Robot, kind)(h.tolist(), p.tolist())


def solve(g, robot: Robot, p, R) -> tuple[list[np.ndarray], np.ndarray]:
    """IK-Geo's solutions of N poses: per pose the (k, 6) array of its exact solutions (joint
    angles as IK-Geo returns them), and (N,) the number of least-squares ones it also gave."""
    R0t = tool_rotation(robot).T
    exact, n_ls = [], np.zeros(len(p), dtype=int)
    for i in range(len(p)):
        sols = g.get_ik((R[i] @ R0t).T, p[i])      # the binding reads columns
        exact.append(np.array([q for q, ls in sols if not ls], dtype=np.float64).reshape(-1, 6))
        n_ls[i] = sum(1 for _, ls in sols if ls)
    return exact, n_ls


def fk_error(g, robot: Robot, q) -> float:
    """Max |IK-Geo FK - our FK| (position in m, rotation entries) over joint vectors q."""
    q = np.atleast_2d(q)
    P, R = fk(robot, q)
    R0t = tool_rotation(robot).T
    err = 0.0
    for i in range(len(q)):
        Rg, tg = g.forward_kinematics(q[i].tolist())
        err = max(err, float(np.abs(np.array(Rg).T - R[i] @ R0t).max()),
                  float(np.abs(np.array(tg) - P[i]).max()))
    return err


#: Singular bands (the same as the tests' random regular joints): |sin theta5|, |cos theta3|
#: and the wrist centre's distance from the base axis (m) below these are singular.
SIN5_MIN, COS3_MIN, AXIS_MIN = 0.01, 0.1, 0.01


def regular_mask(robot: Robot, q) -> np.ndarray:
    """(N,) bool: the joints are outside the singular bands (wrist, elbow, shoulder)."""
    p, R = fk(robot, q)
    pw = p - robot.l4 * R[:, :, 2]
    return ((np.abs(np.sin(q[:, 4])) > SIN5_MIN) & (np.abs(np.cos(q[:, 2])) > COS3_MIN)
            & (np.hypot(pw[:, 0], pw[:, 1]) > AXIS_MIN))


def compare(robot: Robot, n: int = 300, seed: int = 1, kind: str = KINDS[0],
            tol: float = 1e-9) -> dict:
    """IK-Geo against the golden model's eight branches on ``n`` reachable poses (FK of
    uniform random joints in [-pi, pi]^6), of which the singular ones are counted apart.

    On the regular poses: every exact IK-Geo solution must be within ``tol`` (max over the
    joints of the 2 pi-wrapped difference) of one of our branches, and each of our eight of
    one of IK-Geo's. Joint limits are ignored (IK-Geo knows none). On the singular poses
    only the FK round trip of each IK-Geo solution and the counts are reported.

    Returns the figures: poses, regular, singular, ik_geo_solutions (on regular poses),
    least_squares, unmatched_ik_geo, unmatched_ours, worst (rad), fk_error, and for the
    singular poses their solution count, worst FK round trip and worst match (reported, not
    judged: near a singularity both solvers lose digits)."""
    robot = dataclasses.replace(robot, limits=None)
    g = solver(robot, kind)
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    p, R = fk(robot, q)
    regular = regular_mask(robot, q)
    ours = ik_branches(robot, p, R, q).q                 # (N, 8, 6)
    exact, n_ls = solve(g, robot, p, R)
    worst, unmatched_geo, unmatched_ours, n_geo = 0.0, 0, 0, 0
    sing_solutions, sing_fk, sing_match = 0, 0.0, 0.0
    bad = []
    for i in range(n):
        sols = exact[i]
        if not regular[i]:
            sing_solutions += len(sols)
            if len(sols):
                sing_fk = max(sing_fk, _pose_err(robot, sols, p[i], R[i]))
                d = np.abs(wrap_angle(sols[:, None, :] - ours[i][None, :, :])).max(2)
                sing_match = max(sing_match, float(d.min(1).max()), float(d.min(0).max()))
            continue
        n_geo += len(sols)
        if not len(sols):
            unmatched_ours += 8
            bad.append(i)
            continue
        d = np.abs(wrap_angle(sols[:, None, :] - ours[i][None, :, :])).max(2)  # (k, 8)
        geo_best, our_best = d.min(1), d.min(0)
        worst = max(worst, float(geo_best.max()), float(our_best.max()))
        miss = int((geo_best > tol).sum()) + int((our_best > tol).sum())
        unmatched_geo += int((geo_best > tol).sum())
        unmatched_ours += int((our_best > tol).sum())
        if miss:
            bad.append(i)
    return {"robot": robot.name, "kind": kind, "poses": n, "seed": seed, "tol": tol,
            "regular": int(regular.sum()), "singular": int((~regular).sum()),
            "ik_geo_solutions": n_geo, "least_squares": int(n_ls[regular].sum()),
            "unmatched_ik_geo": unmatched_geo, "unmatched_ours": unmatched_ours,
            "worst_rad": worst, "failing_poses": bad[:10],
            "fk_error": fk_error(g, robot, q[:50]),
            "singular_solutions": sing_solutions, "singular_least_squares": int(n_ls[~regular].sum()),
            "singular_worst_fk": sing_fk, "singular_worst_match_rad": sing_match}


def _pose_err(robot: Robot, q, p, R) -> float:
    p2, R2 = fk(robot, q)
    return float(max(np.abs(p2 - p).max(), np.abs(R2 - R).max()))


def repo_robots() -> list[Robot]:
    """Every robot shipped in ``hdl/ikcordic/robots/*.toml``."""
    files = sorted(f for f in resources.files("ikcordic").joinpath("robots").iterdir()
                   if f.name.endswith(".toml"))
    return [Robot.from_toml(f.read_text(), source=f.name) for f in files]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.model.ikgeo",
                                 description="IK-Geo against the golden model's eight branches")
    ap.add_argument("--poses", type=int, default=300, help="random poses per robot (default 300)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    if args.poses < 1:
        print("ikgeo: error: --poses must be at least 1", file=sys.stderr)
        return 2
    try:
        for robot in repo_robots():
            for kind in KINDS:
                r = compare(robot, args.poses, args.seed, kind)
                print(f"{r['robot']} {r['kind']}: {r['poses']} poses, {r['regular']} regular, "
                      f"{r['singular']} singular; {r['ik_geo_solutions']} IK-Geo solutions on "
                      f"the regular ones ({r['least_squares']} least-squares), unmatched "
                      f"IK-Geo {r['unmatched_ik_geo']}, ours {r['unmatched_ours']}, worst "
                      f"{r['worst_rad']:.2e} rad; FK {r['fk_error']:.1e}; singular poses: "
                      f"{r['singular_solutions']} solutions, FK round trip "
                      f"{r['singular_worst_fk']:.1e}, match {r['singular_worst_match_rad']:.1e} rad")
    except IKGeoError as exc:
        print(f"ikgeo: error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
