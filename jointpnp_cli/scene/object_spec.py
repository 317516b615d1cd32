"""One object of a scene file (DESIGN §5): on which table, where, how it is turned — upright at ``yaw``, or any
orientation by ``rpy`` — and whether it is dropped and left to come to rest (``settle``); reading it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from jointpnp_cli.geometry import quat_from_euler, yaw_quat
from jointpnp_cli.scene.fields import FieldReader

ROLES = ("pick", "clutter")


@dataclass(frozen=True)
class ObjectSpec:
    """An object resting on table ``on`` at ``xy`` (its body origin) with heading ``yaw`` (rad), upright.

    ``rpy`` (roll, pitch, yaw; rad; R = Rz(yaw)·Ry(pitch)·Rx(roll)) gives any orientation instead, its lowest
    point on the table; ``yaw`` is then its third angle. With ``settle`` the object is dropped from just above
    its table at that pose and left to come to rest in physics before anything is sensed.
    """

    name: str
    model: str
    on: str
    xy: tuple[float, float]
    yaw: float = 0.0
    role: str = "clutter"  # pick | clutter
    scale: float = 1.0
    mass: float | None = None  # kg; None: the model's own mass
    rpy: tuple[float, float, float] | None = None
    settle: bool = False

    @property
    def quat(self) -> np.ndarray:
        """The orientation asked for, (x, y, z, w)."""
        return quat_from_euler(*self.rpy) if self.rpy is not None else yaw_quat(self.yaw)


def parse_object(v: FieldReader, d: dict, fld: str) -> ObjectSpec:
    """The object mapping ``d`` found at ``fld`` (``objects[i]``); its problems are kept in ``v``."""
    v.unknown(d, {"name", "model", "on", "xy", "yaw", "rpy", "settle", "role", "scale", "mass"}, fld)
    role = v.string(d, "role", f"{fld}.role", default="clutter")
    if role not in ROLES:
        v.fail(f"{fld}.role", "one of " + ", ".join(ROLES), role)
    mass = v.number(d, "mass", f"{fld}.mass", positive=True) if "mass" in d else None
    rpy = _parse_rpy(v, d, fld)
    yaw = v.number(d, "yaw", f"{fld}.yaw", default=0.0)  # read even next to rpy, so that its problems show
    return ObjectSpec(
        name=v.string(d, "name", f"{fld}.name") or "",
        model=v.string(d, "model", f"{fld}.model") or "",
        on=v.string(d, "on", f"{fld}.on") or "",
        xy=v.vector(d, "xy", f"{fld}.xy", 2),
        yaw=rpy[2] if rpy is not None else yaw,
        role=role or "clutter",
        scale=v.number(d, "scale", f"{fld}.scale", default=1.0, positive=True),
        mass=mass,
        rpy=rpy,
        settle=v.flag(d, "settle", f"{fld}.settle"),
    )


def _parse_rpy(v: FieldReader, d: dict, fld: str) -> tuple[float, float, float] | None:
    """``rpy`` if given (three finite angles, rad); it and ``yaw`` exclude each other."""
    if "rpy" not in d:
        return None
    if "yaw" in d:
        v.fail(f"{fld}.rpy", "either rpy [roll, pitch, yaw] or yaw (rad), not both", "both given")
    rpy = v.vector(d, "rpy", f"{fld}.rpy", 3)
    return (rpy[0], rpy[1], rpy[2])
