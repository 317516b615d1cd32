"""Sensing, pictures, physics, perception, SDF and robot settings (schemas for ``jointpnp_cli.config``)."""

from __future__ import annotations

from dataclasses import dataclass, field

from omegaconf import MISSING


@dataclass
class CameraConfig:
    """Fixed depth cameras used for sensing (the `cameras: default` of a scene)."""

    width: int = 320
    height: int = 240
    fov_deg: float = 55.0
    near: float = 0.05
    far: float = 4.0
    depth_noise_std: float = 0.0  # m, Gaussian noise on metric depth
    per_table: int = 3  # default cameras around each table
    distance: float = 0.9  # m, horizontal distance of a default camera from its table's centre
    height_above: float = 0.75  # m, camera height above the table top
    arc_deg: float = 120.0  # default cameras of a table: azimuth arc, centred on the side away from the robot
    renderer: str = "tiny"  # tiny | opengl (EGL, headless)


@dataclass
class RenderConfig:
    """Pictures for people (`pnp render`, a trial's PNGs): 640 × 480 renders in 0.16 s, 960 × 720 in 0.37 s."""

    width: int = 640
    height: int = 480
    fov_deg: float = 50.0
    eye: list[float] = field(default_factory=lambda: [1.9, -1.35, 1.55])
    target: list[float] = field(default_factory=lambda: [0.5, 0.0, 0.1])
    point_size: float = 1.5


@dataclass
class PhysicsConfig:
    """PyBullet settings; defaults are the measured friction-grasp setting V4 of grasp-physics.md."""

    time_step: float = 1.0 / 240.0
    solver_iterations: int = 150
    free_solver_iterations: int = 50  # while the arm moves to the pregrasp (hand empty, nothing touched: only the
    # arm's motors to solve; they track as at 150, end error 1.6e-5 rad in the quickstart) — a third of its wall time
    gravity: float = -9.81
    object_friction: float = 1.5
    hand_friction: float = 1.5
    spinning_friction: float = 0.03  # torsional friction (m) of the soft pads: 0.005 let fingertip top grasps of tall
    # 0.5 kg boxes swing 15–20° in the hand during a transfer (they then fell over when released)
    # Bullet's friction cone, or (False) its pyramid approximation, which lets relaxed fingers give way: with grasp
    # data and model in it, the first 40 scenes of the paper suites (joint) placed 34 and 26 against 37 and 38,
    # quiet releases 9/37 and 17/32 (README, "Why the relaxed fingers do not let go")
    cone_friction: bool = True
    contact_stiffness: float = 3.0e4
    contact_damping: float = 100.0
    table_friction: float = 0.5
    settle_s: float = 1.0  # simulated seconds to let a new scene come to rest
    rest_speed: float = 0.01  # m/s: below this an object counts as at rest
    # resting objects sleep (Bullet's deactivation: an object slower than rest_speed for 2 s is not solved until
    # something awake touches it; execution wakes whatever comes within 5 cm of the robot, since the closing fingers
    # did not always touch a block asleep; at Bullet's own threshold, 0.22 m/s, a frictionless box sliding at 0.05 m/s
    # froze). In the default run at 0bf0339 (docs/benchmark/speed/0bf0339/) it cut execution, relative to the planning
    # time of the same plans, by 16 % on clutter_pack and 8 % on unreachable_target, placing as cf6155b did (issue 16)
    sleeping: bool = True


@dataclass
class SimConfig:
    gui: bool = False  # the trial's world in PyBullet's GUI window (falls back to headless without a display)
    camera: CameraConfig = field(default_factory=CameraConfig)
    render: RenderConfig = field(default_factory=RenderConfig)
    physics: PhysicsConfig = field(default_factory=PhysicsConfig)


@dataclass
class PerceptionConfig:
    voxel_dim: int = 32  # voxels per side of the grasp grid
    voxel_fill: int = 26  # the object's largest dimension spans this many voxels
    downsample: float = 0.003  # m, voxel size for cloud down-sampling (0: off)
    min_points: int = 30  # fewer points than this on the pick object is a sensing failure
    frame_yaw: str = "min_area"  # object-frame yaw: min_area (footprint rectangle, |yaw| ≤ π/4) | world (0)
    outlier_std_ratio: float = 0.0  # > 0: open3d statistical outlier removal with this std ratio (0: off)


@dataclass
class SDFConfig:
    """Discrete truncated SDF of the sensed scene, one grid per object in its own frame (``sdf.py``)."""

    resolution: float = 0.004  # m, voxel edge
    truncation: float = 0.15  # m, |sdf| is clipped here
    method: str = "brushfire"  # brushfire (torch, exact Euclidean inside the band) | edt (scipy, exact)
    padding: float = 0.15  # m of free margin around an object's occupied box (< truncation caps the band)
    fill_unseen: bool = True  # extrude the visible surface straight down to the supporting table
    close_voxels: int = 1  # morphological closing of the occupancy, radius in voxels (0: off)
    clip_at_table: bool = True  # the grid stops 2 voxels under the table top (the table plane covers below)
    device: str = "auto"  # auto | cpu | cuda | cuda:N


