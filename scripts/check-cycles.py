#!/usr/bin/env python3
"""Fails when the modules of a Rust crate or of the Python package import each other in
a cycle of any length (issue 21). Python 3 standard library only.

    python3 scripts/check-cycles.py      # the cycles; exit 1 on one not in KNOWN_CYCLES
    python3 scripts/check-cycles.py -v   # also every edge, with the line that makes it

Rust (each src/ tree of RUST_CRATES): a module is a file (lib.rs is `crate`, foo.rs and
foo/mod.rs are `foo`, foo/bar.rs is `foo::bar`) or an inline `mod x { }` (`mod tests` in
foo.rs is `foo::tests`, as foo/tests.rs would be). Comments and literals are stripped
first. An edge A -> B is a path in A that names B: in a `use` tree or inline, starting
with `crate::`, `super::`, `self::`, a submodule's name or a name a `use` brought in
(`use crate::eigen;` ... `eigen::X`). A path resolves to the deepest module it names; an
item that module re-exports (`pub use x::Item`; `crate::Model` from lib.rs) resolves to
the module the re-export names. A module's references to its own submodules (`mod x;`,
`pub use x::Y`, `x::f()`) are structural, not edges: a module and its submodules are one
unit. A submodule's references to an ancestor or to a sibling are edges. Test modules
count. Paths inside string literals (serde `with = "..."`) are not seen.

Python (PY_PACKAGES): a module is a .py (or .pyi) file of the package; every `import` of
the package anywhere in a file is an edge, under `if TYPE_CHECKING:` and inside functions.

A cycle is a strongly connected component of more than one module (self-loops ignored).
"""

import ast
import bisect
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RUST_CRATES = ["crates/aeroshell/src", "crates/aeroshell-sweep/src",
               "crates/aeroshell-py/src", "crates/aeroshell-reference/src"]
PY_PACKAGES = ["python/aeroshell"]

# Cycles tolerated while a refactor removes them, by src tree: lists of module names
# (delete each entry when its cycle is gone). A cycle passes only when all of its modules
# lie within one entry, so any new cycle, or a known one growing, fails.
KNOWN_CYCLES = {}

# Comments (block comments unnested), raw/byte/plain strings, char literals ('a' but not 'a).
LEXEME = re.compile(r"""//[^\n]*|/\*.*?\*/|(?<!\w)b?r(\#*)".*?"\1|(?<!\w)b?"(?:\\.|[^"\\])*"
  | '(?:\\u\{[0-9a-fA-F]+\}|\\.|[^\\'\n])'""", re.S | re.X)
SCAN = re.compile(r"""(?P<mod>\bmod\s+(?P<name>\w+)\s*\{)
  | (?P<use>(?P<pub>\bpub\b(?:\s*\([^)]*\))?\s*)?\buse\s+(?P<tree>[^;]+);)
  | (?P<path>(?<![\w:])[A-Za-z_]\w*(?:\s*::\s*[A-Za-z_]\w*)+)
  | (?P<open>\{) | (?P<close>\})""", re.X)


def strip_rust(src):
    """The source without comments and literals (each becomes "" or a space); newlines kept."""
    blank = lambda m: (" " if m[0][0] == "/" else '""') + "\n" * m[0].count("\n")
    return LEXEME.sub(blank, src)


def use_paths(tree):
    """The (path, alias) pairs of a use tree: `a::{b, c::d as e, *}` gives (a,b) b, (a,c,d) e, (a) *."""
    toks = re.findall(r"::|[{},*]|\w+", tree)
    out = []

    def one(i, prefix):
        path = list(prefix)
        while i < len(toks) and toks[i] == "::":
            i += 1
        while i < len(toks):
            t = toks[i]
            if t == "{":
                i += 1
                while toks[i] != "}":
                    i = one(i, path)
                    i += toks[i] == ","
                return i + 1
            if t == "*":
                out.append((tuple(path), "*"))
                return i + 1
            path.append(t)
            i += 1
            if i < len(toks) and toks[i] == "::":
                i += 1
                continue
            alias = path[-1]
            if i < len(toks) and toks[i] == "as":
                alias, i = toks[i + 1], i + 2
            if path[-1] == "self":
                path.pop()
                alias = path[-1] if alias == "self" else alias
            out.append((tuple(path), alias))
            return i
        return i

    one(0, ())
    return out


