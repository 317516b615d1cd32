"""jointpnp: joint grasp + placement planning for a KUKA iiwa 7 with a Reflex-like hand, measured in PyBullet.

Importing the package sets, before numpy and torch load (a user's own setting wins):

* one OpenBLAS thread: scipy's L-BFGS-B calls OpenBLAS on tiny matrices; its thread pool makes each call ~2 ms on a
  busy 2-core machine (measured 3.7× slower solves);
* the same arithmetic on every x86-64 CPU with AVX2 (:data:`SAME_ON_EVERY_X86`): numpy's AVX-512 loops round
  differently from its AVX2 ones, and a trial is chaotic (optimisation, contacts), so the same seed gave another
  plan and outcome on an AVX-512 machine than on the AVX2 machine that ran the committed benchmarks; OpenBLAS's
  AVX-512 kernels (under numpy's and scipy's linear algebra) likewise. numpy, OpenBLAS and torch's ATen and oneDNN
  kernels are held at AVX2; :func:`numerics_pinned` says whether numpy's pin took (not when numpy was imported
  before this package). MKL (torch's matrix products) is left to itself: ``MKL_CBWR`` in any mode changed the
  quickstart's plan from the one both (AMD) machines computed by default.
"""

import os
import platform

X86 = platform.machine().lower() in ("x86_64", "amd64")
SAME_ON_EVERY_X86 = {
    "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
    "ATEN_CPU_CAPABILITY": "avx2",
    "ONEDNN_MAX_CPU_ISA": "AVX2",
    "OPENBLAS_CORETYPE": "Haswell",
}

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
if X86:
    for _name, _value in SAME_ON_EVERY_X86.items():
        os.environ.setdefault(_name, _value)


def numerics_pinned() -> bool:
    """Whether numpy runs without its AVX-512 loops (True off x86-64, where the pin does not apply)."""
    if not X86:
        return True
    from numpy._core._multiarray_umath import __cpu_features__

    return not any(__cpu_features__.get(f, False) for f in SAME_ON_EVERY_X86["NPY_DISABLE_CPU_FEATURES"].split())
