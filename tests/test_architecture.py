"""Layout rules of docs/architecture.md, checked on the source tree.

* the import-linter contracts in pyproject.toml (layers from cli down to core; core does no I/O),
* no import circle between any two modules of phugoid (function-local imports included),
* no function-local import of phugoid's own modules outside ``cli/``, except of ``plotting``
  (matplotlib loads only when a figure is drawn),
* no module over about 500 lines,
* every public name of ``phugoid`` resolves, and no submodule shadows a public function.
"""
import ast
import pathlib
import subprocess
import sys

import pytest

import phugoid

ROOT = pathlib.Path(__file__).resolve().parents[1]
SRC = ROOT / "src" / "phugoid"
MAX_LINES = 520


def _modules():
    for path in sorted(SRC.rglob("*.py")):
        parts = path.relative_to(SRC.parent).with_suffix("").parts
        is_pkg = parts[-1] == "__init__"
        name = ".".join(parts[:-1] if is_pkg else parts)
        package = name if is_pkg else name.rsplit(".", 1)[0]
        yield name, package, path


def _imports(package, tree):
    """(module imported, is function-local) for every phugoid import in ``tree``."""
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            base = package.split(".")
            if node.level:
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.startswith("phugoid"):
                yield target, node.col_offset > 0
        elif isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith("phugoid"):
                    yield alias.name, node.col_offset > 0


def _graph():
    mods = {name: (package, path) for name, package, path in _modules()}
    graph = {}
    for name, (package, path) in mods.items():
        deps = set()
        for target, _ in _imports(package, ast.parse(path.read_text(encoding="utf-8"))):
            while target and target not in mods:
                target = target.rpartition(".")[0]
            if target and target != name and not name.startswith(target + ".") and target != "phugoid":
                deps.add(target)
        graph[name] = deps
    return graph


def _cycles(graph):
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph.get(v, ()):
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
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


def test_import_contracts_kept():
    exe = pathlib.Path(sys.executable).with_name("lint-imports")
    if not exe.exists():
        pytest.skip("import-linter not installed (pip install -e '.[dev]')")
    r = subprocess.run([str(exe)], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "0 broken" in r.stdout or "broken" not in r.stdout.lower().split("contracts:")[-1]


def test_no_import_circles():
    assert _cycles(_graph()) == []


def test_no_function_local_imports_of_our_own_modules():
    bad = []
    for name, package, path in _modules():
        if name.startswith("phugoid.cli") or name == "phugoid":
            continue
        for target, local in _imports(package, ast.parse(path.read_text(encoding="utf-8"))):
            if local and not target.startswith("phugoid.plotting"):
                bad.append(f"{name} -> {target}")
    assert bad == []


def test_no_module_over_about_500_lines():
    long = {name: n for name, _, path in _modules()
            if (n := len(path.read_text(encoding="utf-8").splitlines())) > MAX_LINES}
    assert long == {}


def test_every_public_name_resolves_and_no_module_shadows_a_function():
    for name in phugoid.__all__:
        value = getattr(phugoid, name)
        assert not isinstance(value, type(sys)), f"phugoid.{name} is a module"
    assert callable(phugoid.trim) and callable(phugoid.linearize) and callable(phugoid.sweep)


def test_architecture_page_names_every_package():
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    packages = sorted(p.parent.name for p in SRC.glob("*/__init__.py") if p.parent.name not in ("data",))
    assert [p for p in packages if f"{p}/" not in text and f"`{p}`" not in text and f"\n{p} " not in text] == []


def test_wrappers_name_their_kernels():
    """A domain module that calls a numeric kernel in core/ names it in its docstring (two hops from a
    command to the equation: command -> domain function -> kernel)."""
    missing = []
    for name, package, path in _modules():
        if not name.startswith(("phugoid.linear.", "phugoid.nonlinear.", "phugoid.envelope.")):
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        doc = ast.get_docstring(tree) or ""
        for target, _ in _imports(package, tree):
            kernel = target[len("phugoid.core."):].split(".")[0] if target.startswith("phugoid.core.") else None
            if kernel is None and target == "phugoid.core":
                for node in ast.walk(tree):
                    if isinstance(node, ast.ImportFrom) and node.module == "phugoid.core":
                        for alias in node.names:
                            if f"core.{alias.name}" not in doc:
                                missing.append(f"{name}: core.{alias.name}")
                continue
            if kernel and kernel not in ("atmosphere",) and f"core.{kernel}" not in doc:
                missing.append(f"{name}: core.{kernel}")
    assert sorted(set(missing)) == []
