"""Foxglove messages against Foxglove's own schema definitions; the rerun file; the pictures."""

import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from cosim.recording import foxglove as fx
from cosim.recording.reader import load_recording, read_raw

FOXGLOVE_TOPICS = {"/scene/road", "/scene/map", "/scene/vehicles", "/scene/traffic_lights", "/scene/plan",
                   "/scene/expert", "/tf"}


def test_foxglove_messages_decode_with_foxglove_schemas(recorded):
    pytest.importorskip("foxglove_schemas_protobuf")
    import recording_foxglove_check as fc

    path = recorded[0]
    raw = read_raw(path)
    seen = {}
    for msg in raw.messages:
        ch = raw.channels[msg.channel_id]
        sc = raw.schemas[ch.schema_id]
        if sc.name.startswith("foxglove."):
            assert (sc.encoding, ch.message_encoding) == ("jsonschema", "json")
            pb = fc.decode(sc.name, json.loads(msg.data))
            seen[ch.topic] = seen.get(ch.topic, 0) + 1
            if ch.topic == "/scene/road":
                model = pb.entities[0].models[0]
                assert model.media_type == "model/gltf-binary" and model.data[:4] == b"glTF"
    assert set(seen) == FOXGLOVE_TOPICS
    for name in ("foxglove.SceneUpdate", "foxglove.FrameTransform"):  # our schemas name the same fields
        assert fc.schema_fields_match(fx.json_schema(name), fc.message_class(name)) == []


def test_scene_shows_ego_agents_and_plan(recorded):
    path, _, log, _, _ = recorded
    raw = read_raw(path)
    by = raw.by_topic()
    assert len(by["/scene/vehicles"]) == len(log.times_s) == len(by["/tf"])
    last = json.loads(by["/scene/vehicles"][-1].data)
    ents = {e["id"]: e for e in last["entities"]}
    assert len(ents["agents"]["cubes"]) == len(log.agents[-1])
    q = ents["ego"]["cubes"][0]["pose"]["orientation"]
    assert abs(2 * np.arctan2(q["z"], q["w"]) - log.ego[-1][2]) < 1e-4
    plan = json.loads(by["/scene/plan"][-1].data)["entities"][0]["lines"]
    assert len(plan) == 1 + len(log.frames[-1].candidates)
    tf = json.loads(by["/tf"][-1].data)
    assert (tf["parent_frame_id"], tf["child_frame_id"]) == ("world", "ego")


def _rerun_exe():
    exe = shutil.which("rerun") or os.path.join(os.path.dirname(sys.executable), "rerun")
    return exe if os.path.exists(exe) else None


def test_rrd_is_accepted_by_rerun_verify(sim_run, tmp_path, capsys):
    from cosim.cli import main

    rrd, png = str(tmp_path / "run.rrd"), str(tmp_path / "run.png")
    assert main(["replay", os.path.join(sim_run, "rollout.mcap"), "--rrd", rrd, "--png", png]) == 0
    exe = _rerun_exe()
    if exe is None:
        pytest.skip("rerun CLI not installed")
    env = dict(os.environ, HOME=str(tmp_path))  # rerun writes analytics config under HOME
    p = subprocess.run([exe, "rrd", "verify", rrd], capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert os.path.getsize(png) > 20_000


def test_gif_is_an_animation(recorded, tmp_path):
    from PIL import Image

    from cosim.recording.render import render_gif

    path, _, log, _, scores = recorded
    out = str(tmp_path / "a.gif")
    render_gif(load_recording(path), out, scores, stride=20)
    with Image.open(out) as im:
        assert im.n_frames == len(range(0, len(log.times_s), 20)) + 1


def test_every_channel_opens_in_foxglove(recorded):
    """No channel would show up in Foxglove as a problem: JSON messages, parseable JSON schemas, strict JSON."""
    import recording_foxglove_check as fc

    def strict(x):
        raise ValueError(f"non-standard JSON constant {x}")
    raw = read_raw(recorded[0])
    for ch in raw.channels.values():
        sc = raw.schemas[ch.schema_id]
        assert (ch.message_encoding, sc.encoding) == ("json", "jsonschema"), ch.topic
        assert fc.foxglove_can_parse_schema(json.loads(sc.data)) == [], ch.topic
    for msg in raw.messages:
        json.loads(msg.data, parse_constant=strict)
