"""The env core's modules (``crates/quad-sim/src/env``) depend on their siblings one way, level
by level (``env/``, then ``env/task/`` and ``env/action/`` as their own levels), and each
type's inherent ``impl`` blocks live in the file that defines it or in that module's own
children.

A child reaching a sibling through its parent's re-export (``use super::InfoRows`` for
``info::InfoRows``) counts as using that sibling; a child using an item its parent defines
is not a sibling edge. Test modules (``#[cfg(test)] mod tests``, inline or a ``tests.rs`` /
``*_tests.rs`` file) are left out: they may build their fixtures from a layer above (a
task's tests build an ``EnvConfig``); a test checks that every module so named is test-only.
"""

from __future__ import annotations

import re
from pathlib import Path

from test_layout import cycles

ENV = Path(__file__).resolve().parents[1] / "crates" / "quad-sim" / "src" / "env"

_PATH = re.compile(r"\b(?:crate|super|self)(?:\s*::\s*(?:\w+|\{))+")
_MOD = re.compile(r"^\s*(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*([;{])")
_IMPL = re.compile(r"^\s*(?:unsafe\s+)?impl\b(?:\s*<[^{]*?>)?\s+([^{]+?)\s*(?:where\b[^{]*)?\{")


def _strip(text: str) -> str:
    """``text`` without comments, string literals and char literals (newlines kept)."""
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group().count("\n"), text, flags=re.S)
    text = re.sub(r'"(?:\\.|[^"\\])*"', '""', text)
    return re.sub(r"'(?:\\.|[^'\\])'", "' '", text)


def _module_path(path: Path) -> list[str]:
    """The module path of a file below ``env/`` (``["env", "task", "landing", "tests"]``
    for ``task/landing_tests.rs``, mounted with ``#[path]``)."""
    parts = ["env", *path.relative_to(ENV).with_suffix("").parts]
    if parts[-1] == "mod":
        parts.pop()
    if parts[-1].endswith("_tests"):
        parts[-1:] = [parts[-1].removesuffix("_tests"), "tests"]
    return parts


def _use_trees(tree: str) -> list[str]:
    """The flat paths of one ``use`` tree: ``a::{b, c::{d, e}}`` gives a::b, a::c::d, a::c::e."""
    tree = re.sub(r"\s+", "", tree)
    head, brace, rest = tree.partition("{")
    if not brace:
        return [re.sub(r"\bas\w+$", "", tree)]
    inner, depth, parts, cur = rest[: rest.rindex("}")], 0, [], ""
    for ch in inner:
        if ch == "," and depth == 0:
            parts.append(cur)
            cur = ""
            continue
        depth += (ch == "{") - (ch == "}")
        cur += ch
    parts.append(cur)
    return [head + p2 for p in parts if p for p2 in _use_trees(p)]


def _paths(path: Path) -> list[tuple[list[str], list[str]]]:
    """Each path in ``path``'s code that starts at ``crate``/``super``/``self``, resolved
    against the (inline) module it appears in: ``(absolute path, uses, declaring module)``."""
    base, text = _module_path(path), _strip(path.read_text())
    # One line per `use`, so that a tree rustfmt wraps over lines is read whole.
    text = re.sub(r"\buse\s+[^;]+;", lambda m: re.sub(r"\s+", " ", m.group()), text)
    out, stack, depth = [], [], 0
    for line in text.splitlines():
        m = _MOD.match(line)
        if m and m.group(2) == "{":
            stack.append((m.group(1), depth))
        module = base + [name for name, _ in stack]
        for use in re.findall(r"\buse\s+([^;]+);", line) or []:
            for flat in _use_trees(use):
                out.append((module, flat.split("::")))
        for hit in _PATH.finditer(re.sub(r"\buse\s+[^;]+;", "", line)):
            segs = [s for s in re.split(r"\s*::\s*", hit.group()) if s and s != "{"]
            out.append((module, segs))
        depth += line.count("{") - line.count("}")
        while stack and depth <= stack[-1][1]:
            stack.pop()
    resolved = []
    for module, segs in out:
        if segs[0] == "crate":
            absolute = segs[1:]
        elif segs[0] in ("super", "self"):
            absolute = list(module)
            while segs and segs[0] in ("super", "self"):
                if segs.pop(0) == "super":
                    absolute.pop()
            absolute += segs
        else:
            continue
        resolved.append((absolute, module))
    return resolved


def _files() -> list[Path]:
    return sorted(ENV.rglob("*.rs"))


def _children(level: list[str]) -> set[str]:
    """The child modules of the module ``level`` (``["env"]``, ``["env", "task"]``)."""
    d = ENV.joinpath(*level[1:])
    return {
        p.stem if p.stem != "mod" else p.parent.name
        for p in [*d.glob("*.rs"), *d.glob("*/mod.rs")]
        if p.stem != "mod" or p.parent != d
    } - {"tests", *(f"{s}_tests" for s in ("landing", "track"))}


