"""The shape of the compiled kernels: argument counts and lengths of every numba function.

Usage::

    python benchmarks/kernel_shape.py                             # lawnsim/_kernels/*.py
    python benchmarks/kernel_shape.py path/to/file.py ...         # or any files

Counts the functions decorated with ``njit`` (or the package's ``kernel`` / ``entry`` / ``hot``,
which are ``njit`` with options), and prints the largest argument count and the five longest
functions, with and without their docstrings. Prints; asserts nothing.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

KERNELS = Path(__file__).resolve().parent.parent / "lawnsim" / "_kernels"

DECORATORS = ("njit", "kernel", "entry", "hot")


def kernels(paths):
    for path in paths:
        tree = ast.parse(open(path, encoding="utf-8").read())
        for node in ast.walk(tree):
            if isinstance(node, ast.FunctionDef) and any(
                any(name in ast.unparse(d) for name in DECORATORS) for d in node.decorator_list
            ):
                start = node.body[0].lineno
                if isinstance(node.body[0], ast.Expr) and isinstance(node.body[0].value, ast.Constant):
                    start = node.body[0].end_lineno + 1  # after the docstring
                yield path, node.name, len(node.args.args), node.end_lineno - node.lineno + 1, node.end_lineno - start + 1


def main() -> None:
    paths = sys.argv[1:] or sorted(str(p) for p in KERNELS.glob("*.py"))
    rows = list(kernels(paths))
    if not rows:
        sys.exit(f"kernel_shape: no numba functions in {' '.join(paths)}")
    widest = max(rows, key=lambda r: r[2])
    print(f"{len(rows)} kernel functions; most arguments: {widest[2]} ({widest[1]}, {widest[0]})")
    print("longest: " + "; ".join(f"{r[1]} {r[3]} lines ({r[4]} without its docstring)"
                                  for r in sorted(rows, key=lambda r: -r[3])[:5]))


if __name__ == "__main__":
    main()
