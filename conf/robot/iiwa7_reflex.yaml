# KUKA LBR iiwa 7 R800 with the Reflex-like hand (jointpnp_cli/assets/iiwa7_reflex.urdf).
defaults:
  - base_robot
  - _self_

# home: the schema's default (jointpnp_cli/config/schema/sim.py RobotConfig.home)
