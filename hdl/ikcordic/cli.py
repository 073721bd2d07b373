"""Command-line interface (placeholder; filled in by the foundation work)."""


def main(argv=None) -> int:
    raise SystemExit("ikcordic: CLI not written yet")
