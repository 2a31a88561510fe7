"""The package's import graph keeps the direction ARCHITECTURE.md ("Layers") writes down.

Why read the source with ``ast`` instead of importing it: the rule is about what a module *may*
load, including imports inside functions (a lazy import is still a dependency) — and it must
hold without PyBullet, torch or a database driver installed. Imports under ``if
TYPE_CHECKING:`` name a type for readers and checkers and load nothing, so they are exempt
(as import-linter's ``exclude_type_checking_imports`` does).
"""

from __future__ import annotations

import ast
from collections import defaultdict
from pathlib import Path

from helpers.paths import ROOT

PACKAGE = ROOT / "service" / "multigrasp"

# layer → the layers it may import (besides itself). "core" is every module directly in
# multigrasp/ (gripper, cloud, gen, filters, encode, detect, the decoders, the shared plumbing).
ALLOWED: dict[str, set[str]] = {
    "core": set(),
    "network": {"core"},
    "testing": {"core"},
    "outcomes": {"core"},
    "sim": {"core"},
    "train": {"core", "network", "outcomes"},
    "service": {"core", "network", "outcomes"},
    "commands": {"core", "network", "outcomes", "service", "sim", "train", "testing"},
}
SUBPACKAGES = {"network", "testing", "outcomes", "sim", "train", "service", "commands"}


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def layer(module: str) -> str:
    parts = module.split(".")
    if len(parts) > 1 and parts[1] in SUBPACKAGES:
        return parts[1]
    return "commands" if parts[1:2] == ["cli"] else "core"


def _type_checking_nodes(tree: ast.Module) -> set[int]:
    skip: set[int] = set()
    for node in ast.walk(tree):
        test = getattr(node, "test", None)
        if isinstance(node, ast.If) and (
            (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING")
            or (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")
        ):
            skip.update(id(n) for stmt in node.body for n in ast.walk(stmt))
    return skip


def _targets(node: ast.AST, package: str) -> list[str]:
    """The dotted names an import statement may load (a ``from x import y`` may load ``x.y``)."""
    if isinstance(node, ast.Import):
        return [a.name for a in node.names]
    if not isinstance(node, ast.ImportFrom):
        return []
    if node.level:
        base = package.split(".")[: len(package.split(".")) - node.level + 1]
        mod = ".".join(base + ([node.module] if node.module else []))
    else:
        mod = node.module or ""
    return [mod] + [f"{mod}.{a.name}" for a in node.names]


def import_graph() -> dict[str, set[str]]:
    """module → the project modules it imports at run time (module level or in a function)."""
    modules = {
        module_name(p): p for p in PACKAGE.rglob("*.py") if "migrations" not in p.relative_to(PACKAGE).parts
    }
    graph: dict[str, set[str]] = defaultdict(set)
    for name, path in modules.items():
        tree = ast.parse(path.read_text(), str(path))
        skip = _type_checking_nodes(tree)
        package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
        for node in ast.walk(tree):
            if id(node) in skip:
                continue
            for target in _targets(node, package):
                if target != "multigrasp" and not target.startswith("multigrasp."):
                    continue
                while target not in modules and "." in target:
                    target = target.rsplit(".", 1)[0]
                if target in modules and target != name:
                    graph[name].add(target)
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan, iteratively)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph.get(root, ()))))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            v, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[v] = min(low[v], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                if len(comp) > 1:
                    found.append(sorted(comp))
    return found


def test_no_import_cycles():
    assert cycles(import_graph()) == []


def test_imports_point_down_the_layers():
    wrong = [
        f"{a} ({layer(a)}) imports {b} ({layer(b)})"
        for a, targets in sorted(import_graph().items())
        for b in sorted(targets)
        if layer(a) != layer(b) and layer(b) not in ALLOWED[layer(a)]
    ]
    assert wrong == [], "imports against ARCHITECTURE.md's layers:\n" + "\n".join(wrong)


def test_the_checks_see_what_they_must():
    """The graph finds imports inside functions and relative ones, skips type-only ones, and
    the cycle finder sees a circle (else the two tests above could pass on an empty graph)."""
    graph = import_graph()
    assert "multigrasp.network" in graph["multigrasp.service.engine"]  # imported inside Engine.load
    assert "multigrasp.atomic" in graph["multigrasp.train.dataset"]  # `from .. import atomic`
    assert "multigrasp.service.engine" not in graph["multigrasp.outcomes.service"]  # TYPE_CHECKING only
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert layer("multigrasp.detect") == "core" and layer("multigrasp.service.routes.outcomes") == "service"
