seed: 0
device: auto
sim:
  gui: false
  camera:
    width: 320
    height: 240
    fov_deg: 55.0
    near: 0.05
    far: 4.0
    depth_noise_std: 0.0
    per_table: 3
    distance: 0.9
    height_above: 0.75
    arc_deg: 120.0
    renderer: tiny
  render:
    width: 640
    height: 480
    fov_deg: 50.0
    eye:
    - 1.9
    - -1.35
    - 1.55
    target:
    - 0.5
    - 0.0
    - 0.1
    point_size: 1.5
  physics:
    time_step: 0.004166666666666667
    solver_iterations: 150
    free_solver_iterations: 50
    gravity: -9.81
    object_friction: 1.5
    hand_friction: 1.5
    spinning_friction: 0.03
    contact_stiffness: 30000.0
    contact_damping: 100.0
    table_friction: 0.5
    settle_s: 1.0
    rest_speed: 0.01
    sleeping: true
perception:
  voxel_dim: 32
  voxel_fill: 26
  downsample: 0.003
  min_points: 30
  frame_yaw: min_area
  outlier_std_ratio: 0.0
sdf:
  resolution: 0.004
  truncation: 0.15
  method: brushfire
  padding: 0.15
  fill_unseen: true
  close_voxels: 1
  clip_at_table: true
  device: auto
robot:
  name: iiwa7_reflex
  urdf: assets/iiwa7_reflex.urdf
  hand_urdf: assets/reflex_hand.urdf
  grasp_frame:
    name: palm
    parent: ''
    xyz:
    - 0.0
    - 0.0
    - 0.0
    rpy:
    - 0.0
    - 0.0
    - 0.0
  arm_joints:
  - iiwa_joint_1
  - iiwa_joint_2
  - iiwa_joint_3
  - iiwa_joint_4
  - iiwa_joint_5
  - iiwa_joint_6
  - iiwa_joint_7
  base_link: iiwa_link_0
  flange_link: flange
  grasp_link: palm
  hand:
    preshape:
    - preshape_1
    - preshape_2
    closing:
    - proximal_1
    - proximal_2
    - proximal_3
    passive:
    - distal_1
    - distal_2
    - distal_3
    geometry: reflex
    control:
      preshape_force: 5.0
      close_target: 2.0
      close_force: 2.0
      close_velocity: 2.0
      open_target: 0.0
      open_force: 2.0
      open_velocity: 1.0
      relax_force: 0.1
      release_angle: 0.5
      release_velocity: 0.3
      passive_friction: 0.003
      passive_spring: 0.05
      mount_force: 300.0
  self_collision_exclusions:
  - - iiwa_link_5
    - iiwa_link_7
  home:
  - 0.0
  - 0.35
  - 0.0
  - -1.4
  - 0.0
  - 1.1
  - 0.0
  stow_offset:
  - 0.0
  - 0.0
  - -5.0
  grasp_checkpoint: checkpoints/grasp_voxel.pt
scenes:
  seed: 2024
  benchmark_scenes: 100
  unreachable_target:
    n_scenes: 30
    clutter_levels:
    - 4
    - 5
    - 7
    pick_radius:
    - 0.45
    - 0.65
    clutter_band:
    - 0.65
    - 1.05
    clutter_gap:
    - 0.08
    - 0.2
  clutter_pack:
    n_scenes: 16
    pick_neighbours:
    - 3
    - 5
    neighbour_gap:
    - 0.03
    - 0.08
    cluster_size:
    - 3
    - 6
    cluster_gap:
    - 0.02
    - 0.05
  inline:
    n_scenes: 5
    n_objects: 4
  stack:
    n_scenes: 5
    n_objects: 5
