"""The shape of the code: the package's import graph has no cycle (imports
inside functions count; those only for type checkers do not), no production
C++ file includes a test header, and no function, Python or C++, is over 80
lines."""

import ast
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "python" / "anmpc"


def _is_type_checking(node) -> bool:
    return isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)


def _imports(tree):
    """The package modules a module imports (relative imports), wherever they
    stand, except under `if TYPE_CHECKING:`."""
    found = set()
    stack = [tree]
    while stack:
        node = stack.pop()
        if _is_type_checking(node):
            continue
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            if node.module:
                found.add(node.module.split(".")[0])
            else:
                found.update(alias.name for alias in node.names)
        stack.extend(ast.iter_child_nodes(node))
    return found


def import_graph():
    modules = {path.stem: path for path in PACKAGE.glob("*.py")}
    return {name: sorted(_imports(ast.parse(path.read_text())) & modules.keys() - {name})
            for name, path in modules.items() if name != "__init__"}


def cycles(graph):
    """Every cycle found by a depth-first search, as a list of modules."""
    found, state = [], {}

    def visit(node, path):
        state[node] = "open"
        for nxt in graph.get(node, []):
            if state.get(nxt) == "open":
                found.append(path[path.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = "done"

    for start in sorted(graph):
        if start not in state:
            visit(start, [start])
    return found


def test_the_import_graph_has_no_cycle():
    assert cycles(import_graph()) == []


def test_the_cycle_finder_finds_a_cycle():
    assert cycles({"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}) == [["a", "b", "c", "a"]]


def test_no_production_file_includes_a_test_header():
    production = [p for d in ("src", "include", "bindings", "mcu", "examples", "fuzz")
                  for p in (ROOT / "cpp" / d).rglob("*") if p.suffix in (".cpp", ".hpp", ".h")]
    assert production
    offenders = [str(p.relative_to(ROOT)) for p in production
                 if re.search(r'#include\s+"[^"]*tests/', p.read_text())]
    assert offenders == []


def test_no_python_function_is_over_80_lines():
    long = []
    for path in sorted(PACKAGE.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                lines = node.end_lineno - node.lineno + 1
                if lines > 80:
                    long.append(f"{path.name}:{node.lineno} {node.name} ({lines} lines)")
    assert long == []


# A C++ function's first line at namespace level: a return type and a name,
# a parameter list, and the opening brace (or the list goes on below).
CPP_FUNCTION = re.compile(r"^[A-Za-z_][\w:<>,*& ]*[\s*&]~?[\w:]+\(.*$")
CPP_NOT_A_FUNCTION = ("namespace", "struct", "class", "enum", "using", "template", "ANMPC", "#", "return")


def cpp_function_lengths(text):
    """(first line, lines) of each function defined at namespace level, by
    brace counting outside comments, strings and namespace braces."""
    found, depth, start, opened = [], 0, None, False
    for number, line in enumerate(text.splitlines(), 1):
        code = re.sub(r'"([^"\\]|\\.)*"', '""', line.split("//")[0])
        if code.lstrip().startswith("namespace") or re.match(r"^}\s*//\s*namespace", line.strip()):
            continue
        if depth == 0 and start is None and CPP_FUNCTION.match(code) and not code.startswith(CPP_NOT_A_FUNCTION):
            start, opened = number, False
        depth += code.count("{") - code.count("}")
        opened = opened or (start is not None and depth > 0)
        if start is not None and depth == 0 and (opened or code.rstrip().endswith(";")):
            if opened:
                found.append((start, number - start + 1))
            start = None
    return found


def test_no_cpp_function_is_over_80_lines():
    long = [f"{path.relative_to(ROOT)}:{start} ({lines} lines)"
            for path in sorted((ROOT / "cpp").rglob("*.[ch]pp"))
            for start, lines in cpp_function_lengths(path.read_text()) if lines > 80]
    assert long == []


def test_the_cpp_length_count_counts():
    text = "namespace a {\nint f(int x) {\n" + "  x++;\n" * 85 + "  return x;\n}\n}  // namespace a\n"
    assert cpp_function_lengths(text) == [(2, 88)]
