"""The toolkit's modules import each other without cycles, counting the imports inside
functions too (a function-local import is how a cycle hides); imports for type hints only
(`if TYPE_CHECKING:`) do not run and are not counted."""
import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[2] / "python" / "chassis_toolkit"


def _module_name(path):
    rel = path.relative_to(PACKAGE).with_suffix("")
    parts = [p for p in rel.parts if p != "__init__"]
    return ".".join(parts)


def _runtime_nodes(tree):
    """Every node of `tree` outside `if TYPE_CHECKING:` blocks."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and getattr(child.test, "id", None) == "TYPE_CHECKING":
                stack.extend(child.orelse)
                continue
            stack.append(child)


def _imports(path, name):
    """The toolkit modules `path` (module `name`) imports, anywhere in the file."""
    package = name.split(".")[:-1] if path.name != "__init__.py" else name.split(".")
    found = set()
    for node in _runtime_nodes(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level > 0:
            base = package[: len(package) - (node.level - 1)] if node.level > 1 else package
            target = ".".join([*base, *(node.module.split(".") if node.module else [])])
            found.add(target)
            for alias in node.names:  # `from . import hac` names a module
                found.add(f"{target}.{alias.name}" if target else alias.name)
        elif isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("chassis_toolkit"):
            found.add(node.module.removeprefix("chassis_toolkit").lstrip("."))
    return found


def _graph():
    modules = {_module_name(p): p for p in PACKAGE.rglob("*.py")}
    return {m: sorted(t for t in _imports(p, m) if t in modules and t != m) for m, p in modules.items()}


def _cycle(graph):
    state = {}

    def visit(m, path):
        state[m] = "open"
        for t in graph[m]:
            if state.get(t) == "open":
                return path[path.index(t):] + [t]
            if t not in state:
                found = visit(t, path + [t])
                if found:
                    return found
        state[m] = "done"
        return None

    for m in graph:
        if m not in state:
            found = visit(m, [m])
            if found:
                return found
    return None


def test_toolkit_modules_have_no_import_cycle():
    graph = _graph()
    # The shared definitions sit below the analyses that use them.
    assert "scenario" in graph["handling"] and "simulate" not in graph["handling"]
    assert "simulate" not in graph["ride"] and "simulate" not in graph["scenario"]
    cycle = _cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_the_cycle_finder_finds_a_cycle():
    assert _cycle({"a": ["b"], "b": ["c"], "c": ["a"]}) == ["a", "b", "c", "a"]
    assert _cycle({"a": ["b"], "b": [], "c": ["a"]}) is None
