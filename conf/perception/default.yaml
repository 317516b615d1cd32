# Segmented partial clouds and the 32³ voxel grid of the pick object.
defaults:
  - base_perception
  - _self_

voxel_dim: 32
voxel_fill: 26
downsample: 0.003
