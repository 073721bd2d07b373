"""The bit-exact IK (the graph through the cores' models) against the golden model."""

import numpy as np

from ikcordic.fixed import CoreConfig, Fixed
from ikcordic.model.circle import circle_poses
from ikcordic.model.fk import fk
from ikcordic.model.float_ik import Status, ik, status_names
from ikcordic.model.graph_ik import FixedSolver, joint_codes
from kinhelp import ROBOT, random_regular_joints

SOLVER = FixedSolver(ROBOT)


def ee_error_mm(q, p):
    return 1000 * np.linalg.norm(fk(ROBOT, q)[0] - p, axis=1)


def test_fixed_ik_reaches_random_poses_within_2mm():
    rng = np.random.default_rng(8)
    q = random_regular_joints(rng, 5000)
    p, R = fk(ROBOT, q)
    res = SOLVER.solve(p, R, q + rng.uniform(-0.05, 0.05, q.shape))
    gold = ik(ROBOT, p, R, q)
    assert (res.status == Status.OK).mean() > 0.99
    ok = res.status == Status.OK
    e = ee_error_mm(res.q[ok], p[ok])
    assert e.max() < 2.0 and e.mean() < 0.4, (e.max(), e.mean())
    # Same branch as the golden model: joints within a few hundredths of a radian, except
    # theta4/theta6 close to the wrist singularity (|s5| > 0.01 here).
    d = np.abs(np.angle(np.exp(1j * (res.q[ok] - gold.q[ok]))))
    assert np.percentile(d[:, :3].max(1), 99.9) < 0.02


def test_fixed_ik_on_the_paper_circle_beats_1mm():
    p, R, q0 = circle_poses(ROBOT)
    here, qs = q0[None], []
    for i in range(len(p)):
        r = SOLVER.solve(p[i:i + 1], R[i:i + 1], here)
        assert r.status[0] == Status.OK, i
        qs.append(r.q[0])
        here = r.q
    e = ee_error_mm(np.array(qs), p)
    assert e.max() < 1.0, e.max()       # the target; the paper reports < 3 mm


def test_fixed_statuses():
    q = np.array([[0.3, -1.0, 0.6, 0.4, 0.0, -0.2],      # wrist singular
                  [0.3, -1.0, 0.6, 0.4, 0.7, -0.2],      # made unreachable
                  [0.3, -1.0, 0.6, 0.4, 0.7, -0.2],      # not orthonormal
                  [0.3, -1.0, 0.6, 0.4, 0.7, -0.2]])     # does not fit Q3.12
    p, R = fk(ROBOT, q)
    p[1] *= 2.0
    R[2] *= 1.01
    p[3, 0] = 9.0
    cur = q.copy()
    cur[0, 3] = 1.0
    res = SOLVER.solve(p, R, cur)
    assert status_names(res.status) == ["wrist_singular", "unreachable", "invalid", "invalid"]
    assert res.q[0, 3] == joint_codes(1.0, CoreConfig().fmt) / 4096
    assert np.isnan(res.q[1:]).all()


def test_joint_codes_wrap_only_outside_the_cordic_domain():
    fmt = Fixed(16, 12)
    P = int(fmt.to_code(np.pi))
    c = joint_codes(np.array([0.0, np.pi, -np.pi, P / 4096, -P / 4096, 3.5, -3.5, 10.0]), fmt)
    assert c[:5].tolist() == [0, P, -P, P, -P]                 # in [-pi, pi]: unchanged
    assert ((c[5:] > -P) & (c[5:] <= P)).all()
    assert c[5] == int(fmt.to_code(3.5)) - 2 * P


def test_18_bit_configuration_is_more_precise():
    cfg = CoreConfig(Fixed(18, 14), 20, 5)
    solver = FixedSolver(ROBOT, cfg)
    rng = np.random.default_rng(9)
    q = random_regular_joints(rng, 2000)
    p, R = fk(ROBOT, q)
    r16, r18 = SOLVER.solve(p, R, q), solver.solve(p, R, q)
    ok = (r16.status == 0) & (r18.status == 0)
    assert ee_error_mm(r18.q[ok], p[ok]).mean() < ee_error_mm(r16.q[ok], p[ok]).mean() / 2
