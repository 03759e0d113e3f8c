"""`cosim replay FILE.mcap`: re-score a recording exactly (no SUMO, no planner), salvage a killed run's
file, write a rerun recording, a PNG or a GIF.

Kept import-light: `cosim sim` imports this module to register the subcommand.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

from cosim.errors import InputError


NOT_RESCORED = ("robustness",)  # `sim --robust` restarts SUMO: not recomputable from the recording


def add_replay_parser(sub) -> None:
    p = sub.add_parser("replay", help="re-score, salvage or visualise a rollout.mcap", description=(
        "Read a rollout.mcap written by `cosim sim`. Without options it prints what the file holds.\n"
        "  --rescore   recompute the scores from the recording alone and compare them with the run's\n"
        "              scores.json (exit 1 if they differ)\n"
        "  --salvage   recover every flushed message of a file whose run was killed into a valid file\n"
        "              (FILE.salvaged.mcap), then go on with the other options on that file\n"
        "The network the run used (path and sha256 recorded in the file) must be present, or given with --net."),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("file", metavar="FILE.mcap", help="a recording (rollout.mcap in a run folder)")
    p.add_argument("--rescore", action="store_true", help="recompute the scores and compare them with scores.json")
    p.add_argument("--rrd", metavar="OUT.rrd", help="write a rerun recording (bird's-eye view, plans, subscores over time)")
    p.add_argument("--view", action="store_true", help="open the rerun viewer on the rrd (needs a display)")
    p.add_argument("--png", metavar="OUT.png", help="write a bird's-eye picture with the scores")
    p.add_argument("--at", type=float, default=None, metavar="T_S",
                   help="the picture's instant (simulation time, s; default: the last); e.g. a scenario's trigger")
    p.add_argument("--window", type=float, default=None, metavar="M",
                   help="the picture shows this many metres around the ego at that instant (default: the whole drive)")
    p.add_argument("--gif", metavar="OUT.gif", help="write a bird's-eye animation with the scores")
    p.add_argument("--gif-stride", type=int, default=5, help="steps per GIF picture (default: %(default)s = 0.5 s)")
    p.add_argument("--salvage", action="store_true", help="rebuild a valid file from a truncated one (a killed run)")
    p.add_argument("--salvage-out", metavar="OUT.mcap", help="where --salvage writes (default: FILE.salvaged.mcap)")
    p.add_argument("--net", help="the network to use instead of the recorded path (its sha256 must match)")
    p.add_argument("--scores", metavar="SCORES.json", help="compare --rescore with this file (default: scores.json beside FILE)")


def canonical(obj) -> str:
    """A text form for exact comparison (floats by repr, keys sorted, NaN kept)."""
    from cosim.recording.writer import scores_json

    return json.dumps(json.loads(scores_json(obj)), sort_keys=True)


def _diff(a, b, path="") -> list[str]:
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b), key=str):
            if k not in a or k not in b:
                out.append(f"{path}/{k} (only in {'recorded' if k in b else 're-scored'})")
            else:
                out += _diff(a[k], b[k], f"{path}/{k}")
        return out
    if json.dumps(a) != json.dumps(b):
        return [f"{path}: {json.dumps(a)[:60]} != {json.dumps(b)[:60]}"]
    return []


def cmd_replay(a: argparse.Namespace) -> int:
    from cosim.recording.reader import load_recording

    path = a.file
    if a.salvage:
        from cosim.recording.salvage import salvage

        rep = salvage(path, a.salvage_out)
        state = "was complete" if rep.was_complete else "was cut: the part after its last flushed chunk is lost"
        span = f" ({rep.span_s:.1f} s)" if rep.span_s is not None else ""
        print(f"salvaged {rep.messages} messages{span} on {rep.channels} channels into {rep.out} (the input {state})")
        path = rep.out
    needs_map = bool(a.rescore or a.rrd or a.png or a.gif or a.view)
    rec = load_recording(path, net=a.net, with_map=needs_map)
    log = rec.planner
    run = rec.run
    dur = log.times_s[-1] - log.times_s[0] if log.times_s else 0.0
    print(f"{path}: planner {log.planner}, seed {log.seed}, network {os.path.basename(run.get('net', log.network))}, "
          f"{dur:.1f} s, {len(log.frames)} planning frames, {rec.n_messages} messages"
          + ("" if rec.complete.get("planner") else "  [rollout end not recorded: salvaged/incomplete]")
          + (", with the expert reference" if rec.expert is not None else ""))
    if not log.times_s:
        raise InputError(f"{path} holds no rollout step; nothing to replay")
    scores = rec.scores
    rc = 0
    if a.rescore:
        from cosim.evaluation.report import evaluate, format_table

        t = time.perf_counter()
        new = evaluate(log, rec.map, rec.expert, references=rec.references)
        dt = time.perf_counter() - t
        print(format_table(new))
        refs = []
        side = a.scores or os.path.join(os.path.dirname(os.path.abspath(path)), "scores.json")
        if os.path.isfile(side) and rec.complete.get("planner") and (a.scores or not a.salvage):
            with open(side) as f:
                try:
                    refs.append((side, json.load(f)))
                except json.JSONDecodeError as e:
                    raise InputError(f"{side} is not valid JSON: {e}") from None
        elif a.scores:
            raise InputError(f"scores file not found: {a.scores}")
        if rec.scores is not None:
            refs.append(("the recorded scores", rec.scores))
        mine = canonical(new)
        if not refs:
            note = "" if rec.complete.get("planner") else " (the rollout's end was not recorded: scores cover what was)"
            print(f"re-scored from the recording in {dt:.2f} s; nothing to compare with{note}")
        for name, ref in refs:
            skipped = [k for k in NOT_RESCORED if k in ref]
            ref = {k: v for k, v in ref.items() if k not in NOT_RESCORED}
            also = f" (not re-scored: {', '.join(skipped)}, which needs SUMO)" if skipped else ""
            if canonical(ref) == mine:
                print(f"re-scored from the recording in {dt:.2f} s: identical to {name}{also}")
            else:
                d = _diff(json.loads(mine), json.loads(canonical(ref)))
                print(f"re-scored from the recording in {dt:.2f} s: DIFFERS from {name} in {len(d)} values, e.g. "
                      + "; ".join(d[:3]), file=sys.stderr)
                rc = 1
        scores = new
    rrd = a.rrd
    if a.view and not rrd:
        rrd = (path[:-5] if path.endswith(".mcap") else path) + ".rrd"
    if rrd:
        from cosim.recording.rerun_export import write_rrd

        write_rrd(rec, rrd, scores)
        print(f"  rerun recording: {rrd}")
    if a.png:
        from cosim.recording.render import render_png

        import numpy as np

        inst = None if a.at is None else int(np.searchsorted(np.asarray(rec.planner.times_s), a.at))
        inst = None if inst is None else min(inst, len(rec.planner.times_s) - 1)
        render_png(rec, a.png, scores, inst, a.window)
        print(f"  picture: {a.png}")
    if a.gif:
        from cosim.recording.render import render_gif

        render_gif(rec, a.gif, scores, stride=a.gif_stride)
        print(f"  animation: {a.gif}")
    if a.view:
        _view(rrd)
    return rc


def _view(rrd: str) -> None:
    import shutil
    import subprocess

    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) and sys.platform.startswith("linux"):
        print(f"  no display here: open the recording elsewhere with `rerun {rrd}`")
        return
    exe = shutil.which("rerun") or os.path.join(os.path.dirname(sys.executable), "rerun")
    if not os.path.exists(exe):
        print(f"  the rerun viewer is not installed: open {rrd} with `rerun {rrd}`")
        return
    subprocess.Popen([exe, rrd], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    print(f"  opened the rerun viewer on {rrd}")
