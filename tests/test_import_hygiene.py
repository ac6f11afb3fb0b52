"""Import hygiene of the project's packages, checked on their source (``ast``; nothing
is imported).

The rule (docs/interfaces.md, first section): no import cycles, no private names across
modules, no imports inside functions without a stated reason. Each check below reports
every offender as ``path:line: what``; the self-tests at the end run the checker on small
synthetic sources, so that each check is known to be able to fail.

1. Module-level imports between ``sim``, ``analysis``, ``pipeline`` and ``provenance``
   form no cycle, and the packages keep their layers: ``sim`` imports nothing from
   ``pipeline`` or ``analysis``, ``analysis`` nothing from ``sim`` or ``pipeline``,
   ``provenance`` none of the others (function-level imports count for the layers too).
2. No private name (``_x``, not a dunder) is imported from another module, nor reached
   as ``mod._x`` through an imported module; a private module (``pkg/_x.py``) is
   imported only by modules of its own package ``pkg``.
3. An ``import`` inside a function or method carries a comment on its line (or on the
   line directly above) saying why it is deferred, e.g. ``# deferred: matplotlib costs
   0.5 s; only the report imports it`` or ``# deferred: cycle (protocol -> ...)``.
   A comment directly above a run of consecutive import statements covers the run.
   ``if TYPE_CHECKING:`` blocks are exempt.
"""

from __future__ import annotations

import ast
import io
import tokenize
from dataclasses import dataclass, field
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
PACKAGES = ("sim", "analysis", "pipeline", "provenance")
FORBIDDEN_LAYERS = {
    "sim": {"pipeline", "analysis"},
    "analysis": {"sim", "pipeline"},
    "provenance": {"sim", "analysis", "pipeline"},
}
"""package -> the project packages it must not import."""


# --------------------------------------------------------------------------- checker


@dataclass(frozen=True)
class Import:
    """One imported module (``target``) or name (``name`` of module ``target``)."""

    module: str
    path: str
    line: int
    target: str
    name: str | None
    """For ``from target import name``: the name; None for ``import target``."""
    alias: str
    """The local name the import binds."""
    binds: str
    """What the local name refers to (dotted), for ``alias._x`` access."""
    in_function: bool
    has_reason: bool


@dataclass
class Source:
    """The parsed modules: dotted name -> (path, tree), and every import."""

    modules: dict[str, tuple[str, ast.Module]] = field(default_factory=dict)
    packages: set[str] = field(default_factory=set)
    imports: list[Import] = field(default_factory=list)


def module_name(path: Path) -> tuple[str, bool]:
    """Dotted name of ``path`` (relative to the repository) and whether it is a package."""
    parts = list(path.with_suffix("").parts)
    if parts[-1] == "__init__":
        return ".".join(parts[:-1]), True
    return ".".join(parts), False


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def _comment_lines(text: str) -> set[int]:
    """Lines carrying a (non-empty) comment."""
    lines = set()
    for tok in tokenize.generate_tokens(io.StringIO(text).readline):
        if tok.type == tokenize.COMMENT and tok.string.lstrip("#").strip():
            lines.add(tok.start[0])
    return lines


def _resolve(module: str, is_package: bool, level: int, target: str | None) -> str:
    """Absolute name of a (possibly relative) ``from`` target."""
    if level == 0:
        return target or ""
    base = module.split(".")
    if not is_package:
        base = base[:-1]
    if level > 1:
        base = base[: len(base) - (level - 1)]
    return ".".join([*base, *([target] if target else [])])


def parse_sources(files: dict[str, str]) -> Source:
    """Parse ``files`` (relative path -> text) and collect their imports."""
    source = Source()
    for rel, text in sorted(files.items()):
        name, is_package = module_name(Path(rel))
        tree = ast.parse(text, filename=rel)
        source.modules[name] = (rel, tree)
        if is_package:
            source.packages.add(name)
        comments = _comment_lines(text)
        _collect(source, name, is_package, rel, tree.body, comments, in_function=False)
    return source


