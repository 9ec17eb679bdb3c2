"""Compares two outputs of the same benchmark script row by row (ns or seconds, lower is
better): `python bench/compare.py BEFORE.txt AFTER.txt [MORE_BEFORE... --after MORE_AFTER...]`.
With several files per side it takes each row's best. Prints after/before per row."""

from __future__ import annotations

import re
import sys


def rows(path: str) -> dict[tuple[str, ...], float]:
    out = {}
    for line in open(path):
        m = re.match(r"(.+?)\s{2,}(\d+)\s+([\d.]+)", line)
        if m:
            out[(m.group(1).strip(), m.group(2))] = float(m.group(3))
    return out


def main() -> None:
    args = sys.argv[1:]
    if "--after" in args:
        i = args.index("--after")
        before, after = args[:i], args[i + 1:]
    else:
        before, after = args[:1], args[1:2]
    b = [rows(f) for f in before]
    a = [rows(f) for f in after]
    print(f"{'case':45s} {'d':>4s} {'before':>9s} {'after':>9s} {'after/before':>13s}")
    for k in b[0]:
        if any(k in r for r in a):
            x = min(r[k] for r in b if k in r)
            y = min(r[k] for r in a if k in r)
            print(f"{k[0]:45s} {k[1]:>4s} {x:9.3f} {y:9.3f} {y / x:12.2f}x")


if __name__ == "__main__":
    main()
