#!/usr/bin/env python3
"""The V&V side's Python is one package tree rooted at the repository (docs/architecture.md, "Outside
the solver"): no Python file of validation/, reports/, workflow/ or tests/ touches sys.path, no
modules of that tree import each other in a circle, and its layers import only downwards: reports
and workflow import nothing of validation, nothing outside tests imports tests.

    python3 -m tests.architecture.check_python_imports [REPO]

Exit 0 when all three hold; else 1, listing each sys.path use as file:line, each circle as the modules
in it and each upward import as importer -> imported. Every import counts, also one inside a function.
Standard library only."""
import ast
import sys

from tests.architecture import check_command

TREES = ("validation", "reports", "workflow", "tests")
NOT_IMPORTED_BY = {"validation": {"reports", "workflow"}, "tests": {"validation", "reports", "workflow"}}


def module_files(repo):
    """{module name: file} of the package tree: the .py files whose folders up to the root are packages."""
    out = {}
    for tree in TREES:
        for f in sorted((repo / tree).rglob("*.py")):
            parts = f.relative_to(repo).with_suffix("").parts
            if all((repo.joinpath(*parts[:k]) / "__init__.py").is_file() for k in range(1, len(parts))):
                out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = f
    return out


def sys_path_uses(repo):
    out = []
    for tree in TREES:
        for f in sorted((repo / tree).rglob("*.py")):
            for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"), str(f))):
                if (isinstance(node, ast.Attribute) and node.attr == "path" and isinstance(node.value, ast.Name)
                        and node.value.id == "sys"):
                    out.append(f"{f.relative_to(repo)}:{node.lineno}: uses sys.path (run it as a module of the package tree)")
    return out


def imports(name, path, modules):
    """The modules of the tree that module `name` (its file `path`) imports."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[:len(package.split(".")) - node.level + 1]
                base = ".".join(up + ([base] if base else []))
            found.add(base)
            found.update(f"{base}.{a.name}" for a in node.names)
    return {m for m in found if m in modules and m != name}


def upward_imports(graph):
    return [f"{m} -> {n}: {m.split('.')[0]}/ imports from {n.split('.')[0]}/, a layer above it"
            for m in sorted(graph) for n in sorted(graph[m]) if m.split(".")[0] in NOT_IMPORTED_BY.get(n.split(".")[0], ())]


def circles(graph):
    """The strongly connected sets of two or more modules of the import graph (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(m):
        index[m] = low[m] = len(index)
        stack.append(m)
        on_stack.add(m)
        for n in sorted(graph[m]):
            if n not in index:
                visit(n)
                low[m] = min(low[m], low[n])
            elif n in on_stack:
                low[m] = min(low[m], index[n])
        if low[m] == index[m]:
            group = []
            while not group or group[-1] != m:
                group.append(stack.pop())
                on_stack.discard(group[-1])
            if len(group) > 1:
                out.append(sorted(group))

    for m in sorted(graph):
        if m not in index:
            visit(m)
    return out


def violations(repo):
    modules = module_files(repo)
    graph = {m: imports(m, f, modules) for m, f in modules.items()}
    return sys_path_uses(repo) + [f"import circle: {', '.join(group)}" for group in circles(graph)] + upward_imports(graph)


if __name__ == "__main__":
    sys.exit(check_command.run(violations, "check_python_imports", "no sys.path use, no import circle, no upward import"))
