"""Scene-suite generator settings (schemas for ``jointpnp_cli.config``; DESIGN §8)."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class UnreachableTargetSuite:
    n_scenes: int = 30
    clutter_levels: list[int] = field(default_factory=lambda: [4, 5, 7])
    pick_radius: list[float] = field(default_factory=lambda: [0.45, 0.65])
    clutter_band: list[float] = field(default_factory=lambda: [0.65, 1.05])
    clutter_gap: list[float] = field(default_factory=lambda: [0.08, 0.20])


@dataclass
class ClutterPackSuite:
    n_scenes: int = 16
    pick_neighbours: list[int] = field(default_factory=lambda: [3, 5])
    neighbour_gap: list[float] = field(default_factory=lambda: [0.03, 0.08])
    cluster_size: list[int] = field(default_factory=lambda: [3, 6])
    cluster_gap: list[float] = field(default_factory=lambda: [0.02, 0.05])


@dataclass
class SequenceSuite:
    n_scenes: int = 1
    n_objects: int = 4


@dataclass
class ScenesConfig:
    seed: int = 2024
    benchmark_scenes: int = 100  # per paper suite in `pnp benchmark` without --n-scenes (beyond n_scenes: generated)
    unreachable_target: UnreachableTargetSuite = field(default_factory=UnreachableTargetSuite)
    clutter_pack: ClutterPackSuite = field(default_factory=ClutterPackSuite)
    inline: SequenceSuite = field(default_factory=lambda: SequenceSuite(n_scenes=5, n_objects=4))
    stack: SequenceSuite = field(default_factory=lambda: SequenceSuite(n_scenes=5, n_objects=5))
