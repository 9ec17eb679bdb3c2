#!/usr/bin/env python3
"""The module dependency listing of the Rust core: which file uses which, from `crate::`
paths outside the test modules. Exits 1 if any files depend on each other in a circle, or
if a folder (layer) reaches a folder above it.

    python3 scripts/deps.py            # the listing, then "no circles"
    python3 scripts/deps.py --layers   # folder-level edges only
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

SRC = Path(__file__).resolve().parent.parent / "crates" / "ldsample" / "src"


def module_files() -> dict[tuple[str, ...], Path]:
    """Module path (("seq", "sobol")) -> file."""
    out = {}
    for f in SRC.rglob("*.rs"):
        rel = f.relative_to(SRC).with_suffix("")
        parts = tuple(rel.parts)
        if parts[-1] == "mod":
            parts = parts[:-1]
        if parts == ("lib",):
            parts = ()
        out[parts] = f
    return out


def code_without_tests(text: str) -> str:
    """The file without its `#[cfg(test)]` items (a module or function, by brace matching)."""
    out, pos = [], 0
    while True:
        i = text.find("#[cfg(test)]", pos)
        if i < 0:
            out.append(text[pos:])
            return "".join(out)
        out.append(text[pos:i])
        j = text.find("{", i)
        semi = text.find(";", i)
        if j < 0 or (0 <= semi < j):
            pos = semi + 1
            continue
        depth, k = 0, j
        while k < len(text):
            depth += {"{": 1, "}": -1}.get(text[k], 0)
            k += 1
            if depth == 0:
                break
        pos = k


def uses(text: str) -> set[tuple[str, ...]]:
    """Every crate path a file names: `crate::a::b::C`, also inside `use crate::a::{b, c::D}`."""
    found = set()
    for m in re.finditer(r"crate::((?:[A-Za-z_][A-Za-z0-9_]*::)*)(\{[^;]*\}|[A-Za-z_][A-Za-z0-9_]*)", text):
        prefix = tuple(p for p in m.group(1).split("::") if p)
        tail = m.group(2)
        if tail.startswith("{"):
            for item in re.split(r"[,\s]+", tail.strip("{}")):
                if item:
                    found.add(prefix + tuple(x for x in item.split("::") if x and x != "self"))
        else:
            found.add(prefix + (tail,))
    return found


def resolve(path: tuple[str, ...], files: dict[tuple[str, ...], Path]) -> tuple[str, ...] | None:
    """The deepest module a path names (a path ends in an item or a module)."""
    for k in range(len(path), 0, -1):
        if path[:k] in files:
            return path[:k]
    return None


def graph() -> dict[tuple[str, ...], set[tuple[str, ...]]]:
    files = module_files()
    g: dict[tuple[str, ...], set[tuple[str, ...]]] = {m: set() for m in files}
    for mod, f in files.items():
        if mod == ():
            continue
        for p in uses(code_without_tests(f.read_text())):
            t = resolve(p, files)
            if t is not None and t != mod and t != ():
                g[mod].add(t)
    return g


def circles(g: dict) -> list[list]:
    """Strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in g[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(comp)

    sys.setrecursionlimit(10000)
    for v in g:
        if v not in index:
            visit(v)
    return out


def layers(g: dict) -> dict[str, set[str]]:
    lg: dict[str, set[str]] = {}
    for a, bs in g.items():
        if not a:
            continue
        for b in bs:
            if b and b[0] != a[0]:
                lg.setdefault(a[0], set()).add(b[0])
    return lg


def main() -> int:
    g = graph()
    name = lambda m: "::".join(m) or "lib"
    if "--layers" in sys.argv:
        for a, bs in sorted(layers(g).items()):
            print(f"{a} -> {', '.join(sorted(bs))}")
    else:
        for m in sorted(g):
            if m:
                print(f"{name(m)} -> {', '.join(sorted(name(t) for t in g[m])) or '-'}")
    bad = circles(g)
    lbad = circles({k: v for k, v in layers(g).items()} | {b: set() for bs in layers(g).values() for b in bs if b not in layers(g)})
    for c in bad:
        print("circle between modules:", " <-> ".join(name(m) for m in c), file=sys.stderr)
    for c in lbad:
        print("circle between layers:", " <-> ".join(c), file=sys.stderr)
    if bad or lbad:
        return 1
    print("no circles")
    return 0


if __name__ == "__main__":
    sys.exit(main())