def _reexports(level: list[str]) -> dict[str, list[str]]:
    """The items the module ``level`` imports from its own children, by name: where
    ``use super::Name`` in a child really points."""
    d = ENV.joinpath(*level[1:])
    own = d / "mod.rs" if (d / "mod.rs").exists() else d.with_suffix(".rs")
    children, found = _children(level), {}
    for use in re.findall(r"\buse\s+([^;]+);", _strip(own.read_text())):
        for flat in _use_trees(use):
            segs = flat.split("::")
            if segs[0] == "self":
                segs = segs[1:]
            if segs and segs[0] in children and len(segs) > 1:
                found[segs[-1]] = [*level, *segs]
    return found


def sibling_graph(level: list[str]) -> dict[str, set[str]]:
    """Which child of ``level`` uses which other child, each child with its whole subtree
    (test modules left out)."""
    children, reexports, depth = _children(level), _reexports(level), len(level)
    graph = {c: set() for c in children}
    for path in _files():
        for target, module in _paths(path):
            if "tests" in module or module[:depth] != level or len(module) <= depth:
                continue
            source = module[depth]
            if target[:depth] != level:
                continue
            rest = target[depth:]
            if rest and rest[0] in reexports:
                rest = reexports[rest[0]][depth:]
            if rest and rest[0] in children and rest[0] != source and source in children:
                graph[source].add(rest[0])
    return graph


LEVELS = [["env"], ["env", "task"], ["env", "action"]]

#: Cycles allowed per level: none.
KNOWN: dict[str, list[list[str]]] = {}


def test_the_reader_sees_known_edges():
    env = sibling_graph(["env"])
    assert "task" in env["slot"] and "latency" in env["slot"], env["slot"]
    assert "task" in env["config"], env["config"]
    assert "score" in sibling_graph(["env", "task"])["hover"]
    assert "allocate" in sibling_graph(["env", "action"])["ctbr"]


def test_env_modules_depend_on_their_siblings_one_way():
    for level in LEVELS:
        name = "/".join(level)
        found = cycles(sibling_graph(level))
        assert found == KNOWN.get(name, []), f"{name}: sibling cycles {found}"


def test_the_cycle_reader_finds_the_cycles_undone():
    """The edges that closed the cycles block -> group -> block, group -> info -> slot ->
    group and config -> task -> config: any one of them back makes the test above fail."""
    for a, b in [("block", "group"), ("slot", "group"), ("info", "slot"), ("task", "config")]:
        graph = sibling_graph(["env"])
        assert b not in graph[a], (a, b)
        graph[a].add(b)
        assert cycles(graph) != KNOWN.get("env", []), (a, b)


def test_the_reader_leaves_out_only_test_modules():
    """Every module named ``tests``, and every one mounted from a ``*tests.rs`` file, is
    ``#[cfg(test)]`` and named ``tests``, so nothing the build ships hides under the name."""
    found, bad = 0, []
    for path in _files():
        attrs: list[str] = []
        for line in path.read_text().splitlines():
            m = _MOD.match(line)
            mounts = any(re.search(r'#\[path\s*=\s*"[^"]*tests\.rs"\]', a) for a in attrs)
            if m and (m.group(1) == "tests" or mounts):
                found += 1
                if m.group(1) != "tests" or "#[cfg(test)]" not in attrs:
                    bad.append(f"{path.relative_to(ENV).as_posix()}: {line.strip()}")
            attrs = [*attrs, line.strip()] if line.strip().startswith("#[") else []
    assert found >= 3, "the reader sees the test modules"
    assert bad == [], f"modules named tests that the build ships: {bad}"


def _inherent_impls() -> dict[str, set[Path]]:
    """Every type with an inherent ``impl`` block, and the files that hold one."""
    found: dict[str, set[Path]] = {}
    for path in _files():
        for line in _strip(path.read_text()).splitlines():
            m = _IMPL.match(line)
            if m and not re.search(r"\bfor\b", m.group(1)):
                name = re.match(r"\w+", m.group(1).strip()).group()
                found.setdefault(name, set()).add(path)
    return found


def _defined_in(name: str) -> Path:
    pattern = re.compile(rf"^\s*(?:pub(?:\([^)]*\))?\s+)?(?:struct|enum)\s+{name}\b", re.M)
    (path,) = [p for p in _files() if pattern.search(_strip(p.read_text()))]
    return path


def test_each_type_is_implemented_where_it_is_defined():
    """A type's inherent impls sit in its own file or in its module's child files (the core's
    ``impl VecEnvCore`` in ``env/force.rs`` extends ``env/mod.rs``); not in a sibling."""
    impls = _inherent_impls()
    assert "Ctx" in impls and "VecEnvCore" in impls, "the impl reader sees the core"
    split = {}
    for name, paths in impls.items():
        home = _defined_in(name)
        own = home.parent if home.name == "mod.rs" else home.with_suffix("")
        stray = {
            p.relative_to(ENV).as_posix()
            for p in paths
            if p != home and own not in p.parents and own != p.with_suffix("")
        }
        if stray:
            split[name] = (home.relative_to(ENV).as_posix(), sorted(stray))
    assert split == {}, f"inherent impls outside their type's module: {split}"
