"""The bit-exact model of the CORDIC core: integer NumPy arithmetic, vectorised over samples,
one method per register rank of the RTL, filling the same registers (:meth:`Cordic.model`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ikcordic.cores.cordic_functions import post_class
from ikcordic.cores.cordic_plan import CordicPlan
from ikcordic.cores.fixed import Fixed, round_shift, saturate

__all__ = ["CordicResult", "run_model", "ModelRun"]


@dataclass
class CordicResult:
    """What :meth:`ikcordic.cores.cordic.Cordic.model` returns; also indexable like a dict
    (``r["x"]``)."""
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    err: np.ndarray
    stages: dict[str, np.ndarray]
    overflow: np.ndarray   # internal wrap-around happened (a design bug for in-domain input)

    def __getitem__(self, key):
        return getattr(self, key)


def _as_width(v, width: int) -> np.ndarray:
    """Integers reinterpreted as ``width``-bit two's complement (what a register holds)."""
    return Fixed(width, 0).wrap(v)


def run_model(plan: CordicPlan, x, y, z, mode, ori) -> CordicResult:
    """:meth:`ikcordic.cores.cordic.Cordic.model` of the core of ``plan``."""
    run = ModelRun(plan, x, y, z, mode, ori)
    err, X, Y, Z = run.rank_pre()
    X, Y, Z, E = run.ranks_scaling(err, X, Y, Z)
    X, Y, Z, E = run.cordic_pipe(err, X, Y, Z, E)
    return run.post_normalize(err, X, Y, Z, E)


