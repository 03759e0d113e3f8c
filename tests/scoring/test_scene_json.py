"""The JSON scene format (docs/score-plan.md): files under scenes/ through main_score_plan, and
one-line InputErrors for malformed input."""

import copy
import json
from pathlib import Path

import pytest

from cosim.errors import InputError
from cosim.scoring.scene_json import main_score_plan, parse_scene

SCENES = Path(__file__).parent / "scenes"


def _load(name):
    return json.loads((SCENES / name).read_text())


def test_stopped_car_scene():
    out = main_score_plan(SCENES / "stopped_car.json")
    json.dumps(out)  # JSON-able
    sub = out["subscores"]
    # Drives at 10 m/s into a stopped vehicle 20 m ahead: at-fault (STOPPED_TRACK) collision.
    assert sub["nc"] == 0.0 and sub["ttc"] == 0.0
    assert sub["dac"] == 1.0 and sub["ddc"] == 1.0 and sub["tlc"] == 1.0 and sub["lk"] == 1.0
    assert out["epdms"] == 0.0 and out["pdms"] == 0.0
    # The human stops in time (NC 1), so nothing is forgiven.
    assert out["human"]["nc"] == 1.0 and out["human_filter"]["forgiven"] == []
    # The traffic cone (absent for 1 s, then on the other road side) is never hit.
    assert out["reference"]["nc"] == 0.0  # the 6 m/s reference also reaches the car
    assert out["ec"]["computed"] is False and sub["ec"] is None


def test_red_light_wait_scene():
    out = main_score_plan(SCENES / "red_light_wait.json")
    sub = out["subscores"]
    assert sub["tlc"] == 1.0  # stands 3.95 m before the red connector
    assert sub["ep"] == 1.0  # both proposals progress < 5 m
    assert sub["ec"] == 1.0 and out["ec"]["denominator"] == 16.0
    assert sub["hc"] == 1.0
    assert out["epdms"] == pytest.approx(1.0)
    assert out["pdms"] == pytest.approx(1.0)


def test_ego_frame_plan_equals_world_frame_plan():
    d = _load("stopped_car.json")
    world = parse_scene(d)
    d2 = copy.deepcopy(d)
    d2["plan"] = {"dt": 0.5, "frame": "ego", "poses": [[5.0 * k, 0.0, 0.0] for k in range(1, 9)]}
    assert (parse_scene(d2).plan.poses == world.plan.poses).all()


def _mutate(fn):
    d = _load("red_light_wait.json")
    fn(d)
    return d


@pytest.mark.parametrize(
    "mutate, message",
    [
        (lambda d: d.pop("plan"), "missing required field 'plan'"),
        (lambda d: d.update(plna={}), "unknown field 'plna'"),
        (lambda d: d["map"]["polygons"][0].update(type="ROAD"), "map.polygons[0].type"),
        (lambda d: d["map"]["polygons"][1].update(points=[[0, 0], [1, 1]]), "map.polygons[1].points"),
        (lambda d: d["agents"][0]["frames"].pop(), "agents[0].frames"),
        (lambda d: d["agents"][0]["frames"].__setitem__(3, [1, 2, 3]), "agents[0].frames[3]"),
        (lambda d: d["agents"][0].update(type="truck"), "agents[0].type"),
        (lambda d: d["agents"][0].update(length=0), "agents[0].length"),
        (lambda d: d["red_lights"][2].append("nope"), "lane id 'nope'"),
        (lambda d: d["plan"].update(dt=-1), "plan.dt"),
        (lambda d: d["plan"].update(frame="car"), "plan.frame"),
        (lambda d: d["ego"].update(speed="fast"), "ego.speed"),
        (lambda d: d["previous"].update(offset_s=0.6), "previous.offset_s"),
        (lambda d: d.update(config={"ep_min_progres_m": 1}), "config.ep_min_progres_m"),
        (lambda d: d.update(config={"collision_narrow_phase": "gjk"}), "config"),
        (lambda d: d.update(format="v0"), "format"),
    ],
)
def test_malformed_scene_raises_one_line_input_error(mutate, message):
    with pytest.raises(InputError) as e:
        parse_scene(_mutate(mutate), "scene.json")
    text = str(e.value)
    assert message in text and "\n" not in text and text.startswith("scene.json: ")


def test_unreadable_files(tmp_path):
    with pytest.raises(InputError, match="cannot read"):
        main_score_plan(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(InputError, match="invalid JSON at line 1"):
        main_score_plan(bad)
