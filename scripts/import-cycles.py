#!/usr/bin/env python3
"""Fails on a file-level import cycle inside any crate of the workspace.

A module is a source file (`a/b.rs` and `a/b/mod.rs` are module `a::b`). Module A imports
module B when a `use crate::...`, `use super::...` or `use self::...` line of A, a
`use` of A's own child module (other than a re-export), or a `crate::` / `super::` path in
A's code names B, or a module inside B (unit tests, `mod tests`, left out). A cycle is a
strongly connected set of two or more modules. Cycles listed in KNOWN are reported but do
not fail the check; any other fails it.

Usage: scripts/import-cycles.py   (from anywhere; exit 1 on a new cycle)
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CRATES = {"imoabc": ROOT / "src", "imoabc-core": ROOT / "crates/core/src",
          "imoabc-geometry": ROOT / "crates/geometry/src", "pyimoabc": ROOT / "crates/pyimoabc/src"}
# Cycles tolerated for now, each as its sorted modules (none: every cycle fails the check).
KNOWN = {
}


def module_of(src: Path, f: Path) -> str:
    parts = list(f.relative_to(src).with_suffix("").parts)
    if parts[-1] in ("mod", "lib", "main"):
        parts = parts[:-1]
    return "::".join(parts)


def uses(text: str):
    """The paths a file names, each with whether it is re-exported: its `use` statements
    (which may span lines and hold braces) and every `crate::` or `super::` path in its
    code (comments and doc comments left out)."""
    code = "\n".join(line.split("//")[0] for line in text.splitlines())
    for m in re.finditer(r"^\s*(pub(?:\([^)]*\))?\s+)?use\s+([^;]+);", code, re.M):
        yield re.sub(r"\s+", "", m.group(2)), m.group(1) is not None
    for m in re.finditer(r"\b((?:crate|super)(?:::(?:super|[A-Za-z_][A-Za-z0-9_]*))+)", code):
        yield m.group(1), False


def expand(path: str):
    """`a::{b, c::{d}}` -> a::b, a::c::d."""
    m = re.match(r"^(.*?)\{(.*)\}$", path)
    if not m:
        yield path
        return
    head, body = m.group(1), m.group(2)
    depth, cur = 0, ""
    for ch in body + ",":
        if ch == "," and depth == 0:
            if cur:
                yield from expand(head + cur)
            cur = ""
            continue
        depth += ch == "{"
        depth -= ch == "}"
        cur += ch
    return


def graph(src: Path):
    files = [f for f in src.rglob("*.rs") if "tests" not in f.relative_to(src).parts]
    mods = {module_of(src, f): f for f in files}
    edges = {m: set() for m in mods}
    for m, f in mods.items():
        text = f.read_text(encoding="utf-8")
        # Only the file's own code, not its unit tests (`mod tests;` in a file of their own,
        # or a trailing `mod tests { ... }`).
        text = text.replace("#[cfg(test)]\nmod tests;", "")
        text = text.split("#[cfg(test)]\nmod tests")[0]
        for u, reexported in uses(text):
            for p in expand(u):
                segs = p.split("::")
                if segs[0] == "crate":
                    segs = segs[1:]
                elif segs[0] == "super":
                    base = m.split("::") if m else []
                    if f.name not in ("mod.rs", "lib.rs", "main.rs"):
                        base = base[:-1]
                    segs = segs[1:]
                    while segs and segs[0] == "super":
                        segs = segs[1:]
                        base = base[:-1]
                    segs = base + segs
                elif segs[0] == "self":
                    segs = (m.split("::") if m else []) + segs[1:]
                elif ("::".join([m, segs[0]]) if m else segs[0]) in mods and not reexported:
                    # A path relative to this module, into a child module (a child's items
                    # that the parent only re-exports are not a dependency of the parent).
                    segs = (m.split("::") if m else []) + segs
                else:
                    continue
                # The longest prefix that is a module.
                for k in range(len(segs), 0, -1):
                    target = "::".join(segs[:k])
                    if target in mods and target != m:
                        edges[m].add(target)
                        break
    return edges


def cycles(edges):
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges[v]:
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
                out.append(tuple(sorted(comp)))

    sys.setrecursionlimit(10000)
    for v in sorted(edges):
        if v not in index:
            visit(v)
    return out


def main() -> int:
    new = 0
    for crate, src in CRATES.items():
        for comp in cycles(graph(src)):
            known = (crate, comp) in KNOWN
            new += not known
            print(f"{'known' if known else 'NEW'} import cycle in {crate}: {' <-> '.join(comp)}")
    if new:
        print(f"scripts/import-cycles.py: {new} new import cycle(s); break them", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
