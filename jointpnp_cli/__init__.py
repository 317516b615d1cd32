"""jointpnp: joint grasp + placement planning for a KUKA iiwa 7 with a Reflex-like hand, measured in PyBullet."""

import os

# scipy's L-BFGS-B calls OpenBLAS on tiny matrices; its thread pool makes each call ~2 ms on a busy 2-core
# machine (measured 3.7× slower solves). Must be set before numpy loads; a user's own setting wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
