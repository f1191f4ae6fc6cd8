"""The layout of the ``rotkit`` Python package (issue 17, item 4).

Read from the sources' syntax trees, not by importing: the import graph of the
package's modules (module-level imports only) has no cycle, and no function or
method imports a rotkit module (such an import is a cycle broken by hand, and it
costs a dictionary lookup and a call on every call). Imports of third-party
packages inside functions (scipy, matplotlib, which stay optional) are allowed.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "python" / "rotkit"


def _modules() -> dict[str, Path]:
    """Dotted name (``rotkit.x``, ``rotkit.cli.y``; a package is its ``__init__``) to file."""
    out = {}
    for path in sorted(PKG.rglob("*.py")):
        parts = ("rotkit",) + path.relative_to(PKG).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()
# compiled modules (the extension, known by its stub): leaves of the graph
COMPILED = {"rotkit." + p.stem for p in PKG.glob("*.pyi")}


def _is_package(name: str) -> bool:
    return name in MODULES and MODULES[name].name == "__init__.py"


def _targets(node: ast.Import | ast.ImportFrom, module: str) -> list[str]:
    """The rotkit modules an import statement in ``module`` loads: the module named
    (for ``from p import a``, ``p.a`` when that is a module, else ``p``) and the
    packages on the way there, except ``module``'s own package and its parents (those
    are being imported already when ``module`` runs)."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    else:
        if node.level:
            base = module.split(".") if _is_package(module) else module.split(".")[:-1]
            base = base[: len(base) - (node.level - 1)]
            stem = ".".join(base + ([node.module] if node.module else []))
        else:
            stem = node.module or ""
        names = [f"{stem}.{a.name}" if f"{stem}.{a.name}" in MODULES.keys() | COMPILED else stem for a in node.names]
    parts = module.split(".")
    ancestors = {".".join(parts[:i]) for i in range(1, len(parts))}
    found = []
    for name in names:
        if name in MODULES and name != module:
            found.append(name)
        bits = name.split(".")
        for i in range(1, len(bits)):
            prefix = ".".join(bits[:i])
            if prefix in MODULES and prefix not in ancestors and prefix != module:
                found.append(prefix)
    return sorted(set(found))


def _import_time(node: ast.AST):
    """The import statements run when the module is imported: all but those in the
    bodies of functions (those under ``if``/``try`` and in class bodies count)."""
    for child in ast.iter_child_nodes(node):
        if isinstance(child, (ast.Import, ast.ImportFrom)):
            yield child
        elif not isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            yield from _import_time(child)


def _graph(everywhere: bool = False) -> dict[str, set[str]]:
    """Module to the rotkit modules it imports when imported (``everywhere``: also
    the imports inside its functions)."""
    graph = {}
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        nodes = (n for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))) if everywhere else _import_time(tree)
        graph[name] = {t for node in nodes for t in _targets(node, name)}
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` (a list of modules, the first repeated last), or None."""
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(graph.get(u, ())):
            if state.get(v) == 1:
                return stack[stack.index(v):] + [v]
            if v not in state:
                found = visit(v)
                if found:
                    return found
        stack.pop()
        state[u] = 2
        return None

    for u in sorted(graph):
        if u not in state:
            found = visit(u)
            if found:
                return found
    return None


def test_cycle_finder_finds_cycles():
    # the check itself can fail
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None
    assert _cycle({"a": {"a"}}) == ["a", "a"]


def test_relative_imports_resolve():
    def targets(src, module):
        return _targets(ast.parse(src).body[0], module)

    assert targets("from .rotation import Rotation", "rotkit._align") == ["rotkit.rotation"]
    assert targets("from . import rotation, exceptions", "rotkit._align") == ["rotkit.exceptions", "rotkit.rotation"]
    assert targets("from .. import Rotation", "rotkit.cli.convert") == ["rotkit"]
    assert targets("import rotkit.rotation", "rotkit.cli.convert") == ["rotkit.rotation"]
    assert targets("from ..rotation import Rotation", "rotkit.cli.convert") == ["rotkit.rotation"]
    assert targets("from .cli import main", "rotkit") == ["rotkit.cli"]
    assert targets("from rotkit.cli import main", "rotkit.plot") == ["rotkit.cli"]
    assert targets("import numpy", "rotkit") == []
    assert targets("from . import _rotkit as _rk", "rotkit.so2") == []


def test_package_modules_found():
    for name in ("rotkit", "rotkit.rotation", "rotkit.quaternion", "rotkit.so2", "rotkit._align", "rotkit.cli"):
        assert name in MODULES


def test_import_graph_is_acyclic():
    graph = _graph()
    # the package __init__ is where the classes are gathered; the class modules use their helpers
    assert "rotkit.quaternion" in graph["rotkit.rotation"]
    cycle = _cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_no_cycle_even_through_function_imports():
    # What the function-level imports used to hide: helpers importing the classes back.
    cycle = _cycle(_graph(everywhere=True))
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_function_imports_a_rotkit_module(name):
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    bad = []
    for fn in ast.walk(tree):
        if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            continue
        for node in ast.walk(fn):
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                relative = isinstance(node, ast.ImportFrom) and node.level > 0
                absolute = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
                if relative or any(n == "rotkit" or n.startswith("rotkit.") for n in absolute):
                    bad.append(f"line {node.lineno} in {getattr(fn, 'name', 'lambda')}: {ast.unparse(node)}")
    assert not bad, f"{name} imports rotkit modules inside functions:\n" + "\n".join(bad)
