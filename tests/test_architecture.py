"""The package's import graph (ARCHITECTURE.md): no cycles, and the directions it forbids
never appear. Read from the sources with ast, so a new import shows up here at once."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "harness"


def module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def imports_of(path: Path) -> set[str]:
    """The harness modules a file imports (at any depth: function-level imports count)."""
    name = module_name(path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("harness"))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if not target.startswith("harness"):
                continue
            for alias in node.names:  # `from . import x` may name a module
                candidate = f"{target}.{alias.name}"
                found.add(candidate if candidate in MODULES else target)
    return {m for m in found if m in MODULES and m != name}


MODULES = {module_name(p) for p in PACKAGE.rglob("*.py")}
GRAPH = {module_name(p): imports_of(p) for p in PACKAGE.rglob("*.py")}


def test_there_are_no_import_cycles():
    state: dict[str, int] = {}

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(GRAPH[node]):
            if state.get(nxt) == 1:
                cycle = path[path.index(nxt) :] + [nxt] if nxt in path else [node, nxt]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = 2

    for module in sorted(GRAPH):
        if module not in state:
            visit(module, [module])


@pytest.mark.parametrize(
    "low, high",
    [
        ("harness.results", "harness.run"),
        ("harness.report", "harness.run"),
        ("harness.results", "harness.report"),
        ("harness.case", "harness.run"),
        ("harness.case", "harness.results"),
        ("harness.run.runner", "harness.results"),
        ("harness.results", "harness.checks"),
        ("harness.report", "harness.checks"),
    ],
)
def test_lower_layers_never_import_higher_ones(low, high):
    offenders = sorted(
        f"{m} imports {i}"
        for m, deps in GRAPH.items()
        if m.startswith(low)
        for i in deps
        if i.startswith(high)
    )
    assert not offenders, offenders


def test_the_registry_needs_the_standard_library_only():
    # The build runs `python3 -m harness.case.codegen` before the venv exists.
    for path in (
        PACKAGE / "case" / "parameters.py",
        PACKAGE / "case" / "codegen.py",
        PACKAGE / "case" / "__init__.py",
        PACKAGE / "__init__.py",
    ):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and not node.level:
                names = [node.module or ""]
            else:
                continue
            for n in names:
                assert n.split(".")[0] in {
                    "__future__",
                    "dataclasses",
                    "math",
                    "sys",
                    "pathlib",
                    "typing",
                }, f"{path.name} imports {n}"
