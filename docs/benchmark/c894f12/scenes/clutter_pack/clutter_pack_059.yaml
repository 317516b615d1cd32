name: clutter_pack_059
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
  model: ycb/cracker_box
  on: pick_table
  xy: [0.474, -0.2975]
  yaw: 2.3942
  role: pick
- name: n1
  model: ycb/bleach_cleanser
  on: pick_table
  xy: [0.5338, -0.492]
  yaw: 0.8714
  role: clutter
- name: n2
  model: ycb/gelatin_box
  on: pick_table
  xy: [0.6115, -0.3761]
  yaw: 1.9191
  role: clutter
- name: n3
  model: ycb/tumbler
  on: pick_table
  xy: [0.3948, -0.4011]
  yaw: 2.418
  role: clutter
- name: p1
  model: ycb/sugar_box
  on: place_table
  xy: [0.4095, 0.5567]
  yaw: -0.5703
  role: clutter
- name: p2
  model: ycb/soup_can
  on: place_table
  xy: [0.501, 0.472]
  yaw: 0.9788
  role: clutter
- name: p3
  model: ycb/pitcher
  on: place_table
  xy: [0.4307, 0.3294]
  yaw: 0.41
  role: clutter
task:
  cost: pack
  alpha: 1.0
  region: place_table
  bounds: [0.3, 0.734, 0.15, 0.75]
  cluster: [p1, p2, p3]
cameras: default
index: 59