class ModelRun:
    """One vectorised pass of the model: the samples' mode and ori, and every stage register
    as it is filled (:meth:`put`)."""

    def __init__(self, plan: CordicPlan, x, y, z, mode, ori):
        self.p, self.cfg = plan, plan.cfg
        W = self.cfg.width
        x, y, z, hyp, vec = (np.atleast_1d(np.asarray(v, dtype=np.int64))
                             for v in np.broadcast_arrays(x, y, z, mode, ori))
        self.hyp, self.vec = hyp.astype(bool), vec.astype(bool)
        self.x, self.y, self.z = (_as_width(v, W) for v in (x, y, z))
        n = self.x.shape[0]
        self.ones = np.ones(n, dtype=np.int64)
        self.st: dict[str, np.ndarray] = {}
        self.shapes = plan.register_shapes
        self.ovf = np.zeros(n, dtype=bool)
        self.put("in", x=self.x, y=self.y, z=self.z)

    def put(self, prefix, err=None, **vals):
        """Store one rank's registers, wrapped to their widths as the hardware does."""
        st, shapes = self.st, self.shapes
        for key, v in vals.items():
            name = f"{prefix}_{key}"
            w, signed_ = shapes[name]
            wv = _as_width(v, w) if signed_ else np.asarray(v, np.int64) & ((1 << w) - 1)
            self.ovf |= wv != v
            st[name] = wv
        st[f"{prefix}_vld"] = self.ones
        if f"{prefix}_mode" in shapes:
            st[f"{prefix}_mode"] = self.hyp.astype(np.int64)
        st[f"{prefix}_ori"] = self.vec.astype(np.int64)
        if err is not None:
            st[f"{prefix}_err"] = err.astype(np.int64)
        return [st[f"{prefix}_{key}"] for key in vals]

    def rank_pre(self):
        """Pipe-Control "pre": domain check, quadrant turn and circular iteration 0."""
        p = self.p
        x, y, z, hyp, vec = self.x, self.y, self.z, self.hyp, self.vec
        cr, cv, hr, hv = ~hyp & ~vec, ~hyp & vec, hyp & ~vec, hyp & vec
        err = np.select([cr, cv, hr, hv],
                        [np.abs(z) > p.rot_zmax, (x == 0) & (y == 0),
                         np.abs(z) > p.hyp_rot_zmax, (x <= 0) | (np.abs(y) >= x)],
                        False).astype(bool)
        zi = z << p.z_shift
        circ = ~hyp
        # the four sign patterns A (qa, qb), B (~qa, qb), C (~qa, ~qb), D (qa, ~qb) of
        # (quadrant turn, iteration 0): vectoring by the signs of x and y, rotation by z
        qa = np.where(vec, x < 0, (zi > p.half_pi) | (zi < -p.half_pi))
        qb = np.where(vec, y < 0, zi >= 0)
        px = np.where(circ & qa, -x, x) + np.where(hr, 0, np.where(circ & qb, -y, y))
        py = np.where(hr, 0, np.where(circ & ~qb, -x, x)) + \
            np.where(np.where(circ, qa, vec), -y, y)
        code = qb.astype(np.int64) + 2 * qa.astype(np.int64) + 4 * hyp.astype(np.int64)
        pz = zi + np.asarray(p.pre_z_const, dtype=np.int64)[code]
        X, Y, Z = self.put("pre", err, x=px, y=py, z=pz)
        return err, X, Y, Z

    def ranks_scaling(self, err, X, Y, Z):
        """Pipe-Control "msr" (shift counts from bit lengths) and "scl" (shift): argument
        scaling of the vectoring modes."""
        p, W, G = self.p, self.cfg.width, self.cfg.guard_bits
        cv, hv = ~self.hyp & self.vec, self.hyp & self.vec
        mask = (1 << (W + 1)) - 1                                   # unsigned(W+1) as in RTL
        mag = (np.where(X < 0, ~X, X) | np.where(Y < 0, ~Y, Y)) & mask
        lx, ly, lm = (_np_bit_length(v & mask) for v in (X, Y, mag))
        neg = Y > X
        la, lb = np.where(neg, lx, ly), np.where(neg, ly, lx)
        j = np.clip((lb - la - 1) >> 1, 0, p.j_max)
        kh = np.clip(W - lb, 0, W - 1)
        kc = np.clip(W - 1 - lm, 0, W - 2)
        cvs, hvs = cv & ~err, hv & ~err
        k = np.select([hvs, cvs], [kh, kc], 0)
        a, b = np.where(neg, X, Y), np.where(neg, Y, X)            # (b, a) in hyp. vectoring
        X, Y, Z, k, m_, j, neg = self.put(
            "msr", err, x=np.where(err, 0, np.where(hvs, b, X)),
            y=np.where(err, 0, np.where(hvs, a, Y)), z=np.where(err, 0, Z), k=k,
            m=np.where(hvs, 2 * j + kh, k), j=np.where(hvs, j, 0), neg=neg.astype(np.int64))
        neg = neg.astype(bool)
        lnj = np.asarray(p.ln2, dtype=np.int64)[j]
        cls = post_class(self.hyp, self.vec)
        se = np.asarray(p.op_shift)[cls] + k + np.where(hvs, j, 0)
        p1, p2 = X << k, Y << m_
        sx = np.where(hvs, p1 + p2, p1)
        sy = np.where(hvs, np.where(neg, p2 - p1, p1 - p2), p2)
        sz = np.where(hvs, np.where(neg, Z - lnj, Z + lnj), Z)
        X, Y, Z, E = self.put("scl", err, x=sx, y=sy, z=sz, e=se)
        return X << G, Y << G, Z, E                     # the guard bits

    def cordic_pipe(self, err, X, Y, Z, E):
        """CORDIC-Pipe: one micro-rotation per rank."""
        hyp, vec = self.hyp, self.vec
        for k, s in enumerate(self.p.stages):
            active = np.where(hyp, s.hyp, s.circ) & ~err
            xs, ys = round_shift(Y, s.shift), round_shift(X, s.shift)
            pos = np.where(vec, Y < 0, Z >= 0)
            theta = np.where(hyp, s.atanh, s.atan)
            x_add = pos ^ ~hyp
            nx = np.where(x_add, X + xs, X - xs)
            ny = np.where(pos, Y + ys, Y - ys)
            nz = np.where(pos, Z - theta, Z + theta)
            X, Y, Z, E = self.put(self.p.stage_prefix(k), err, x=np.where(active, nx, X),
                                  y=np.where(active, ny, Y), z=np.where(active, nz, Z), e=E)
        return X, Y, Z, E

    def post_normalize(self, err, X, Y, Z, E) -> CordicResult:
        """Post-Normalize: ranks "op" (operands), "mul" (multiply by 1/gain) and the output
        rank."""
        p, fmt, hyp, vec = self.p, self.cfg.fmt, self.hyp, self.vec
        cls = post_class(hyp, vec)
        op_fmt = Fixed(p.mult_width, 0)
        sh = np.asarray(p.op_shift)[cls]
        satx, ovx = saturate(_shift_by(X, sh), op_fmt)
        opx = np.where(ovx, satx, _shift_by(X, E))
        opy, ovy = saturate(_shift_by(Y, sh), op_fmt)
        opy, ovy = np.where(vec, 0, opy), ovy & ~vec
        err = err | ovx | ovy
        OX, OY, OZ = self.put("op", err, x=opx, y=opy, z=Z)
        coef = np.asarray(p.const, dtype=np.int64)[cls]
        MX, MY, MZ = self.put("mul", err, x=OX * coef, y=OY * coef, z=OZ)
        t = np.asarray(p.out_shift)[cls]
        xo, fx = saturate(_shift_by(MX, t), fmt)
        yo, fy = saturate(_shift_by(MY, t), fmt)
        zo, fz = saturate(round_shift(MZ, p.z_shift), fmt)
        yo, zo = np.where(vec, 0, yo), np.where(vec, zo, 0)
        err = err | fx | (fy & ~vec) | (fz & vec)
        self.st.update(x_out=xo, y_out=yo, z_out=zo, rdy=self.ones, err=err.astype(np.int64))
        return CordicResult(x=xo, y=yo, z=zo, err=err, stages=self.st, overflow=self.ovf)


def _np_bit_length(v: np.ndarray) -> np.ndarray:
    """``int.bit_length`` of non-negative int64s, vectorised (the RTL:
    :func:`ikcordic.cores.cordic_blocks.msb`)."""
    out = np.zeros(v.shape, dtype=np.int64)
    v = v.copy()
    while np.any(v > 0):
        out += v > 0
        v >>= 1
    return out


def _shift_by(v: np.ndarray, shifts: np.ndarray) -> np.ndarray:
    """:func:`round_shift` with a per-sample shift amount (a mux of fixed shifts in RTL)."""
    out = np.empty_like(v)
    for s in np.unique(shifts):
        sel = shifts == s
        out[sel] = round_shift(v[sel], int(s))
    return out
