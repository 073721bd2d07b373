"""The order of the combinational statements and how they are broken into lines: data-flow
order within a pipeline rank or block, the blocks in pipeline order, one comment heading each."""

import heapq

from ikcordic.cores.units import KINDS
from ikcordic.emit.vhdl.naming import is_anonymous, natural

_CORES = {k.name for k in KINDS}     # the cores' instance names inside a design


def rank_of(name: str) -> str:
    """The rank or block a signal's name says it belongs to: ``s03`` of ``s03_xs``,
    ``cordic s03`` of ``cordic_s03_x`` (a core inside the top)."""
    parts = name.split("_")
    if len(parts) > 2 and parts[0] in _CORES:
        return f"{parts[0]} {parts[1]}"
    return parts[0]


def wrap_line(stmt: str, limit: int = 100) -> str:
    """Break long lines after their ``&`` operators; VHDL does not care, readers do."""
    out = []
    for text in stmt.split("\n"):
        line = ""
        for part in text.split(" & "):
            if line and len(line) + len(part) + 3 > limit:
                out.append(line + " &")
                line = "        " + part
            else:
                line = part if not line else line + " & " + part
        out.append(line)
    return "\n".join(out)


def comb_in_order(comb: list, deps: dict, ff_deps: dict, ffs: set) -> list[str]:
    """The combinational statements ``comb`` (``(signal, text)``) in data-flow order (a
    statement after those it reads), grouped by the pipeline rank or block they belong to,
    each group under a comment naming it: a named signal's rank is its name's prefix (``s03``
    of ``s03_xs``, ``cordic s03`` inside the top), an anonymous one's that of the first
    statement or register that reads it. ``deps``/``ff_deps``: the signals each statement /
    register reads; ``ffs``: the signals read like registers (from another rank)."""
    text = dict(comb)
    order = _dataflow_order(set(text), deps)
    label = _labels(order, deps, ff_deps, ffs)
    out = []
    for lab in _groups_in_order(order, label, deps, ffs):
        out += ["", f"  -- ==== {lab or 'other logic'} ===="]
        out += [text[n] for n in order if label[n] == lab]
    return out


def _dataflow_order(comb: set, deps: dict) -> list[str]:
    """Each statement after those it reads; among the free ones, in natural name order."""
    order, placed = [], set()
    pending = {n: {d for d in deps[n] if d in comb and d != n} for n in comb}
    users = {}
    for n, ds in pending.items():
        for d in ds:
            users.setdefault(d, []).append(n)
    heap = [(natural(n), n) for n, d in pending.items() if not d]
    heapq.heapify(heap)
    while heap:
        _, n = heapq.heappop(heap)
        if n in placed:
            continue
        placed.add(n)
        order.append(n)
        for u in users.get(n, ()):
            pending[u].discard(n)
            if not pending[u] and u not in placed:
                heapq.heappush(heap, (natural(u), u))
    return order + sorted(comb - placed, key=natural)   # (a loop cannot occur in a netlist)


def _labels(order: list, deps: dict, ff_deps: dict, ffs: set) -> dict:
    """Statement -> its rank label: named signals by prefix, anonymous ones from their first
    reader."""
    readers = {}
    for n, ds in (*deps.items(), *ff_deps.items()):
        for d in ds:
            readers.setdefault(d, []).append(n)
    label = {}
    for n in reversed(order):
        if not is_anonymous(n):
            label[n] = rank_of(n)
        else:
            rs = sorted(readers.get(n, ()), key=natural)
            named = [r for r in rs if r in ffs or not is_anonymous(r)]
            label[n] = (rank_of(named[0]) if named
                        else label.get(rs[0], "") if rs else "")
    return label


def _groups_in_order(order: list, label: dict, deps: dict, ffs: set) -> list[str]:
    """The labels in pipeline order: a group after the groups whose registers it reads (by
    first statement where that leaves a choice or a cycle)."""
    first = {}
    for i, n in enumerate(order):
        first.setdefault(label[n], i)
    after = {lab: set() for lab in first}
    for n in order:
        for d in deps[n]:
            src = rank_of(d) if d in ffs else label.get(d)
            if src in after and src != label[n]:
                after[label[n]].add(src)
    groups = []
    while after:
        free = [g for g, a in after.items() if not a] or [min(after, key=first.get)]
        g = min(free, key=first.get)
        groups.append(g)
        del after[g]
        for a in after.values():
            a.discard(g)
    return groups
