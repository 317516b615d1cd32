# Franka Emika Panda with its parallel gripper, from PyBullet's data folder (franka_panda/panda.urdf), on the
# iiwa's base (the world origin), so every suite's scenes are valid for it. Joint limits, velocities and efforts
# are read from the URDF. The URDF's grasp target has z as the approach; the palm frame of DESIGN §3 (+x the
# approach, +z across the fingers) is added to a derived copy (jointpnp_cli/robot/derived.py), on the hand's palm
# face (z = 0.066 m in panda_hand, where the fingers come out; the fingertips reach 0.046 m beyond it).
defaults:
  - base_robot
  - _self_

name: panda
urdf: pybullet_data/franka_panda/panda.urdf
grasp_frame:
  name: palm
  parent: panda_hand
  xyz: [0.0, 0.0, 0.066]
  rpy: [-1.5707963267948966, -1.5707963267948966, 0.0]  # columns: palm x = hand z, palm y = hand x, palm z = hand y
arm_joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
base_link: panda_link0
flange_link: panda_link8
grasp_link: palm
hand:
  closing: [panda_finger_joint1, panda_finger_joint2]  # prismatic, 0 closed … 0.04 m open each (width 0 … 0.08 m)
  control:
    close_target: 0.0  # m
    close_force: 20.0  # N per finger (the URDF's effort limit)
    close_velocity: 0.05  # m/s
    open_target: 0.04  # m: fully open
    open_force: 20.0
    open_velocity: 0.05
    relax_force: 1.0  # N per finger while relaxing before opening
    release_angle: 0.01  # m: the first centimetre of the opening, slowly
    release_velocity: 0.01  # m/s
self_collision_exclusions: []
home: [0.0, -0.3, 0.0, -2.2, 0.0, 1.9, 0.785398163397]  # palm about 10 degrees off straight down
grasp_checkpoint: checkpoints/grasp_voxel_panda.pt