def _collect(source, module, is_package, path, body, comments, in_function):
    block_reason = False  # the import statement just before had a reason (same block)
    previous_end = None
    for node in body:
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            _collect(source, module, is_package, path, node.orelse, comments, in_function)
            previous_end = None
            continue
        if isinstance(node, ast.Import | ast.ImportFrom):
            end = node.end_lineno or node.lineno
            reason = any(line in comments for line in range(node.lineno - 1, end + 1)) or (
                block_reason and previous_end == node.lineno - 1)
            block_reason, previous_end = reason, end
            common = dict(module=module, path=path, line=node.lineno,
                          in_function=in_function, has_reason=reason)
            if isinstance(node, ast.Import):
                for a in node.names:
                    source.imports.append(Import(
                        target=a.name, name=None, alias=a.asname or top(a.name),
                        binds=a.name if a.asname else top(a.name), **common))
            else:
                target = _resolve(module, is_package, node.level, node.module)
                for a in node.names:
                    source.imports.append(Import(
                        target=target, name=a.name, alias=a.asname or a.name,
                        binds=f"{target}.{a.name}", **common))
            continue
        previous_end = None
        inner = in_function or isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)
        for child_body in _bodies(node):
            _collect(source, module, is_package, path, child_body, comments, inner)


def _bodies(node: ast.AST):
    """The statement lists directly inside ``node`` (bodies, branches, handlers)."""
    for name in ("body", "orelse", "finalbody"):
        value = getattr(node, name, None)
        if isinstance(value, list) and value and isinstance(value[0], ast.stmt):
            yield value
    for handler in getattr(node, "handlers", ()):
        yield handler.body
    for case in getattr(node, "cases", ()):
        yield case.body


def imported_module(source: Source, imp: Import) -> str:
    """The module an import loads: ``target.name`` when that is a module, else ``target``."""
    if imp.name is not None and f"{imp.target}.{imp.name}" in source.modules:
        return f"{imp.target}.{imp.name}"
    return imp.target


def is_private(name: str) -> bool:
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def top(name: str) -> str:
    return name.split(".")[0]


def _package_of(source: Source, module: str) -> str:
    return module if module in source.packages else module.rpartition(".")[0]


def _private_module_violation(source: Source, importer: str, module: str) -> str | None:
    """Why importing ``module`` from ``importer`` breaks privacy (None: it does not).
    A module ``a.b._c`` (or ``a._c.d``) is private to package ``a.b`` (``a``)."""
    parts = module.split(".")
    for i, part in enumerate(parts):
        if is_private(part):
            owner = ".".join(parts[:i])
            if not (_package_of(source, importer) + ".").startswith(owner + "."):
                return f"imports private module {'.'.join(parts[: i + 1])} of {owner}"
            return None
    return None


# --------------------------------------------------------------------------- checks


def _cycle_in(graph: dict[str, set[str]], component: set[str]) -> list[str]:
    """A shortest cycle through the first module (sorted) of a strongly connected set."""
    start = min(component)
    paths = {start: [start]}
    frontier = [start]
    while frontier:
        nxt = []
        for node in frontier:
            for succ in sorted(graph[node] & component):
                if succ == start:
                    return [*paths[node], start]
                if succ not in paths:
                    paths[succ] = [*paths[node], succ]
                    nxt.append(succ)
        frontier = nxt
    return [start]


