"""The table under a sensed cloud (issue 15): the pick table comes from perception, not from the scene file."""

from __future__ import annotations

import numpy as np
import pytest

from jointpnp_cli.perception.cloud import PointCloud, SensingError
from jointpnp_cli.perception.support import BELOW_TOL, table_under
from jointpnp_cli.scene.spec import TableSpec

FLOOR_TABLE = TableSpec("low", (0.6, 0.0), (1.0, 1.0), 0.0)
SHELF = TableSpec("shelf", (0.8, 0.2), (0.2, 0.2), 0.15)  # a raised box standing on the low table
OTHER = TableSpec("other", (0.6, -1.0), (0.5, 0.5), 0.0)
TABLES = (FLOOR_TABLE, SHELF, OTHER)


def box_cloud(centre: tuple[float, float], bottom: float, size: float = 0.06, seen_from: float = 0.0) -> PointCloud:
    """Points on the visible faces of a cube (its lowest ``seen_from`` m unseen, as when occluded)."""
    rng = np.random.default_rng(0)
    pts = rng.uniform(-0.5, 0.5, (400, 3)) * size + [centre[0], centre[1], bottom + size / 2]
    return PointCloud(pts[pts[:, 2] >= bottom + seen_from], "box")


def test_the_table_whose_top_is_just_below_the_cloud() -> None:
    assert table_under(box_cloud((0.5, 0.0), 0.0), TABLES).name == "low"
    assert table_under(box_cloud((0.8, 0.2), 0.15), TABLES).name == "shelf"  # both cover it: the shelf is under it
    assert table_under(box_cloud((0.6, -1.0), 0.002), TABLES).name == "other"


def test_an_occluded_bottom_still_finds_the_table_and_a_table_above_is_never_under() -> None:
    assert table_under(box_cloud((0.8, 0.2), 0.0, seen_from=0.04), TABLES).name == "low"  # the shelf top is above it
    assert table_under(box_cloud((0.8, 0.2), 0.15 - BELOW_TOL / 2), TABLES).name == "shelf"  # depth noise


def test_no_table_under_the_cloud_is_a_sensing_error() -> None:
    with pytest.raises(SensingError, match="no table"):
        table_under(box_cloud((3.0, 3.0), 0.0), TABLES)
    with pytest.raises(SensingError, match="no points"):
        table_under(PointCloud(np.zeros((0, 3)), "empty"), TABLES)
