# jointpnp configuration root. Every value is checked against the schemas in jointpnp_cli/config.py.
# Override anything on the command line:  pnp render scene.yaml sim.camera.width=640
defaults:
  - base_config
  - sim: default
  - perception: default
  - robot: iiwa7_reflex
  - scenes: default
  - _self_

seed: 0
device: auto     # auto | cpu | cuda | cuda:N

grasp:  # a grasp model and its data belong to one robot's hand
  model:
    checkpoint: ${robot.grasp_checkpoint}
  data:
    out_dir: data/grasps/${robot.name}
