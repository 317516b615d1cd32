name: clutter_pack_032
suite: clutter_pack
seed: 2024
level: 5
tables:
- name: pick_table
  center: [0.55, -0.45]
  size: [0.6, 0.5]
  top_z: 0.0
- name: place_table
  center: [0.7, 0.45]
  size: [0.8, 0.6]
  top_z: 0.0
objects:
- name: pick
  model: ycb/sugar_box
  on: pick_table
  xy: [0.4806, -0.3744]
  yaw: -2.421
  role: pick
- name: n1
  model: ycb/pitcher
  on: pick_table
  xy: [0.6342, -0.4431]
  yaw: -1.421
  role: clutter
- name: n2
  model: pybullet/random_urdfs/198
  on: pick_table
  xy: [0.3863, -0.5302]
  yaw: 0.117
  role: clutter
- name: n3
  model: ycb/soup_can
  on: pick_table
  xy: [0.5864, -0.3147]
  yaw: -0.3427
  role: clutter
- name: n4
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.5218, -0.5412]
  yaw: 0.205
  role: clutter
- name: n5
  model: pybullet/random_urdfs/984
  on: pick_table
  xy: [0.3393, -0.314]
  yaw: -2.5665
  role: clutter
- name: p1
  model: ycb/gelatin_box
  on: place_table
  xy: [0.6619, 0.3169]
  yaw: -0.9625
  role: clutter
- name: p2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.6638, 0.4642]
  yaw: -2.8685
  role: clutter
- name: p3
  model: pybullet/random_urdfs/258
  on: place_table
  xy: [0.5682, 0.3936]
  yaw: -0.4297
  role: clutter
- name: p4
  model: pybullet/random_urdfs/960
  on: place_table
  xy: [0.5409, 0.2503]
  yaw: -2.5834
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.8977, 0.15, 0.7268]
  cluster: [p1, p2, p3, p4]
cameras: default
index: 32
