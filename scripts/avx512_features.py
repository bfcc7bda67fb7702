"""Print the names of NumPy's AVX-512 code paths, as the installed NumPy spells them.

``make test`` and ``make notebooks`` set ``NPY_DISABLE_CPU_FEATURES`` to this output,
so that NumPy takes the code paths of a CPU without AVX-512 on every machine
(README, "Reproducibility"): the notebooks' tables and outputs are then computed
the same way wherever they are made and checked. NumPy 2.4 calls these
``X86_V4 AVX512_ICL AVX512_SPR``; NumPy 1.26-2.3 ``AVX512F AVX512CD AVX512_SKX ...``.
Naming a feature this NumPy does not dispatch on makes it warn at import, so the
names come from NumPy itself. Prints nothing on a machine where NumPy has no
AVX-512 paths (not x86-64).
"""

try:
    from numpy._core._multiarray_umath import __cpu_dispatch__
except ImportError:  # NumPy < 2
    from numpy.core._multiarray_umath import __cpu_dispatch__

print(" ".join(name for name in __cpu_dispatch__ if name.startswith("AVX512") or name == "X86_V4"))
