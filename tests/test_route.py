"""Route geometry and driving commands, on a hand-made crossing (no SUMO run needed)."""

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.map import load_map
from cosim.map.route import Command, build_route


@pytest.fixture(scope="module")
def cross(nets):
    return load_map(nets["cross"])


@pytest.mark.parametrize("out_edge, expected", [("c_n", Command.LEFT), ("c_e", Command.STRAIGHT), ("c_s", Command.RIGHT)])
def test_command_before_and_inside_junction(cross, out_edge, expected):
    r = build_route(cross, ["w_in", out_edge])
    entry, exit_ = r.junction_s_m[0]
    assert r.command_at(entry - 50.0) == expected  # approaching
    assert r.command_at(0.5 * (entry + exit_)) == expected  # crossing
    assert r.command_at(exit_ + 5.0) == Command.STRAIGHT  # past the last junction
    assert r.command_at(entry - 200.0) == Command.STRAIGHT  # beyond the command horizon


def test_route_geometry_and_on_route_lanes(cross):
    r = build_route(cross, ["w_in", "c_n"])
    # west arm 300 m minus the junction, then north: the centre line is about 600 m minus the junction box
    assert 550 < r.length_m < 600
    on = {cross.lane_ids[i] for i in np.flatnonzero(r.on_route_lane)}
    assert {"w_in_0", "w_in_1", "c_n_0", "c_n_1"} <= on
    assert not any(lid.startswith("e_in") or lid.startswith("c_s") for lid in on)
    # the centre line ends at the end of a lane of the exit edge, and a left turn uses the left lane
    ends = [cross.lane_centers[cross.lane_index[f"c_n_{i}"]].points[-1] for i in (0, 1)]
    assert min(np.linalg.norm(r.centerline.points[-1] - e) for e in ends) < 0.5
    assert cross.lane_ids[r.lane_sequence[0]] == "w_in_1"


def test_unconnected_and_unknown_routes_are_input_errors(cross):
    with pytest.raises(InputError, match="not connected"):
        build_route(cross, ["w_in", "c_w"])  # a U-turn the net does not have
    with pytest.raises(InputError, match="lacks"):
        build_route(cross, ["w_in", "nowhere"])


def test_net_without_drivable_lane_is_rejected(nets):
    with pytest.raises(InputError, match="no lane that passenger cars"):
        load_map(nets["footpath"])
