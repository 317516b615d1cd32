name: clutter_pack_041
suite: clutter_pack
seed: 2024
level: 3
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
  model: ycb/mustard_bottle
  on: pick_table
  xy: [0.4452, -0.401]
  yaw: 2.6086
  role: pick
- name: n1
  model: pybullet/random_urdfs/236
  on: pick_table
  xy: [0.4798, -0.5595]
  yaw: 2.5583
  role: clutter
- name: n2
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.3473, -0.2731]
  yaw: -2.18
  role: clutter
- name: n3
  model: pybullet/random_urdfs/792
  on: pick_table
  xy: [0.632, -0.4088]
  yaw: 2.6289
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.5378, 0.4619]
  yaw: 0.522
  role: clutter
- name: p2
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.6726, 0.4289]
  yaw: -1.6062
  role: clutter
- name: p3
  model: ycb/potted_meat_can
  on: place_table
  xy: [0.495, 0.556]
  yaw: 2.2055
  role: clutter
- name: p4
  model: ycb/coffee_can
  on: place_table
  xy: [0.6694, 0.3268]
  yaw: 0.1676
  role: clutter
- name: p5
  model: pybullet/random_urdfs/984
  on: place_table
  xy: [0.6055, 0.607]
  yaw: 0.4658
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.9336, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5]
cameras: default
index: 41