grasp:
  model:
    channels:
    - 16
    - 32
    - 32
    feature_dim: 128
    object_hidden: 128
    grasp_hidden: 64
    head_hidden: 128
    prior_hidden: 128
    components: 2
    dropout: 0.1
    w_prior: 0.5
    checkpoint: checkpoints/grasp_voxel.pt
  train:
    seed: 0
    threads: 0
    epochs: 60
    lr: 0.002
    lr_decay_at:
    - 0.6
    - 0.85
    weight_decay: 0.0001
    views_per_batch: 8
    class_weight: balanced
    augment: true
    prior_epochs: 150
    prior_lr: 0.003
    prior_batch: 256
    check_views: 60
    check_samples: 16
    check_maxiter: 100
    quick:
      channels:
      - 4
      - 8
      - 8
      feature_dim: 32
      hidden: 32
      epochs: 3
      prior_epochs: 10
      check_views: 1
      check_samples: 4
      check_maxiter: 10
      data:
        poses: 1
        grasps_per_pose: 6
        train_urdfs: 1
        train_primitives: 2
        val_urdfs: 1
        val_primitives: 1
        test_urdfs: 0
        test_suite_urdfs: 0
      test_objects: 2
  data:
    out_dir: data/grasps/iiwa7_reflex
    seed: 0
    train_urdfs: 46
    train_primitives: 20
    val_urdfs: 6
    val_primitives: 4
    test_urdfs: 3
    test_suite_urdfs: 2
    poses: 6
    eval_poses: 2
    grasps_per_pose: 24
    workers: 2
    solver_iterations: 150
    pose_attempts: 4
    drop_settle_s: 2.0
    pick_radius:
    - 0.45
    - 0.65
    top_fraction: 0.5
    standoff_top: 0.07
    standoff_side: 0.04
    standoff_std: 0.03
    standoff_min: 0.003
    standoff_max: 0.09
    short_height: 0.09
    short_reach: 0.105
    short_std: 0.015
    position_noise: 0.03
    roll_noise: 0.4
    tilt_noise: 0.2
    narrow_axis_prob: 0.5
    preshape_mode_prob: 0.5
    preshape_mode_std: 0.1
    side_clearance: 0.005
    side_height_spread: 0.25
    table_margin: 0.02
    approach_distance: 0.1
    approach_s: 0.5
    approach_tolerance: 0.01
    close_s: 1.0
    lift_height: 0.15
    lift_s: 0.6
    shake_amplitude: 0.01
    shake_hz: 3.0
    hold_s: 0.2
    transport_yaw: 0.8
    transport_s: 2.0
    transport_tilt_deg: 10.0
    success_lift: 0.05
    min_finger_contacts: 2
planning:
  solver:
    outer_iters: 40
    inner_iters: 50
    mu0: 1000.0
    rho: 10.0
    shrink: 0.25
    mu_max: 100000000.0
    lambda_max: 100000000.0
    tol: 0.001
    ftol: 0.1
    xtol: 0.001
    stall_iters: 3
    inner_gtol: 1.0e-05
    inner_ftol: 0.0003
    memory: 20
    prune_margin: 0.03
    batched: true
  method: joint
  w_grasp: 1.0
  w_place: 10.0
  w_joint_reg: 0.0
  object_clearance: 0.015
  hand_clearance: 0.025
  release_clearance: 0.01
  release_samples: 2
  palm_clearance: 0.02
  finger_clearance: 0.0
  clutter_clearance: 0.01
  table_clearance: 0.01
  finger_table_clearance: -0.02
  rest_band: 0.02
  upright_tol_deg: 2.0
  stack_tol: 0.01
  temperature: 0.003
  joint_margin: 0.05
  object_points: 160
  object_spacing: 0.015
  palm_spacing: 0.03
  shell_spacing: 0.04
  finger_spacing: 0.02
  grasp_samples: 64
  n_inits: 6
  place_candidates: 24
  yaws: 8
  prior_cell: 0.01
  prior_height: 0.5
  prior_free_sd: 0.01
  prior_separation: 0.03
  ik_seeds: 6
  sampling_n: 450
  sampling_grasps: 30
  sampling_refine: 3
  sampling_trust: 0.15
  seed_offset: 0
  threads: 1
motion:
  planner: RRTConnect
  max_checks: 60000
  constrained_max_checks: 15000
  simplify_checks: 3000
  quick_checks: 3000
  time_limit: 120.0
  check_resolution: 0.002
  recheck_step: 0.01
  margin: 0.005
  orientation_tol: 0.2
  constrained: true
  constrained_planner: BKPIECE1
  constrained_delta: 0.1
  search_clearance: 0.01
  pregrasp_offset: 0.1
  lift: 0.12
  preplace_offset: 0.1
  retract: 0.1
  straight_step: 0.005
  place_touch: 0.005
  release_reach: 0.05
  seed: 0
execution:
  joint_speed: 0.6
  free_joint_speed: 0.8
  straight_speed: 0.05
  arm_force_scale: 1.0
  position_gain: 0.3
  velocity_gain: 1.0
  touchdown: 0.03
  touchdown_speed: 0.02
  close_s: 1.2
  relax_s: 0.3
  open_s: 1.2
  settle_s: 1.0
  hold_s: 0.3
  check_every: 12
  lost_slip: 0.03
  blocked_tol: 0.05
  explosion_speed: 5.0
outcome:
  lift_min: 0.05
  tilt_max_deg: 20.0
  knocked_tilt_deg: 20.0
  knocked_shift: 0.05
  region_margin: 0.0
  height_tol: 0.02
pipeline:
  motion_retries: 3
  in_hand_check: true
  in_hand_tol_deg: 3.0
  in_hand_tol_m: 0.005
  in_hand_replace: true
  in_hand_checks: 2
  pictures: final
  video: failures
  video_fps: 5.0
  video_width: 320
  video_height: 240
