"""The robot as data: ``conf/robot/<name>.yaml`` (:class:`~jointpnp_cli.config.RobotConfig`, names only) and the
robot's URDF (limits, velocities, efforts) → one frozen :class:`RobotSpec` per robot.

The decision vector of the planner (DESIGN §4) is ``q_place`` (arm dof), ``q_grasp`` (arm dof) and the preshape
(one angle when the hand has preshape joints, none for a parallel gripper): :attr:`RobotSpec.n_x`.
"""

from __future__ import annotations

import copy
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet_data

from jointpnp_cli.config import RobotConfig
from jointpnp_cli.config.robots import DEFAULT_ROBOT, robot_config
from jointpnp_cli.config.schema.sim import HandControlConfig
from jointpnp_cli.errors import InputError, Problem
from jointpnp_cli.geometry import make_transform, quat_from_euler
from jointpnp_cli.robot.derived import derive_urdfs

PACKAGE_DIR = Path(__file__).resolve().parents[1]
HAND_GEOMETRIES = ("urdf", "reflex")  # robot.hand.geometry: see robot/hand_model.py
PYBULLET_DATA = "pybullet_data/"  # a URDF path with this prefix lies in PyBullet's data folder


@dataclass(frozen=True)
class Joint:
    """A movable joint of the URDF: rad (or m for a prismatic one), rad/s (m/s), N·m (N)."""

    name: str
    lower: float
    upper: float
    velocity: float
    effort: float


@dataclass(frozen=True, eq=False)
class HandSpec:
    """The hand's joints by role: ``preshape`` (driven together by one angle), ``closing`` (actuated),
    ``passive`` (springs, mimics); from the URDF: ``links`` (every link below the flange) and ``fingers`` (per
    closing joint, the links it moves); ``control``: how they are driven (a copy of the config's)."""

    preshape: tuple[Joint, ...]
    closing: tuple[Joint, ...]
    passive: tuple[Joint, ...]
    links: tuple[str, ...]
    fingers: tuple[tuple[str, ...], ...]
    control: HandControlConfig
    geometry: str = "urdf"

    @property
    def joints(self) -> tuple[str, ...]:
        return tuple(j.name for j in (*self.preshape, *self.closing, *self.passive))

    def names(self, role: str) -> tuple[str, ...]:
        """Joint names of one role: ``preshape``, ``closing`` or ``passive``."""
        return tuple(j.name for j in getattr(self, role))

    @property
    def finger_links(self) -> tuple[str, ...]:
        return tuple(link for finger in self.fingers for link in finger)

    @property
    def n_preshape(self) -> int:
        """Entries of the decision vector for the preshape: 1 with preshape joints, else 0."""
        return 1 if self.preshape else 0

    @property
    def preshape_range(self) -> tuple[float, float]:
        """The range of the preshape angle (that of the first preshape joint; (0, 0) without any)."""
        return (self.preshape[0].lower, self.preshape[0].upper) if self.preshape else (0.0, 0.0)


@dataclass(frozen=True, eq=False)
class RobotSpec:
    """One robot: its URDFs, its arm's joints (base to flange) with their limits, the named frames, its hand, the
    link pairs the motion checker ignores, its home and the offset it is stowed at while the cameras sense.
    Compared and hashed by identity: :func:`robot_spec` makes one per distinct config."""

    name: str
    urdf: Path
    hand_urdf: Path
    arm: tuple[Joint, ...]
    arm_links: tuple[str, ...]  # the link each arm joint moves, base to flange side
    base_link: str
    flange_link: str
    grasp_link: str
    hand: HandSpec
    self_collision_exclusions: tuple[tuple[str, str], ...]
    home: tuple[float, ...]
    stow_offset: tuple[float, float, float]

    @property
    def arm_joints(self) -> tuple[str, ...]:
        return tuple(j.name for j in self.arm)

    @property
    def n_arm(self) -> int:
        return len(self.arm)

    @property
    def n_x(self) -> int:
        """Size of the planner's decision vector: q_place, q_grasp, preshape."""
        return 2 * self.n_arm + self.hand.n_preshape

    @property
    def lower(self) -> tuple[float, ...]:
        return tuple(j.lower for j in self.arm)

    @property
    def upper(self) -> tuple[float, ...]:
        return tuple(j.upper for j in self.arm)

    @property
    def velocity(self) -> tuple[float, ...]:
        return tuple(j.velocity for j in self.arm)

    @property
    def effort(self) -> tuple[float, ...]:
        return tuple(j.effort for j in self.arm)