@dataclass
class HandControlConfig:
    """How :mod:`jointpnp_cli.sim.hand` drives the hand's joints by role; positions in rad (revolute) or m
    (prismatic), forces in N·m or N, speeds per second. Defaults: the Reflex-like hand's measured friction-grasp
    setting V4 (reference/grasp-physics.md §3.2). Closing moves a closing joint from ``open_target`` toward
    ``close_target`` (either direction)."""

    preshape_force: float = 5.0
    close_target: float = 2.0  # closing joints' target when closing (never reached on an object)
    close_force: float = 2.0  # per closing joint: the limit is what squeezes the object (1.0, with grasp data and
    # model in it: placed 30 and 30 of the paper suites' first 40 scenes, joint, against 37 and 38; README)
    close_velocity: float = 2.0
    open_target: float = 0.0  # the open hand (Reflex: fingers flat in the palm plane)
    open_force: float = 2.0
    open_velocity: float = 1.0
    relax_force: float = 0.1  # per closing joint while relaxing before opening
    release_angle: float = 0.5  # the first part of the opening, slowly, while the fingers leave the object
    release_velocity: float = 0.3  # over ``release_angle`` (1 rad/s set a 3° tilted box rocking at 0.08 m/s)
    passive_friction: float = 0.003  # the switched-off motor of a passive joint
    passive_spring: float = 0.05  # per unit of joint position: the spring pulling a passive joint back to 0
    # > 0: each passive joint's URDF limits are mechanical stops held by a motor of this force (N·m), in place of
    # Bullet's joint limit, which stops a joint's motion into the limit but never pushes it back: the grasp forces
    # fold a 0.01 kg distal 20–40° past its stop, and in clutter_pack_061 the folded distal, turning back as the
    # fingers open, pushes the object down with up to 40 N. Off: with 5 N·m the simulated grasps held 22 % instead of
    # 50 %, and the model retrained on them placed 29/40 and 26/40 of the paper suites' first scenes (joint)
    # against 37 and 38, quiet releases 9/32 and 12/28 (README, "Why the relaxed fingers do not let go")
    passive_stop_force: float = 0.0
    mount_force: float = 300.0  # N, the floating hand's fixed constraint


@dataclass
class HandJointsConfig:
    """The hand's joints by role (names in the robot's URDF) and how they are driven."""

    preshape: list[str] = field(default_factory=list)  # driven together by one angle; none for a parallel gripper
    closing: list[str] = field(default_factory=list)  # actuated: they close the hand
    passive: list[str] = field(default_factory=list)  # passive or coupled (springs, mimics)
    geometry: str = "urdf"  # planning geometry: urdf (from the collision shapes) | reflex (robot/hand_geometry.py)
    control: HandControlConfig = field(default_factory=HandControlConfig)


@dataclass
class GraspFrameConfig:
    """A grasp frame added to a URDF that lacks one (:mod:`jointpnp_cli.robot.derived`): link ``name`` fixed to
    link ``parent`` at ``xyz`` (m) and ``rpy`` (rad, URDF convention)."""

    name: str = "palm"
    parent: str = ""  # empty: the URDF already has the grasp link
    xyz: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])
    rpy: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0])


@dataclass
class RobotConfig:
    """A robot as data (``conf/robot/<name>.yaml`` → :class:`~jointpnp_cli.robot.spec.RobotSpec`): names only;
    limits, velocities and efforts come from the URDF. Paths are relative to the package or absolute."""

    name: str = MISSING
    urdf: str = MISSING  # the arm with its hand ("pybullet_data/…": in PyBullet's data folder)
    hand_urdf: str = ""  # the hand alone, rooted at its flange adapter (grasp data); empty: derived from urdf
    grasp_frame: GraspFrameConfig = field(default_factory=GraspFrameConfig)  # added to urdf when it has a parent
    arm_joints: list[str] = MISSING  # base to flange
    base_link: str = MISSING
    flange_link: str = MISSING
    grasp_link: str = MISSING  # the palm frame of DESIGN §3 (+x the approach)
    hand: HandJointsConfig = field(default_factory=HandJointsConfig)
    self_collision_exclusions: list[list[str]] = field(default_factory=list)  # link pairs the checker ignores
    home: list[float] = MISSING  # rad, one per arm joint
    stow_offset: list[float] = field(default_factory=lambda: [0.0, 0.0, -5.0])  # moved here while sensing
    grasp_checkpoint: str = "checkpoints/grasp_voxel.pt"  # its grasp model (conf/config.yaml: grasp.model.checkpoint)
