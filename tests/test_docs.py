"""Every ```python block of README.md and docs/*.md runs, each on its own, in seconds.

A block may opt out with the line ``<!-- no-test -->`` right before its fence, for what
cannot run (an API listing with signatures in it); each run's working directory is the
repository root, so paths such as ``models/hover`` resolve as in the docs.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
OPT_OUT = "<!-- no-test -->"
_FENCE = re.compile(r"^```python[ \t]*\n(.*?)^```[ \t]*$", re.DOTALL | re.MULTILINE)


def python_blocks(text: str) -> list[tuple[int, str, bool]]:
    """``(line of the fence, code, opted out)`` of each python block of a markdown text."""
    out = []
    for match in _FENCE.finditer(text):
        before = text[: match.start()].rstrip("\n").rpartition("\n")[2]
        line = text.count("\n", 0, match.start()) + 1
        out.append((line, match.group(1), before.strip() == OPT_OUT))
    return out


def _params() -> list:
    params = []
    for path in DOCS:
        for line, code, opted_out in python_blocks(path.read_text()):
            marks = [pytest.mark.skip(reason=f"{OPT_OUT} before it")] if opted_out else []
            name = f"{path.relative_to(ROOT)}:{line}"
            params.append(pytest.param(name, code, id=name, marks=marks))
    return params


def test_blocks_are_found_and_opt_outs_stay_rare():
    text = "a\n```python\nx = 1\n```\n<!-- no-test -->\n```python\ny(\n```\n```bash\nls\n```\n"
    assert python_blocks(text) == [(2, "x = 1\n", False), (6, "y(\n", True)]
    blocks = [b for path in DOCS for b in python_blocks(path.read_text())]
    assert len(blocks) >= 5
    assert sum(opted_out for *_, opted_out in blocks) <= 2, "most blocks must run"


@pytest.mark.timeout(60)
@pytest.mark.parametrize(("name", "code"), _params())
def test_doc_block_runs(name, code, monkeypatch):
    monkeypatch.chdir(ROOT)
    exec(compile(code, name, "exec"), {"__name__": "__docs__"})


def _table_keys(path: Path, heading: str) -> set[str]:
    """The backticked names in the first column of the table under ``heading``."""
    text = path.read_text().split(heading, 1)[1]
    rows = re.findall(r"^\|([^|]*)\|", text.split("\n## ", 1)[0], re.MULTILINE)
    return {name for cell in rows for name in re.findall(r"`([a-z_]+)`", cell)}


def test_config_tables_list_every_core_key():
    """The config tables of docs/env-core.md and docs/environment.md name exactly the keys
    the core accepts (the environment's also the wrapper arguments)."""
    from quad_gym._config import WRAPPER_KEYS, config_keys

    core = _table_keys(ROOT / "docs" / "env-core.md", "## Config keys")
    assert core == set(config_keys())
    env = _table_keys(ROOT / "docs" / "environment.md", "## Arguments")
    assert env == set(config_keys()) | set(WRAPPER_KEYS)


def test_the_python_version_claimed_is_what_the_lock_needs():
    """README, pyproject and setup.sh claim the oldest Python every pinned package takes."""
    from importlib import metadata

    from packaging.specifiers import SpecifierSet

    pins = [line.split("==") for line in (ROOT / "requirements.lock").read_text().split()]
    assert all(len(pin) == 2 for pin in pins), "every line of the lock pins a version"
    needs = {}
    for name, _ in pins:
        try:
            needs[name] = SpecifierSet(metadata.metadata(name).get("Requires-Python") or "")
        except metadata.PackageNotFoundError:
            continue  # left out of this install (triton without QUAD_GYM_CUDA=1)
    assert all("3.11" in spec for spec in needs.values())
    assert any("3.10" not in spec for spec in needs.values()), "3.10 would do: claim it"
    assert 'requires-python = ">=3.11"' in (ROOT / "pyproject.toml").read_text()
    assert "Needs Python >= 3.11" in (ROOT / "README.md").read_text()
    assert "sys.version_info < (3, 11)" in (ROOT / "scripts" / "setup.sh").read_text()