_SPECS: dict[str, RobotSpec] = {}


def robot_spec(cfg: RobotConfig) -> RobotSpec:
    """The :class:`RobotSpec` of a robot config (an :class:`InputError` naming the field for a URDF that is not
    there or lacks a named joint or link, or a home of the wrong length); one per distinct config."""
    key = repr(cfg)
    if key not in _SPECS:
        _SPECS[key] = _spec(cfg)
    return _SPECS[key]


def _spec(cfg: RobotConfig) -> RobotSpec:
    source = f"conf/robot/{cfg.name}.yaml"
    arm_path, hand_path = _urdfs(cfg, source)
    joints, links = urdf_joints(arm_path), urdf_links(arm_path)
    roles = cfg.hand.preshape + cfg.hand.closing + cfg.hand.passive
    problems = [
        Problem(source, f"robot.{field}", f"a joint of {arm_path.name}", n)
        for field, names in (("arm_joints", cfg.arm_joints), ("hand", roles))
        for n in names
        if n not in joints
    ]
    exclusions = tuple((str(a), str(b)) for a, b in cfg.self_collision_exclusions)
    named_links = (cfg.base_link, cfg.flange_link, cfg.grasp_link, *(n for pair in exclusions for n in pair))
    problems += [Problem(source, "robot links", f"a link of {arm_path.name}", n) for n in named_links if n not in links]
    if len(cfg.home) != len(cfg.arm_joints):
        problems.append(Problem(source, "robot.home", f"{len(cfg.arm_joints)} angles, one per arm joint",
                                str(list(cfg.home))))  # fmt: skip
    if cfg.hand.geometry not in HAND_GEOMETRIES:
        problems.append(Problem(source, "robot.hand.geometry", " or ".join(HAND_GEOMETRIES), cfg.hand.geometry))
    if problems:
        raise InputError(problems)
    tree = urdf_tree(arm_path)
    hand = HandSpec(
        preshape=tuple(joints[n] for n in cfg.hand.preshape), closing=tuple(joints[n] for n in cfg.hand.closing),
        passive=tuple(joints[n] for n in cfg.hand.passive), links=below(tree, cfg.flange_link),
        fingers=tuple((tree.child[n], *below(tree, tree.child[n])) for n in cfg.hand.closing),
        control=copy.deepcopy(cfg.hand.control), geometry=cfg.hand.geometry,
    )  # fmt: skip
    stow = tuple(float(v) for v in cfg.stow_offset)
    return RobotSpec(
        cfg.name, arm_path, hand_path, tuple(joints[n] for n in cfg.arm_joints),
        tuple(tree.child[n] for n in cfg.arm_joints), cfg.base_link, cfg.flange_link, cfg.grasp_link, hand,
        exclusions, tuple(float(v) for v in cfg.home), (stow[0], stow[1], stow[2]),
    )  # fmt: skip


def load_robot(name: str = DEFAULT_ROBOT) -> RobotSpec:
    """The spec of ``conf/robot/<name>.yaml``."""
    return robot_spec(robot_config(name))


def _urdfs(cfg: RobotConfig, source: str) -> tuple[Path, Path]:
    """The arm and hand URDFs PyBullet loads: as named, or derived (:mod:`jointpnp_cli.robot.derived`) where the
    config adds a grasp frame or names no hand URDF."""
    arm = _path(cfg.urdf, source, "robot.urdf")
    hand = _path(cfg.hand_urdf, source, "robot.hand_urdf") if cfg.hand_urdf else None
    frame = cfg.grasp_frame if cfg.grasp_frame.parent else None
    if hand is not None and frame is None:
        return arm, hand
    for field, link in (("robot.flange_link", cfg.flange_link), ("robot.grasp_frame.parent", cfg.grasp_frame.parent)):
        if link and link not in urdf_links(arm):
            raise InputError.single(source, field, f"a link of {arm.name}", link)
    derived_arm, derived_hand = derive_urdfs(cfg.name, arm, frame, cfg.flange_link)
    return derived_arm, hand or derived_hand


def _path(value: str, source: str, field: str) -> Path:
    """A URDF path: absolute, ``pybullet_data/…`` (PyBullet's data folder) or relative to the package."""
    if value.startswith(PYBULLET_DATA):
        path = Path(pybullet_data.getDataPath()) / value.removeprefix(PYBULLET_DATA)
    else:
        path = Path(value) if Path(value).is_absolute() else PACKAGE_DIR / value
    if not path.is_file():
        raise InputError.single(source, field, "a URDF file (absolute, pybullet_data/…, or relative to the package)",
                                str(path))  # fmt: skip
    return path


