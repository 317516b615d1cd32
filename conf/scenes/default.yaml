# Scene suites (DESIGN §8). `pnp scenes generate --suite S` reads these.
defaults:
  - base_scenes
  - _self_

seed: 2024
unreachable_target:
  n_scenes: 30
  clutter_levels: [4, 5, 7]
clutter_pack:
  n_scenes: 16
