name: unreachable_target_009
suite: unreachable_target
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
  model: ycb/coffee_can
  on: pick_table
  xy: [0.3919, -0.4681]
  yaw: -0.7172
  role: pick
- name: c1
  model: ycb/chips_can
  on: place_table
  xy: [0.8074, 0.6299]
  yaw: -0.7444
  role: clutter
- name: c2
  model: ycb/pudding_box
  on: place_table
  xy: [0.5696, 0.5691]
  yaw: 2.6637
  role: clutter
- name: c3
  model: ycb/soup_can
  on: place_table
  xy: [0.3702, 0.5374]
  yaw: 2.2992
  role: clutter
- name: c4
  model: ycb/tumbler
  on: place_table
  xy: [0.8634, 0.463]
  yaw: 0.1636
  role: clutter
task:
  cost: target
  alpha: 1.0
  target:
    xy: [1.1, 0.75]
    yaw: 0.0
  region: place_table
cameras: default
index: 9
