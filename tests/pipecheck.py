"""The shadow pipeline of the cores' amaranth.sim tests: which sample each depth holds, and
the check of every occupied depth's registers against the bit-exact ``model()``'s stages.
(The cocotb testbenches have the same in sim/tb_lib.py, on simulator handles.)"""


def as_signed(v, width: int, signed: bool) -> int:
    """A register's raw value as the model states it (two's complement if signed)."""
    v = int(v)
    return v - (1 << width) if signed and v >= 1 << (width - 1) else v


def advance(slots: list, *, ce: bool, sample, sclr: bool) -> list:
    """The depths' samples after one edge: ``sclr`` empties the pipeline (whatever ``ce``),
    ``ce`` shifts ``sample`` (None: a bubble) in; otherwise nothing moves."""
    if sclr:
        return [None] * len(slots)
    if ce:
        return [sample] + slots[:-1]
    return slots


def compare_depths(ctx, regs, names, shapes, stages, slots, cycle, *, valid_of,
                   describe=lambda s: f"sample {s}", compared=None) -> list[str]:
    """Problems found after this edge: every register of every occupied depth against
    ``stages`` (the model's per-register values), and each depth's valid bit
    (``valid_of(d)``: its signal, or None where there is none) against occupancy.
    ``compared`` collects the (sample, register) pairs checked."""
    problems = []
    for d, s in enumerate(slots):
        valid = valid_of(d)
        if s is None:
            if valid is not None and ctx.get(valid):
                problems.append(f"cycle {cycle}: depth {d} valid without a sample")
            continue
        if valid is not None and not ctx.get(valid):
            problems.append(f"cycle {cycle}: depth {d} holds sample {s}, valid low")
        for nm in names[d]:
            if compared is not None:
                compared.add((s, nm))
            got = as_signed(ctx.get(regs[nm]), *shapes[nm])
            exp = int(stages[nm][s])
            if got != exp:
                problems.append(f"cycle {cycle}: {describe(s)} depth {d} {nm}={got}, "
                                f"model {exp}")
    return problems
