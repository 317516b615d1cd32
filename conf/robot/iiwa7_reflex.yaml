# KUKA LBR iiwa 7 R800 with the Reflex-like hand (jointpnp_cli/assets/iiwa7_reflex.urdf).
defaults:
  - base_robot
  - _self_

home: [0.0, 0.35, 0.0, -1.4, 0.0, 1.1, 0.0]