def _components(graph: dict[str, set[str]]) -> list[set[str]]:
    """Strongly connected components (Tarjan), iteratively."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    result = []
    counter = 0
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, successors = work[-1]
            for succ in successors:
                if succ not in index:
                    index[succ] = low[succ] = counter
                    counter += 1
                    stack.append(succ)
                    on_stack.add(succ)
                    work.append((succ, iter(sorted(graph[succ]))))
                    break
                if succ in on_stack:
                    low[node] = min(low[node], index[succ])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    component = set()
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        component.add(member)
                        if member == node:
                            break
                    result.append(component)
    return result


def loaded_modules(source: Source, imp: Import) -> list[str]:
    """The project modules an import runs: the imported module and the packages above it
    (their ``__init__``), except the packages of the importer itself, which are already
    being imported when it runs."""
    parts = imported_module(source, imp).split(".")
    out = []
    for i in range(1, len(parts) + 1):
        name = ".".join(parts[:i])
        if name in source.modules and name != imp.module and not (
                imp.module + ".").startswith(name + "."):
            out.append(name)
    return out


def cycle_violations(source: Source) -> list[str]:
    """Cycles of the module-level import graph, one line per tangle (strongly connected
    set of modules): a shortest cycle through it, and the other modules in it. An edge
    is an import executing a module: ``from a.b import c`` runs ``a.b.c`` (if a module)
    and the package ``a.b`` (its ``__init__``), and ``a`` unless the importer is in it."""
    graph: dict[str, set[str]] = {m: set() for m in source.modules}
    where: dict[tuple[str, str], Import] = {}
    for imp in source.imports:
        if imp.in_function:
            continue
        for target in loaded_modules(source, imp):
            graph[imp.module].add(target)
            where.setdefault((imp.module, target), imp)
    out = []
    for component in _components(graph):
        if len(component) < 2:
            continue
        cycle = _cycle_in(graph, component)
        first = where[(cycle[0], cycle[1])]
        others = sorted(component - set(cycle))
        out.append(f"{first.path}:{first.line}: import cycle {' -> '.join(cycle)}"
                   + (f"; also tangled in it: {', '.join(others)}" if others else ""))
    return by_place(out)


def layer_violations(source: Source) -> list[str]:
    """Imports across a forbidden package boundary (module- or function-level)."""
    out = []
    for imp in source.imports:
        forbidden = FORBIDDEN_LAYERS.get(top(imp.module), set())
        target = top(imported_module(source, imp))
        if target in forbidden:
            out.append(f"{imp.path}:{imp.line}: {top(imp.module)} imports "
                       f"{imported_module(source, imp)} ({target} is a layer above)")
    return by_place(out)


def _dotted(node: ast.expr) -> list[str] | None:
    """``a.b.c`` as ['a', 'b', 'c'] (None if not a chain of names)."""
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if not isinstance(node, ast.Name):
        return None
    return [node.id, *reversed(parts)]


def private_violations(source: Source) -> list[str]:
    """Private names and private modules used across modules."""
    out = set()
    aliases: dict[str, dict[str, str]] = {m: {} for m in source.modules}
    for imp in source.imports:
        target = imported_module(source, imp)
        where = f"{imp.path}:{imp.line}: {imp.module}"
        if imp.name is not None and target == imp.target and is_private(imp.name):
            out.add(f"{where} imports private name {imp.name} from {imp.target}")
        why = _private_module_violation(source, imp.module, target)
        if why:
            out.add(f"{where} {why}")
        aliases[imp.module][imp.alias] = imp.binds
    for module, (path, tree) in source.modules.items():
        local = aliases[module]
        for node in ast.walk(tree):
            if not isinstance(node, ast.Attribute):
                continue
            chain = _dotted(node)
            if not chain or chain[0] not in local:
                continue
            base = local[chain[0]].split(".")
            for i, attr in enumerate(chain[1:], start=1):
                if not is_private(attr):
                    continue
                reached = ".".join([*base, *chain[1:i + 1]])
                if reached in source.modules:
                    why = _private_module_violation(source, module, reached)
                    if why:
                        out.add(f"{path}:{node.lineno}: {module} {why}")
                else:
                    out.add(f"{path}:{node.lineno}: {module} uses private name "
                            f"{'.'.join(chain[: i + 1])} ({reached})")
                break
    return by_place(out)


def function_import_violations(source: Source) -> list[str]:
    """Imports inside functions without a comment saying why."""
    seen = set()
    out = []
    for imp in source.imports:
        if imp.in_function and not imp.has_reason and (imp.path, imp.line) not in seen:
            seen.add((imp.path, imp.line))
            what = imp.target if imp.name is None else f"{imp.target} import {imp.name}"
            out.append(f"{imp.path}:{imp.line}: function-level import of {what} "
                       "without a comment saying why")
    return by_place(out)


def project_files() -> dict[str, str]:
    return {str(p.relative_to(REPO)): p.read_text(encoding="utf-8")
            for package in PACKAGES for p in sorted((REPO / package).rglob("*.py"))}


@pytest.fixture(scope="module")
def project() -> Source:
    return parse_sources(project_files())


def by_place(violations) -> list[str]:
    """``path:line: ...`` lines sorted by path, then line number, without duplicates."""
    def key(text):
        path, line, _ = text.split(":", 2)
        return path, int(line), text
    return sorted(set(violations), key=key)


def report(title: str, violations: list[str]) -> str:
    return f"{title} ({len(violations)}):\n  " + "\n  ".join(violations)


# --------------------------------------------------------------------------- tests

def assert_clean(title: str, violations: list[str]) -> None:
    """Fail with the list of ``violations`` (none: pass)."""
    assert not violations, report(title, violations)


def test_no_import_cycles(project):
    assert_clean("module-level import cycles", cycle_violations(project))


def test_package_layers(project):
    assert_clean("imports against the package layers", layer_violations(project))


def test_no_private_names_across_modules(project):
    assert_clean("private names or modules used across modules", private_violations(project))


def test_function_level_imports_state_why(project):
    assert_clean("function-level imports without a reason", function_import_violations(project))


# --------------------------------------------------------------------------- self-tests

BAD = {
    "pkg/__init__.py": "",
    "pkg/a.py": "from pkg import b\n",
    "pkg/b.py": "import pkg.a\nfrom pkg._hidden import helper\n",
    "pkg/_hidden.py": "def helper():\n    pass\n",
    "pkg/c.py": "from pkg.a import _secret\nimport pkg.a as a\nx = a._other\n",
    "pkg/d.py": (
        "from typing import TYPE_CHECKING\n"
        "if TYPE_CHECKING:\n    import pkg.a\n"
        "def f():\n    import json\n    return json\n"
        "def g():\n    import json  # deferred: a test of the reason comment\n"
        "def h():\n    # deferred: the reason one line above, for the block below it\n"
        "    import json\n    import os\n\n    import sys\n"
        "class K:\n    def m(self):\n        from pkg import c\n"
    ),
    "other/__init__.py": "",
    "other/e.py": "from pkg import _hidden\nimport pkg\ny = pkg._hidden.helper\n",
    "sim/__init__.py": "",
    "sim/x.py": "def f():\n    from pipeline import y  # deferred: a layering test\n",
    "pipeline/__init__.py": "",
    "pipeline/y.py": "",
    # a cycle through a package's __init__: pkg2 -> pkg2.m -> pkg3.n -> pkg2 (-> pkg2.o)
    "pkg2/__init__.py": "from pkg2.m import f\n",
    "pkg2/m.py": "from pkg2 import o\nfrom pkg3.n import g\n",
    "pkg2/o.py": "",
    "pkg3/__init__.py": "",
    "pkg3/n.py": "import pkg2.o\n",
}


def test_checker_finds_a_cycle():
    violations = cycle_violations(parse_sources(BAD))
    assert violations == [
        "pkg/a.py:1: import cycle pkg.a -> pkg.b -> pkg.a",
        "pkg2/__init__.py:1: import cycle pkg2 -> pkg2.m -> pkg3.n -> pkg2",
    ]


def test_checker_finds_layer_violations():
    violations = layer_violations(parse_sources(BAD))
    assert violations == [
        "sim/x.py:2: sim imports pipeline.y (pipeline is a layer above)"]


def test_checker_finds_private_names():
    violations = private_violations(parse_sources(BAD))
    assert violations == [
        "other/e.py:1: other.e imports private module pkg._hidden of pkg",
        "other/e.py:3: other.e imports private module pkg._hidden of pkg",
        "pkg/c.py:1: pkg.c imports private name _secret from pkg.a",
        "pkg/c.py:3: pkg.c uses private name a._other (pkg.a._other)",
    ]


def test_checker_finds_function_imports_without_reason():
    violations = function_import_violations(parse_sources(BAD))
    assert violations == [
        "pkg/d.py:5: function-level import of json without a comment saying why",
        "pkg/d.py:14: function-level import of sys without a comment saying why",
        "pkg/d.py:17: function-level import of pkg import c without a comment saying why",
    ]
