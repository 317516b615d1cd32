"""URDFs derived from a robot's own, for a robot given as data (``conf/robot/<name>.yaml``):

* the arm + hand URDF with the grasp frame of DESIGN §3 (``robot.grasp_frame``: +x the approach) added as a
  massless link on a fixed joint, and every mesh by absolute path (the file is written elsewhere);
* the hand alone (grasp data, :class:`~jointpnp_cli.sim.hand.FloatingHand`): the flange link and every link
  below it. When the flange link is massless (a frame, like the Panda's ``panda_link8``), the inertial of its
  first massive fixed child is moved up into it, expressed in the flange frame: the same rigid body, but a
  PyBullet base of mass 0 would be static.

Files are written once per content into ``assets/derived/`` of the package (the name carries a hash of the
content, so a changed source or grasp frame gets a new file and parallel workers never see a half-written one).
"""

from __future__ import annotations

import copy
import hashlib
import os
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from jointpnp_cli.config.schema.sim import GraspFrameConfig
from jointpnp_cli.geometry import make_transform, quat_from_euler

DERIVED_DIR = Path(__file__).resolve().parents[1] / "assets" / "derived"


def derive_urdfs(name: str, source: Path, grasp: GraspFrameConfig | None, flange_link: str) -> tuple[Path, Path]:
    """(arm + hand URDF with the grasp frame (None: none added), hand-alone URDF) derived from ``source``."""
    robot = ET.parse(source).getroot()
    _absolute_meshes(robot, source.parent)
    for collision in robot.iter("collision"):  # a <material> there is not URDF (pytorch-kinematics warns)
        for material in collision.findall("material"):
            collision.remove(material)
    if grasp is not None:
        _add_frame(robot, grasp)
    return _write(f"{name}", robot), _write(f"{name}_hand", hand_subtree(robot, flange_link))


def _absolute_meshes(robot: ET.Element, folder: Path) -> None:
    for mesh in robot.iter("mesh"):
        ref = str(mesh.get("filename", ""))
        rel = ref.removeprefix("package://")
        if not Path(rel).is_absolute():
            mesh.set("filename", str((folder / rel).resolve()))


def _origin(xyz: np.ndarray | list[float], rpy: np.ndarray | list[float]) -> ET.Element:
    return ET.Element("origin", xyz=" ".join(repr(float(v)) for v in xyz), rpy=" ".join(repr(float(v)) for v in rpy))


def _add_frame(robot: ET.Element, grasp: GraspFrameConfig) -> None:
    link = ET.SubElement(robot, "link", name=grasp.name)
    inertial = ET.SubElement(link, "inertial")
    inertial.append(_origin([0, 0, 0], [0, 0, 0]))
    ET.SubElement(inertial, "mass", value="0")
    ET.SubElement(inertial, "inertia", ixx="0", ixy="0", ixz="0", iyy="0", iyz="0", izz="0")
    joint = ET.SubElement(robot, "joint", name=f"{grasp.name}_joint", type="fixed")
    joint.append(_origin(grasp.xyz, grasp.rpy))
    ET.SubElement(joint, "parent", link=grasp.parent)
    ET.SubElement(joint, "child", link=grasp.name)


def hand_subtree(robot: ET.Element, flange_link: str) -> ET.Element:
    """The flange link and everything below it as a URDF of its own (see the module docstring)."""
    joints = [j for j in robot.iter("joint")]
    keep = {flange_link}
    changed = True  # file order need not be parent first: repeat until nothing is added
    while changed:
        changed = False
        for j in joints:
            parent, child = _end(j, "parent"), _end(j, "child")
            if parent in keep and child not in keep:
                keep.add(child)
                changed = True
    hand = ET.Element("robot", name=f"{robot.get('name', 'robot')}_hand")
    links = {str(link.get("name")): copy.deepcopy(link) for link in robot.iter("link") if link.get("name") in keep}
    hand.extend(links[n] for n in [str(x.get("name")) for x in robot.iter("link")] if n in links)
    hand.extend(copy.deepcopy(j) for j in joints if _end(j, "parent") in keep)
    _carry_mass_up(hand, flange_link)
    return hand


def _end(joint: ET.Element, tag: str) -> str:
    node = joint.find(tag)
    return "" if node is None else str(node.get("link"))


def _mass(link: ET.Element) -> float:
    node = link.find("inertial/mass")
    return 0.0 if node is None else float(node.get("value", "0"))


def _carry_mass_up(hand: ET.Element, root: str) -> None:
    """Move the inertial of the root's first massive fixed child into a massless root (position and inertia tensor
    in the root frame; no rotation, as PyBullet's base frame is the root's inertial frame)."""
    links = {str(link.get("name")): link for link in hand.iter("link")}
    if _mass(links[root]) > 0:
        return
    for j in hand.iter("joint"):
        child = links[_end(j, "child")]
        inertial = child.find("inertial")
        if _end(j, "parent") != root or j.get("type") != "fixed" or inertial is None or _mass(child) <= 0:
            continue
        pose = _pose(j.find("origin")) @ _pose(inertial.find("origin"))
        moved = ET.Element("inertial")
        moved.append(_origin(pose[:3, 3], [0.0, 0.0, 0.0]))
        moved.append(copy.deepcopy(inertial.find("mass")))  # type: ignore[arg-type]
        moved.append(_inertia(pose[:3, :3] @ _tensor(inertial.find("inertia")) @ pose[:3, :3].T))
        old = links[root].find("inertial")
        if old is not None:
            links[root].remove(old)
        links[root].insert(0, moved)
        _massless(inertial)
        return


_INERTIA_KEYS = (("ixx", 0, 0), ("ixy", 0, 1), ("ixz", 0, 2), ("iyy", 1, 1), ("iyz", 1, 2), ("izz", 2, 2))


def _tensor(node: ET.Element | None) -> np.ndarray:
    out = np.zeros((3, 3))
    for key, r, c in _INERTIA_KEYS:
        out[r, c] = out[c, r] = float(node.get(key, "0") if node is not None else "0")
    return out


def _inertia(tensor: np.ndarray) -> ET.Element:
    """The tensor's URDF element, rounding-level products of inertia zeroed: Bullet diagonalises a tensor with any
    non-zero product, and for an isotropic one the principal frame it picks is arbitrary (45° off, measured)."""
    tensor = np.where(np.abs(tensor) < 1e-12 * np.abs(tensor).max(initial=0.0), 0.0, tensor)
    return ET.Element("inertia", {key: repr(float(tensor[r, c])) for key, r, c in _INERTIA_KEYS})


def _massless(inertial: ET.Element) -> None:
    for tag in ("mass", "inertia"):
        node = inertial.find(tag)
        if node is not None:
            for key in node.attrib:
                node.set(key, "0")


def _pose(origin: ET.Element | None) -> np.ndarray:
    if origin is None:
        return np.eye(4)
    xyz, rpy = ([float(v) for v in origin.get(k, "0 0 0").split()] for k in ("xyz", "rpy"))
    return make_transform(xyz, quat_from_euler(*rpy))


def _write(stem: str, robot: ET.Element) -> Path:
    ET.indent(robot)
    text = ET.tostring(robot, encoding="unicode") + "\n"
    digest = hashlib.sha256(text.encode()).hexdigest()[:12]
    path = DERIVED_DIR / f"{stem}-{digest}.urdf"
    if not path.is_file():
        DERIVED_DIR.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text)
        os.replace(tmp, path)
    return path
