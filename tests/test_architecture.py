"""The layers of docs/architecture.md, checked on every import of the product code.

Imports inside functions count like any other: none may go upward or close a cycle, so no import
hides a cycle by being late.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from tests.support import REPO

#: Module prefix -> layer, lowest first; the longest matching prefix decides. Stages of one layer
#: (fieldsim, pipeline, models, planner) do not import each other.
LAYERS = {
    "schemas": 0,
    "foundation": 1,
    "vehicle": 2,
    "fieldsim": 3,
    "pipeline": 3,
    "models": 3,
    "planner": 3,
    "drivefeel": 4,
    "drivefeel.experiments.settings": 4,
    "drivefeel.experiments.closedloop": 5,
    "drivefeel.experiments.figures": 5,
    "drivefeel.experiments.suite": 6,
    "drivefeel.experiments.sweep": 7,
    "drivefeel.review": 8,
    "drivefeel.settings": 8,
    "drivefeel.cli": 9,
}
PACKAGES = ("schemas", "foundation", "vehicle", "fieldsim", "pipeline", "models", "planner", "drivefeel")


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(REPO).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> set[str]:
    """Every drivefeel module ``path`` imports, at module level or inside a function."""
    module = _module_name(path)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            names = [base] + [f"{base}.{alias.name}" for alias in node.names]
        else:
            continue
        found |= {name for name in names if name.split(".")[0] in PACKAGES and _is_module(name)}
    return found


def _is_module(name: str) -> bool:
    path = REPO.joinpath(*name.split("."))
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def _layer(module: str) -> int:
    best = max((p for p in LAYERS if module == p or module.startswith(p + ".")), key=len)
    return LAYERS[best]


def _graph() -> dict[str, set[str]]:
    files = [p for package in PACKAGES for p in (REPO / package).rglob("*.py")]
    return {_module_name(p): _imports(p) - {_module_name(p)} for p in files}


GRAPH = _graph()


def test_the_graph_covers_the_product_code():
    assert {m.split(".")[0] for m in GRAPH} == set(PACKAGES)
    assert len(GRAPH) > 60 and sum(len(v) for v in GRAPH.values()) > 150


def test_every_module_has_a_layer():
    assert all(any(m == p or m.startswith(p + ".") for p in LAYERS) for m in GRAPH)


@pytest.mark.parametrize("module", sorted(GRAPH))
def test_imports_go_down_or_stay_in_their_package(module):
    """A module imports lower layers, or its own package's modules of its layer, never another stage's."""
    upward = sorted(
        target
        for target in GRAPH[module]
        if _layer(target) > _layer(module) or (_layer(target) == _layer(module) and target.split(".")[0] != module.split(".")[0] and _layer(module) == 3)
    )
    assert not upward, f"{module} imports {upward} (see docs/architecture.md)"


def _package(module: str) -> str:
    """The package a module belongs to (a module's parent; a package is its own)."""
    return module if (REPO.joinpath(*module.split(".")) / "__init__.py").is_file() else module.rpartition(".")[0]


def _cycle(edges: dict[str, set[str]]) -> list[str] | None:
    """A cycle of ``edges`` as a path, or None."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        stack.append(node)
        for nxt in sorted(edges.get(node, ())):
            if state.get(nxt) == 1:
                return stack[stack.index(nxt) :] + [nxt]
            if nxt not in state and (found := visit(nxt)):
                return found
        stack.pop()
        state[node] = 2
        return None

    for node in sorted(edges):
        if node not in state and (found := visit(node)):
            return found
    return None


@pytest.mark.parametrize("level", ["top", "package"])
def test_no_package_level_cycle(level):
    """Neither the top-level packages nor their subpackages lean on each other in a circle."""
    name = (lambda m: m.split(".")[0]) if level == "top" else _package
    edges: dict[str, set[str]] = {}
    for module, targets in GRAPH.items():
        edges.setdefault(name(module), set()).update(name(t) for t in targets if name(t) != name(module) and not name(module).startswith(name(t) + "."))
    assert _cycle(edges) is None, f"package cycle: {' -> '.join(_cycle(edges))}"


def test_a_cycle_is_found_where_there_is_one():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": {"c"}}) is None


def test_nothing_imports_the_cli_tests_or_benchmarks():
    assert not [m for m, targets in GRAPH.items() if "drivefeel.cli" in targets]
    outside = [p for p in (*REPO.glob("bench/*.py"), *REPO.glob("tests/**/*.py")) if p.name != "test_architecture.py"]
    offenders = []
    for path in [*outside, *(REPO / pkg for pkg in PACKAGES)]:
        for file in [path] if path.is_file() else path.rglob("*.py"):
            tree = ast.parse(file.read_text(encoding="utf-8"))
            for node in ast.walk(tree):
                names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""] if isinstance(node, ast.ImportFrom) else []
                offenders += [f"{file.relative_to(REPO)}: {n}" for n in names if n.split(".")[0] == "tests" and (file.parts[-2] == "bench" or n.split(".")[-1].startswith("test_") or file.relative_to(REPO).parts[0] != "tests")]
    assert not offenders, offenders
