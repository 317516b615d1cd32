"""Grasp model, training and simulated grasp-data settings (schemas for ``jointpnp_cli.config``)."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class GraspModelConfig:
    """Architecture of the voxel grasp classifier + MDN prior (``grasp/model.py``) and the grasp cost weight."""

    channels: list[int] = field(default_factory=lambda: [16, 32, 32])  # encoder conv widths, each stride 2
    feature_dim: int = 128  # voxel encoding size
    object_hidden: int = 128  # object branch of the classifier (encoding ‖ dims)
    grasp_hidden: int = 64  # grasp branch of the classifier
    head_hidden: int = 128  # joint head of the classifier
    prior_hidden: int = 128  # MDN trunk
    components: int = 2  # MDN components (top and side modes)
    dropout: float = 0.1
    w_prior: float = 0.5  # grasp cost = −log F − w_prior · log MDN
    checkpoint: str = "checkpoints/grasp_voxel.pt"  # relative to the repository root unless absolute


@dataclass
class GraspQuickConfig:
    """`pnp train-grasp --quick`: a tiny model and short schedules, for tests (minutes, not hours)."""

    channels: list[int] = field(default_factory=lambda: [4, 8, 8])
    feature_dim: int = 32
    hidden: int = 32  # every MLP width
    epochs: int = 3
    prior_epochs: int = 10
    check_views: int = 1
    check_samples: int = 4
    check_maxiter: int = 10
    data: dict[str, int] = field(  # grasp.data overrides: a few objects, one pose each, a few grasps
        default_factory=lambda: {
            "poses": 1,
            "grasps_per_pose": 6,
            "train_urdfs": 1,
            "train_primitives": 2,
            "val_urdfs": 1,
            "val_primitives": 1,
            "test_urdfs": 0,
            "test_suite_urdfs": 0,
        }
    )
    test_objects: int = 2  # only the first few test-split objects get data (the split always has the built-ins)


@dataclass
class GraspTrainConfig:
    """Training and evaluation of the grasp model (``grasp/train.py``)."""

    seed: int = 0
    threads: int = 0  # torch CPU threads (0: torch's default); 1 is far faster while other jobs load the cores
    epochs: int = 60  # classifier epochs (one epoch: every training view once, all its grasps)
    lr: float = 2.0e-3
    lr_decay_at: list[float] = field(default_factory=lambda: [0.6, 0.85])  # fractions of epochs: lr × 0.1
    weight_decay: float = 1.0e-4
    views_per_batch: int = 8  # each view is encoded once per step for all of its grasps
    class_weight: str = "balanced"  # balanced | none (BCE weights from the training label counts)
    augment: bool = True  # the 8 symmetries of the object box about z, applied to voxels, dims and grasps
    prior_epochs: int = 150  # MDN epochs on the (frozen) encodings of the successful training grasps
    prior_lr: float = 3.0e-3
    prior_batch: int = 256
    check_views: int = 60  # physics check: held-out object poses, one optimised + one heuristic grasp each
    check_samples: int = 16  # MDN samples refined by L-BFGS-B per pose
    check_maxiter: int = 100  # L-BFGS-B iterations (all samples of a pose in one batched solve)
    quick: GraspQuickConfig = field(default_factory=GraspQuickConfig)


@dataclass
class GraspDataConfig:
    """Simulated grasp data (``grasp/data.py``, ``grasp/sampler.py``, ``grasp/trial.py``); m, s, rad.

    Objects: ``grasp.splits.object_splits`` (train / val / test, disjoint by object, deterministic); each object
    rests in ``poses`` random poses on the pick table, each pose gets ``grasps_per_pose`` heuristic grasps.
    """

    out_dir: str = "data/grasps"  # relative to the repository root unless absolute; one folder per split
    seed: int = 0
    train_urdfs: int = 46  # pybullet_data random_urdfs in the training split (never the suites' clutter)
    train_primitives: int = 20  # procedural boxes / cylinders in the training split
    val_urdfs: int = 6
    val_primitives: int = 4
    test_urdfs: int = 3  # plus test_suite_urdfs of the suites' clutter blobs and the suites' pick built-ins
    test_suite_urdfs: int = 2
    poses: int = 6  # resting poses per training object
    eval_poses: int = 2  # resting poses per validation / test object
    grasps_per_pose: int = 24  # one shard per (object, pose) holds this many trials
    workers: int = 2
    solver_iterations: int = 150  # as in execution (sim.physics); a pilot gave the same labels at 100 (64 vs 65 %)
    pose_attempts: int = 4  # drops tried per pose before the pose is skipped (fell off, never at rest)
    drop_settle_s: float = 2.0  # simulated seconds for a dropped object to come to rest
    pick_radius: list[float] = field(default_factory=lambda: [0.45, 0.65])  # object distance from the robot base
    # sampler (Lu et al.'s heuristic: top face + the two side faces toward the robot)
    top_fraction: float = 0.5  # share of top-face grasps (when side grasps are possible)
    standoff_top: float = 0.07  # palm gap above the top face (pilot-tuned; Lu's Allegro used 0.10)
    standoff_side: float = 0.04  # palm gap from a side face (Lu: 0.07)
    standoff_std: float = 0.03  # Gaussian σ on the gap (Lu: 0.03)
    standoff_min: float = 0.003
    standoff_max: float = 0.09
    short_height: float = 0.09  # objects lower than this get the top gap short_reach − height (fingertips)
    short_reach: float = 0.105
    short_std: float = 0.015  # σ of the gap for short objects
    position_noise: float = 0.03  # σ of the grasp point in the face plane
    roll_noise: float = 0.4  # σ of the rotation about the approach axis (palm x)
    tilt_noise: float = 0.2  # σ of the rotations about palm y and z
    narrow_axis_prob: float = 0.5  # top grasps: close across the narrower horizontal side with this probability
    preshape_mode_prob: float = 0.5  # draw the preshape near 0 or π/2 (else uniform on [0, π/2])
    preshape_mode_std: float = 0.1
    side_clearance: float = 0.005  # side grasps: the shell at least this far above the table
    side_height_spread: float = 0.25  # side grasp height: face centre + U(±spread) × object height
    table_margin: float = 0.02  # the palm never below table + this
    # trial (approach, close, lift, shake, transport, label)
    approach_distance: float = 0.10  # pre-grasp back along palm −x
    approach_s: float = 0.5
    approach_tolerance: float = 0.01  # palm farther than this from the grasp pose after the approach: blocked
    close_s: float = 1.0
    lift_height: float = 0.15
    lift_s: float = 0.6
    shake_amplitude: float = 0.01  # world x then z sinusoid, one period each (peak 3.6 m/s² at 3 Hz)
    shake_hz: float = 3.0
    hold_s: float = 0.2
    # transport like the arm's transfer: a min-jerk turn about the base axis (0.8 rad in 2 s at r ≈ 0.55 m:
    # peak 0.41 m/s, 0.63 m/s², 0.75 rad/s about the vertical), then a hold
    transport_yaw: float = 0.8  # rad
    transport_s: float = 2.0
    transport_tilt_deg: float = 10.0  # the object may turn in the hand by less than this (since the close)
    success_lift: float = 0.05  # the object raised at least this much ...
    min_finger_contacts: int = 2  # ... and touched by at least this many finger links at the end


@dataclass
class GraspConfigGroup:
    model: GraspModelConfig = field(default_factory=GraspModelConfig)
    train: GraspTrainConfig = field(default_factory=GraspTrainConfig)
    data: GraspDataConfig = field(default_factory=GraspDataConfig)