def urdf_joints(path: Path) -> dict[str, Joint]:
    """The movable joints of a URDF with their ``<limit>`` (a joint without one: unbounded, no velocity or effort
    limit)."""
    out = {}
    for j in ET.parse(path).getroot().iter("joint"):
        if j.get("type") in ("fixed", "floating", "planar"):
            continue
        lim = j.find("limit")
        attrs = {} if lim is None else lim.attrib
        value = {k: float(attrs.get(k, d)) for k, d in (("lower", "-inf"), ("upper", "inf"), ("velocity", "inf"),
                                                        ("effort", "inf"))}  # fmt: skip
        name = str(j.get("name"))
        out[name] = Joint(name, **value)
    return out


def urdf_motions(path: Path) -> dict[str, tuple[str, np.ndarray]]:
    """Every movable joint's type (``revolute``, ``continuous``, ``prismatic``) and unit axis in its frame."""
    out = {}
    for j in ET.parse(path).getroot().iter("joint"):
        if j.get("type") in ("revolute", "continuous", "prismatic"):
            axis = j.find("axis")
            v = np.array(_floats(axis.get("xyz", "1 0 0") if axis is not None else "1 0 0"))
            out[str(j.get("name"))] = (str(j.get("type")), v / np.linalg.norm(v))
    return out


def urdf_links(path: Path) -> set[str]:
    return {str(link.get("name")) for link in ET.parse(path).getroot().iter("link")}


@dataclass(frozen=True)
class LinkTree:
    """A URDF's joint tree: ``child`` and ``parent`` link of every joint (by joint name), in file order."""

    child: dict[str, str]
    parent: dict[str, str]


def urdf_tree(path: Path) -> LinkTree:
    child, parent = {}, {}
    for j in ET.parse(path).getroot().iter("joint"):
        name, c, p = str(j.get("name")), j.find("child"), j.find("parent")
        if c is not None and p is not None:
            child[name], parent[name] = str(c.get("link")), str(p.get("link"))
    return LinkTree(child, parent)


def link_frames(path: Path) -> dict[str, np.ndarray]:
    """Every link frame (4, 4) of a URDF in its root link's frame with every joint at 0 (float64, from the joint
    origins)."""
    root = ET.parse(path).getroot()
    tree, origins = urdf_tree(path), {}
    for j in root.iter("joint"):
        o = j.find("origin")
        xyz, rpy = (_floats(o.get(k, "0 0 0") if o is not None else "0 0 0") for k in ("xyz", "rpy"))
        origins[str(j.get("name"))] = make_transform(xyz, quat_from_euler(*rpy))
    top = next(str(link.get("name")) for link in root.iter("link") if link.get("name") not in tree.child.values())
    frames = {top: np.eye(4)}
    for joint, child in tree.child.items():  # file order: a parent before its children
        if tree.parent[joint] in frames:
            frames[child] = frames[tree.parent[joint]] @ origins[joint]
    return frames


def root_inertial_origin(path: Path) -> np.ndarray:
    """The root link's centre of mass in its frame (3,): PyBullet's base frame sits there."""
    root = ET.parse(path).getroot()
    children = {str(c.get("link")) for c in root.iter("child")}
    top = next(link for link in root.iter("link") if link.get("name") not in children)
    origin = top.find("inertial/origin")
    return np.array(_floats(origin.get("xyz", "0 0 0") if origin is not None else "0 0 0"))


def _floats(text: str) -> list[float]:
    return [float(v) for v in text.split()]


def zero_pose_points(spec: RobotSpec) -> tuple[np.ndarray, np.ndarray]:
    """World positions at q = 0 of the arm joints' origins (on their axes) ``(dof, 3)`` and of the flange ``(3,)``
    (the base link is the world frame)."""
    frames = link_frames(spec.urdf)
    return np.array([frames[link][:3, 3] for link in spec.arm_links]), frames[spec.flange_link][:3, 3]


def below(tree: LinkTree, link: str) -> tuple[str, ...]:
    """Every link under ``link`` in ``tree`` (its subtree without it), in file order."""
    found = {link}
    for joint, parent in tree.parent.items():  # file order: a parent appears before its children
        if parent in found:
            found.add(tree.child[joint])
    return tuple(c for c in tree.child.values() if c in found and c != link)
