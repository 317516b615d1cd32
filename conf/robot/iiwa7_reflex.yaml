# KUKA LBR iiwa 7 R800 with the Reflex-like hand (jointpnp_cli/assets/iiwa7_reflex.urdf, written by
# jointpnp_cli/robot/urdf.py). Joint limits, velocities and efforts are read from the URDF.
defaults:
  - base_robot
  - _self_

name: iiwa7_reflex
urdf: assets/iiwa7_reflex.urdf
hand_urdf: assets/reflex_hand.urdf
arm_joints: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4, iiwa_joint_5, iiwa_joint_6, iiwa_joint_7]
base_link: iiwa_link_0
flange_link: flange
grasp_link: palm
hand:
  preshape: [preshape_1, preshape_2]  # fingers 1 and 2 swivel together: 0 parallel (power), pi/2 facing (pinch)
  closing: [proximal_1, proximal_2, proximal_3]
  passive: [distal_1, distal_2, distal_3]  # weak springs in the sim
  geometry: reflex  # the planner's hand model of jointpnp_cli/robot/hand_geometry.py (swivel fingers)
# links 5 and 7: their cylinders overlap at |J6| > 2.0 rad, while the real arm bends J6 to its 120 degree limit
self_collision_exclusions: [[iiwa_link_5, iiwa_link_7]]
home: [0.0, 0.35, 0.0, -1.4, 0.0, 1.1, 0.0]  # palm about 17 degrees off straight down
