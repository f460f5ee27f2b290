"""The imports of the package ``adpack`` run one way (issue 29, item 4).

Every module under postprocess/adpack is parsed with :mod:`ast` (nothing is imported): its imports of adpack
modules are the edges of a graph, which must be acyclic, and none of them may sit inside a function (an import
there is how a cycle hides: the two modules import each other, one of them late).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "postprocess" / "adpack"


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES: dict[str, Path] = {module_name(path): path for path in sorted(PACKAGE.rglob("*.py"))}


def _is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def _base(module: str, node: ast.ImportFrom) -> str:
    """The absolute name ``from <base> import ...`` refers to in ``module``."""
    if node.level == 0:
        return node.module or ""
    package = module if _is_package(module) else module.rpartition(".")[0]
    for _ in range(node.level - 1):
        package = package.rpartition(".")[0]
    return f"{package}.{node.module}" if node.module else package


def imported_modules(module: str, node: ast.Import | ast.ImportFrom) -> set[str]:
    """The adpack modules an import statement of ``module`` loads (``from P import m`` loads P.m if a module)."""
    if isinstance(node, ast.Import):
        names = {alias.name for alias in node.names}
    else:
        base = _base(module, node)
        names = {f"{base}.{alias.name}" if f"{base}.{alias.name}" in MODULES else base for alias in node.names}
    return {name for name in names if name in MODULES}


def _imports(tree: ast.AST):
    """(import node, whether it is inside a function) for every import of ``tree``."""
    stack = [(tree, False)]
    while stack:
        node, in_function = stack.pop()
        for child in ast.iter_child_nodes(node):
            inside = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if isinstance(child, (ast.Import, ast.ImportFrom)):
                yield child, inside
            stack.append((child, inside))


def import_graph() -> tuple[dict[str, set[str]], list[str]]:
    """module -> the adpack modules it imports; and ``module:line`` of every function-local adpack import."""
    graph: dict[str, set[str]] = {}
    local: list[str] = []
    for module, path in MODULES.items():
        graph[module] = set()
        for node, in_function in _imports(ast.parse(path.read_text(), str(path))):
            found = imported_modules(module, node) - {module}
            graph[module] |= found
            if found and in_function:
                local.append(f"{module}:{node.lineno} imports {', '.join(sorted(found))}")
    return graph, local


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` as [a, b, ..., a], or None (depth-first search, three colours)."""
    state: dict[str, int] = {}  # 1 on the path, 2 done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for successor in sorted(graph.get(node, ())):
            if state.get(successor) == 1:
                return path[path.index(successor) :] + [successor]
            if successor not in state:
                cycle = visit(successor)
                if cycle:
                    return cycle
        path.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def test_the_package_has_no_import_cycle():
    graph, _ = import_graph()
    assert len(graph) > 40 and "adpack.study.launch" in graph  # the walk saw the package
    assert "adpack.scenes" in graph["adpack.engine"] and "adpack.pipeline" in graph["adpack.report"]
    cycle = find_cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle or [])


def test_no_function_imports_an_adpack_module():
    _, local = import_graph()
    assert local == []


@pytest.mark.parametrize(
    ("lower", "higher"),
    [("adpack.scenes", "adpack.engine"), ("adpack.pipeline", "adpack.report"), ("adpack.pipeline", "adpack.plotting")],
)
def test_the_named_pairs_import_one_way(lower, higher):
    graph, _ = import_graph()
    assert higher not in graph[lower]


def test_the_cycle_check_finds_a_cycle_and_a_local_import(tmp_path):
    """The checker itself: a two-module cycle is found, and so is the function-local import that hid one."""
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None
    tree = ast.parse("import os\n\ndef f():\n    from . import engine\n")
    found = [(type(node).__name__, inside) for node, inside in _imports(tree)]
    assert sorted(found) == [("Import", False), ("ImportFrom", True)]
    node = next(node for node, inside in _imports(tree) if inside)
    assert imported_modules("adpack.scenes", node) == {"adpack.engine"}
