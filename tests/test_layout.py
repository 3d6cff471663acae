"""The source tree's layout: no two paths that differ only by case (they collide on
macOS and Windows), and every module imports on its own, with no import cycle."""
import ast
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "fixedgl"


def tracked_paths():
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    r = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True)
    if r.returncode != 0:
        pytest.skip("not a git checkout")
    return [p for p in r.stdout.decode("utf-8", "surrogateescape").split("\0") if p]


def test_no_tracked_paths_differ_only_by_case():
    seen = {}
    for path in tracked_paths():
        parts = path.split("/")
        for i in range(1, len(parts) + 1):      # the file and each folder above it
            seen.setdefault("/".join(parts[:i]).casefold(), set()).add("/".join(parts[:i]))
    collisions = sorted(sorted(names) for names in seen.values() if len(names) > 1)
    assert not collisions, f"paths that differ only by case: {collisions}"


def package_modules():
    names = []
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        names.append(".".join(parts))
    return names


def test_every_module_imports_alone():
    modules = package_modules()
    assert {"fixedgl", "fixedgl.events", "fixedgl.window", "fixedgl.freeglut",
            "fixedgl.freeglut.frames"} <= set(modules)
    env = {k: v for k, v in os.environ.items() if not k.startswith("FIXEDGL_")}
    env["PYTHONPATH"] = str(ROOT)
    runs = {m: subprocess.Popen([sys.executable, "-c", f"import {m}"], cwd=str(ROOT), env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            for m in modules}
    failed = {}
    for m, p in runs.items():
        _, err = p.communicate(timeout=120)
        if p.returncode != 0 or "partially initialized" in err or "circular import" in err:
            failed[m] = err.strip().splitlines()[-1:] or [f"exit status {p.returncode}"]
    assert failed == {}


def imported_modules(path):
    """The fixedgl modules a source file imports (relative imports resolved)."""
    package = ".".join(path.relative_to(ROOT).with_suffix("").parts[:-1])
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")[:len(package.split(".")) - node.level + 1] if node.level else []
            name = ".".join(base + ([node.module] if node.module else []))
            out.add(name)
            out.update(f"{name}.{a.name}" for a in node.names)
    return {m for m in out if m == "fixedgl" or m.startswith("fixedgl.")}


@pytest.mark.parametrize("module", ["events.py", "window.py"])
def test_window_and_events_do_not_import_the_loop(module):
    imports = imported_modules(PACKAGE / module)
    assert not [m for m in imports if m.startswith(("fixedgl.freeglut", "fixedgl.GLUT"))]


def import_graph():
    """Module -> the fixedgl modules it imports at its top level (a module importing its
    parent package, as every `from . import x` does, is not an edge)."""
    modules = set(package_modules())
    graph = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(ROOT).with_suffix("").parts)
        is_package = parts[-1] == "__init__"
        name = ".".join(parts[:-1] if is_package else parts)
        package = name if is_package else name.rsplit(".", 1)[0]
        deps = set()
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.Import):
                deps.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom):
                base = package.split(".")[:len(package.split(".")) - node.level + 1] if node.level else []
                mod = ".".join(base + ([node.module] if node.module else []))
                if node.module:
                    deps.add(mod)
                deps.update(f"{mod}.{a.name}" for a in node.names)
        graph[name] = {d for d in deps if d in modules and d != name and not name.startswith(d + ".")}
    return graph


def test_no_import_cycles():
    """Strongly connected components of the top-level import graph (Tarjan): each must
    be a single module."""
    graph, index, low, stack, on, cycles = import_graph(), {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))
    for v in sorted(graph):
        if v not in index:
            visit(v)
    assert "fixedgl.GL" in graph and "fixedgl.state" in graph["fixedgl.current"]
    assert not cycles, f"import cycles: {cycles}"


def test_readme_names_every_module():
    """The README's "How it works" table has a line for every module of the package."""
    text = (ROOT / "README.md").read_text()
    table = text[text.index("## How it works"):text.index("## Not yet supported")]
    named = set()
    for cell in (line.split("|")[1] for line in table.splitlines() if line.startswith("| `")):
        base = ""
        for name in (c.strip(" `") for c in cell.split(",")):
            if "/" in name:
                base = name.rsplit("/", 1)[0] + "/" if name.endswith(".py") else name
            named.add(name if "/" in name else base + name)
    missing = [f"fixedgl/{p.name}" for p in sorted(PACKAGE.glob("*.py"))
               if p.name != "__init__.py" and f"fixedgl/{p.name}" not in named]
    assert not missing, f"modules the README's table does not name: {missing}"
    assert "fixedgl/freeglut/" in named