def rust_graph(src_dir):
    """{module: {module: (file:line, text)}} of one crate's src/ tree."""
    modules = {}  # module path -> its file; an inline module's is the file it is in
    for f in sorted(src_dir.rglob("*.rs")):
        parts = list(f.relative_to(src_dir).with_suffix("").parts)
        if parts == ["main"] and (src_dir / "lib.rs").exists():
            continue  # the binary is a crate of its own, a user of the library
        modules[tuple(parts[:-1] if parts[-1] in ("mod", "lib", "main") else parts)] = f
    refs, reexports = [], {}  # refs: (from, to, file, line, text); reexports[module][name]
    for mod, f in list(modules.items()):
        text = strip_rust(f.read_text())
        lines = [i for i, c in enumerate(text) if c == "\n"]
        aliases, stack, depth = {}, [], 0  # stack: (inline module, its brace depth)

        def absolute(path, here):
            if path[0] == "crate":
                return path[1:]
            if path[0] in ("super", "self"):
                k = path[0] == "self"
                up = 0
                while k + up < len(path) and path[k + up] == "super":
                    up += 1
                return here[:len(here) - up] + path[k + up:]
            if here + path[:1] in modules:
                return here + path
            if path[0] in aliases:
                return aliases[path[0]] + path[1:]
            return None  # an external crate, a local item or an associated item

        for m in SCAN.finditer(text):
            here = mod + tuple(s for s, _ in stack)
            line = bisect.bisect(lines, m.start()) + 1
            said = " ".join(m.group(0).split())
            if m.group("mod"):
                depth += 1
                stack.append((m.group("name"), depth))
                modules.setdefault(here + (m.group("name"),), f)
            elif m.group("open"):
                depth += 1
            elif m.group("close"):
                if stack and stack[-1][1] == depth:
                    stack.pop()
                depth -= 1
            elif m.group("use"):
                for path, alias in use_paths(m.group("tree")):
                    target = path and absolute(path, here)
                    if target is None:
                        continue
                    if alias != "*":
                        aliases[alias] = target
                        if m.group("pub"):
                            reexports.setdefault(here, {})[alias] = target
                    refs.append((here, target, f, line, said))
            elif target := absolute(tuple(re.split(r"\s*::\s*", m.group("path"))), here):
                refs.append((here, target, f, line, said))

    def resolve(path, hops=0):
        mod = max((path[:k] for k in range(len(path) + 1) if path[:k] in modules), key=len)
        rest, there = path[len(mod):], reexports.get(mod, {})
        if rest and rest[0] in there and hops < 16:
            return resolve(there[rest[0]] + rest[1:], hops + 1)
        return mod

    name = lambda m: "::".join(m) or "crate"
    graph = {name(m): {} for m in modules}
    for here, target, f, line, said in refs:
        to = resolve(target)
        if to[:len(here)] != here:  # not itself, not one of its submodules
            graph[name(here)].setdefault(name(to), (f"{f.relative_to(ROOT)}:{line}", said))
    return graph


def python_graph(pkg_dir):
    """{module: {module: (file:line, text)}} of one flat package."""
    pkg = pkg_dir.name
    mods = {f.stem for f in pkg_dir.glob("*.py")} | {f.stem for f in pkg_dir.glob("*.pyi")}
    graph = {m: {} for m in mods}
    for f in sorted(pkg_dir.glob("*.py")):
        src = f.read_text()
        for node in ast.walk(ast.parse(src, str(f))):
            if isinstance(node, ast.Import):
                targets = [a.name.split(".")[1] if a.name.startswith(pkg + ".") else
                           "__init__" if a.name == pkg else None for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level == 0:
                    if base.split(".")[0] != pkg:
                        continue
                    base = base[len(pkg) + 1:]
                elif node.level > 1:
                    continue
                targets = [base.split(".")[0]] if base else [
                    a.name if a.name in mods else "__init__" for a in node.names]
            else:
                continue
            for t in targets:
                if t is not None and t != f.stem:
                    text = ast.get_source_segment(src, node) or ""
                    graph[f.stem].setdefault(t, (f"{f.relative_to(ROOT)}:{node.lineno}", text))
    return graph


def cycles(graph):
    """The strongly connected components of more than one node (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while not comp or comp[-1] != v:
                comp.append(stack.pop())
                on.discard(comp[-1])
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(out)


def main():
    verbose = "-v" in sys.argv[1:]
    graphs = [(d, rust_graph(ROOT / d)) for d in RUST_CRATES]
    graphs += [(d, python_graph(ROOT / d)) for d in PY_PACKAGES]
    new = 0
    for d, graph in graphs:
        edges = lambda mods: [(a, b, *graph[a][b]) for a in sorted(mods) for b in sorted(graph[a])
                              if b in mods]
        for a, b, where, text in edges(graph) if verbose else []:
            print(f"{d}: {a} -> {b}    {where}  {text}")
        found, known = cycles(graph), KNOWN_CYCLES.get(d, [])
        for comp in found:
            ok = any(set(comp) <= set(k) for k in known)
            new += not ok
            print(f"{d}: {'known cycle (to be removed)' if ok else 'CYCLE'}: {', '.join(comp)}")
            for a, b, where, text in edges(comp) if verbose or not ok else []:
                print(f"    {a} -> {b}    {where}  {text}")
        for k in known:
            if not any(set(c) <= set(k) for c in found):
                print(f"{d}: known cycle {', '.join(k)} is gone: remove it from KNOWN_CYCLES")
    print(f"check-cycles: {new} new cycle(s)" if new else "check-cycles: no new module cycles")
    return 1 if new else 0


if __name__ == "__main__":
    sys.exit(main())
