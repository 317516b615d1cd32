"""A synthetic grasp dataset for the training tests: boxes seen from one side, a geometric success rule.

Not physics: success = the palm stands 4–11 cm off a face of the box, approaches it within 25° of its normal,
and the box is at most 11 cm wide across the closing direction (palm z). Enough structure for a classifier
to learn from the voxels and dims.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation


@dataclass(frozen=True)
class SyntheticGraspDataset:
    voxels: np.ndarray  # (V, 32, 32, 32) uint8
    dims: np.ndarray  # (V, 3) float32
    view_of_grasp: np.ndarray  # (N,) int64
    grasps: np.ndarray  # (N, 7) float32
    labels: np.ndarray  # (N,) uint8
    top: np.ndarray  # (N,) uint8
    objects: np.ndarray  # (V,) str
    split: str = "train"


def box_voxels(dims: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Occupied surface voxels of the top and two camera-facing sides of a box (object frame, 32³)."""
    e = dims.max() / 26
    pts = []
    for _ in range(3000):
        face = rng.integers(0, 3)
        p = (rng.random(3) - 0.5) * dims
        p[[2, 0, 1][face]] = dims[[2, 0, 1][face]] / 2 * (1 if face == 0 else -1)
        pts.append(p)
    idx = np.floor((np.array(pts) + 16 * e) / e).astype(int).clip(0, 31)
    vox = np.zeros((32, 32, 32), np.uint8)
    vox[idx[:, 0], idx[:, 1], idx[:, 2]] = 1
    return vox


def sample_grasp(dims: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, int, int]:
    """A noisy face grasp (7,), its success label, and whether it is a top grasp."""
    face = int(rng.integers(0, 5))  # 0 top, 1..4: ±x, ±y
    normal = [np.array(v, float) for v in ([0, 0, 1], [1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0])][face]
    standoff = rng.uniform(0.0, 0.14)
    centre = normal * dims / 2
    pos = centre + normal * standoff + rng.normal(0, 0.01, 3)
    approach = -normal + rng.normal(0, 0.15, 3)
    approach /= np.linalg.norm(approach)
    helper = np.array([0.0, 0.0, 1.0]) if face else np.array([1.0, 0.0, 0.0])
    z = np.cross(approach, helper)
    z /= np.linalg.norm(z)
    spin = rng.uniform(-np.pi, np.pi)
    z = np.cos(spin) * z + np.sin(spin) * np.cross(approach, z)
    rot = np.stack([approach, np.cross(z, approach), z], axis=1)
    rpy = Rotation.from_matrix(rot).as_euler("xyz")
    angle = np.degrees(np.arccos(np.clip(-approach @ normal, -1, 1)))
    width = np.abs(rot[:, 2]) @ dims
    ok = 0.03 <= standoff <= 0.12 and angle < 30 and width < 0.14
    return np.concatenate([pos, rpy, [rng.uniform(0, np.pi / 2)]]), int(ok), int(face == 0)


def synthetic_dataset(
    n_objects: int, poses: int, grasps: int, seed: int, split: str = "train"
) -> SyntheticGraspDataset:
    rng = np.random.default_rng(seed)
    vox: list[np.ndarray] = []
    dims: list[np.ndarray] = []
    gs: list[np.ndarray] = []
    view: list[int] = []
    labels: list[int] = []
    top: list[int] = []
    names: list[str] = []
    for obj in range(n_objects):
        d = rng.uniform(0.04, 0.2, 3)
        for _ in range(poses):
            v = len(vox)
            vox.append(box_voxels(d, rng))
            dims.append(d)
            names.append(f"{split}_box_{obj}")
            for _ in range(grasps):
                g, ok, is_top = sample_grasp(d, rng)
                view.append(v)
                gs.append(g)
                labels.append(ok)
                top.append(is_top)
    return SyntheticGraspDataset(
        np.stack(vox),
        np.array(dims, np.float32),
        np.array(view, np.int64),
        np.array(gs, np.float32),
        np.array(labels, np.uint8),
        np.array(top, np.uint8),
        np.array(names),
        split,
    )
