name: clutter_pack_029
suite: clutter_pack
seed: 2024
level: 4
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
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.4655, -0.3934]
  yaw: 0.0943
  role: pick
- name: n1
  model: ycb/soup_can
  on: pick_table
  xy: [0.5939, -0.4296]
  yaw: -3.0351
  role: clutter
- name: n2
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.3591, -0.3019]
  yaw: 1.7986
  role: clutter
- name: n3
  model: pybullet/random_urdfs/960
  on: pick_table
  xy: [0.5171, -0.2807]
  yaw: -1.768
  role: clutter
- name: n4
  model: pybullet/random_urdfs/740
  on: pick_table
  xy: [0.4424, -0.5341]
  yaw: 2.9519
  role: clutter
- name: p1
  model: pybullet/random_urdfs/792
  on: place_table
  xy: [0.6402, 0.374]
  yaw: 2.0677
  role: clutter
- name: p2
  model: ycb/mustard_bottle
  on: place_table
  xy: [0.7456, 0.4814]
  yaw: -2.0847
  role: clutter
- name: p3
  model: pybullet/random_urdfs/072
  on: place_table
  xy: [0.5282, 0.4864]
  yaw: -2.2544
  role: clutter
- name: p4
  model: ycb/mug
  on: place_table
  xy: [0.5293, 0.2856]
  yaw: -0.3244
  role: clutter
- name: p5
  model: ycb/tumbler
  on: place_table
  xy: [0.6902, 0.2595]
  yaw: -0.2441
  role: clutter
- name: p6
  model: pybullet/random_urdfs/347
  on: place_table
  xy: [0.8749, 0.5035]
  yaw: 1.9601
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 1.1, 0.15, 0.75]
  cluster: [p1, p2, p3, p4, p5, p6]
cameras: default
index: 29
