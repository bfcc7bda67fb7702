"""The longest functions and the largest argument counts of the package (issue 20, item 6).

Usage::

    python scripts/function_sizes.py [--top N] [--limit LINES] [--kernel-args ARGS]

Reads every module of ``lawnsim/`` with :mod:`ast` (nothing is imported) and prints the ``N``
longest functions (lines from the ``def`` to the end of its body, decorators and docstring
included) and the ``N`` kernels (the functions of ``lawnsim/_kernels`` that numba compiles: their
decorator is one of :data:`JIT_DECORATORS`) with the most arguments. It exits 1
when a function is longer than ``--limit`` lines (100) or a kernel takes more than
``--kernel-args`` arguments (8), so it can be run as a check.
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "lawnsim"


def functions(root: Path = PACKAGE):
    """``(module path, qualified name, lines, arguments)`` of every function under ``root`` (arguments
    counted for a compiled kernel only, else 0)."""
    for path in sorted(root.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        yield from _walk(tree, path.relative_to(root.parent), "")


JIT_DECORATORS = {"kernel", "hot", "entry", "inner", "njit", "jit"}
"""The decorators that make a function a compiled kernel (``lawnsim/_kernels/__init__.py``, numba's)."""


def _decorator_name(node) -> str:
    """``kernel`` of ``@kernel``, ``njit`` of ``@njit(cache=True)`` or ``@numba.njit``."""
    if isinstance(node, ast.Call):
        node = node.func
    return node.attr if isinstance(node, ast.Attribute) else getattr(node, "id", "")


def _walk(node, path, prefix):
    for child in ast.iter_child_nodes(node):
        if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
            name = prefix + child.name
            first = min([child.lineno] + [d.lineno for d in child.decorator_list])
            a = child.args
            count = len(a.posonlyargs) + len(a.args) + len(a.kwonlyargs) + bool(a.vararg) + bool(a.kwarg)
            jitted = any(_decorator_name(d) in JIT_DECORATORS for d in child.decorator_list)
            yield str(path), name, child.end_lineno - first + 1, count if jitted else 0
            yield from _walk(child, path, name + ".")
        elif isinstance(child, ast.ClassDef):
            yield from _walk(child, path, prefix + child.name + ".")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--top", type=int, default=10)
    parser.add_argument("--limit", type=int, default=100, help="longest function allowed [lines] (100)")
    parser.add_argument("--kernel-args", type=int, default=8, help="most arguments of a kernel allowed (8)")
    args = parser.parse_args()
    found = list(functions())
    print(f"longest functions (of {len(found)}):")
    for path, name, lines, _ in sorted(found, key=lambda f: -f[2])[:args.top]:
        print(f"  {lines:4} lines  {path}:{name}")
    kernels = [f for f in found if f[0].startswith("lawnsim/_kernels/")]
    print("kernels with the most arguments:")
    for path, name, _, count in sorted(kernels, key=lambda f: -f[3])[:args.top]:
        print(f"  {count:4} args   {path}:{name}")
    too_long = [f for f in found if f[2] > args.limit]
    too_many = [f for f in kernels if f[3] > args.kernel_args]
    print(f"{len(too_long)} functions over {args.limit} lines, {len(too_many)} kernels over {args.kernel_args} "
          "arguments")
    return 1 if too_long or too_many else 0


if __name__ == "__main__":
    sys.exit(main())
