"""`cosim`: run, score and replay closed-loop SUMO rollouts of driving planners."""

from __future__ import annotations

import argparse
import os
import sys
import time

from cosim.threads import single_thread

# one BLAS thread per process, set before NumPy loads OpenBLAS (cosim.threads says why; a user's own setting wins)
single_thread()

from cosim import inputs  # noqa: E402
from cosim.errors import InputError  # noqa: E402

_T_IMPORT = time.perf_counter()

DESCRIPTION = """SUMO co-simulation evaluator for driving planners.

The ego is a real SUMO vehicle moved every 0.1 s to the pose of a kinematic controller (LQR +
bicycle, NAVSIM's constants) that tracks the planner's latest plan; background traffic is SUMO's
own drivers and reacts to it. Rollouts are summarised and written to a run folder."""


def _sim_parser(sub) -> None:
    p = sub.add_parser("sim", help="run one closed-loop rollout", description=(
        "Run one closed-loop rollout and write a run folder (config.json, rollout.npz, summary.json).\n"
        "Without --routes, seeded background traffic is generated with SUMO's randomTrips and a seeded\n"
        "ego route that crosses at least one junction is picked.\n\n"
        "SUMO inputs: nets and routes may be gzipped (*.net.xml.gz, *.rou.xml.gz). --sumocfg takes the net,\n"
        "route files, additional files and begin time from a SUMO config (paths relative to the config's\n"
        "folder, as SUMO reads them); --net/--routes/--additional/--begin given here win. SUMO runs at 0.1 s:\n"
        "a config with another step-length is refused. --ego-id takes over a vehicle of the demand (its\n"
        "route from where it is, its departure) instead of inserting an ego."),
        formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--net", default=None, help="SUMO network (*.net.xml or *.net.xml.gz); optional with --sumocfg")
    p.add_argument("--routes", action="append", default=None, metavar="FILE[,FILE...]",
                   help="SUMO demand (*.rou.xml[.gz]; repeatable or a comma list); a <route id=\"ego\"> in it is the "
                        "ego's route")
    p.add_argument("--sumocfg", default=None, metavar="CFG",
                   help="a SUMO config (*.sumocfg): its net-file, route-files, additional-files and begin")
    p.add_argument("--additional", action="append", nargs="+", default=None, metavar="FILE",
                   help="SUMO additional files (traffic-light programs, vTypes, detectors, POIs, bus stops; "
                        "repeatable or a comma list), passed to SUMO")
    p.add_argument("--begin", type=float, default=None, metavar="T",
                   help="SUMO begin time in s (default: the config's begin, else 0); the warm-up starts here")
    p.add_argument("--ego-id", default=None, metavar="VEH",
                   help="take over this vehicle of the demand as the ego (after the warm-up, once it has departed) "
                        "instead of inserting one; the ego route is the rest of its route")
    p.add_argument("--takeover-s", type=float, default=None, metavar="T",
                   help="with --ego-id: take it over not before SUMO time T (s)")
    p.add_argument("--planner", default="momadv2",
                   help="momadv2[:opt=val,...] | pdm | idm | cv | expert | module:Class | file.py:Class (default: %(default)s)")
    p.add_argument("--seconds", type=float, default=60.0, help="simulated duration (default: %(default)s)")
    p.add_argument("--seed", type=int, default=0, help="seed for SUMO, generated traffic and the ego route (default: %(default)s)")
    p.add_argument("--out", default=None, help="run folder (default: runs/<net>-<planner>-s<seed>-<time>)")
    p.add_argument("--scenario", default=None, metavar="TYPE[:p=v,...]",
                   help="a scripted hard scenario from the catalogue (`cosim scenarios` lists them); its place and ego "
                        "route are found on --net, its parameters drawn from --seed unless fixed here")
    p.add_argument("--warmup", type=float, default=30.0, help="seconds of background traffic before the ego enters (default: %(default)s)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--no-score", action="store_true", help="skip NAVSIM scoring (scores.json)")
    p.add_argument("--no-record", action="store_true", help="do not write rollout.mcap")
    p.add_argument("--robust", action="store_true",
                   help="also run the navhard-style two-stage protocol: perturbed restarts near the end, re-scored")
    p.add_argument("--no-human", action="store_true",
                   help="skip the expert run of the same scenario (the human for the penalty filter, EP/L2 references)")
    p.add_argument("--serial", action="store_true",
                   help="drive the expert reference after the rollout and score here, not beside the rollout in a "
                        "second process (the default where this process may use two cores; the same scores either way)")
    p.add_argument("--human", choices=("expert", "rebased", "none"), default="expert",
                   help="the penalty filter's human: the expert's own rollout at the same route progress (default), "
                        "the expert's future rebased onto the ego (the pre-0.2 rule), or none (docs/scoring.md)")


def cmd_sim(a: argparse.Namespace) -> int:
    if a.seconds <= 0:
        raise InputError("--seconds must be positive")
    if a.takeover_s is not None and not a.ego_id:
        raise InputError("--takeover-s needs --ego-id")
    if a.scenario and a.ego_id:
        raise InputError("--scenario places its own ego; it cannot be combined with --ego-id")
    net, routes, additional, begin = _sumo_inputs(a)
    from cosim.recording.child import spawn_child

    # the recorder's child interpreter starts now, its imports beside this process's own (cosim.recording.child)
    rec_child = None if a.no_record else spawn_child()
    traffic = None
    if not routes and os.path.isfile(net):  # generated traffic: randomTrips runs while this process imports, loads
        from cosim.random_trips import PendingTraffic

        traffic = PendingTraffic(net, a.seed, a.seconds)
    try:
        return _sim(a, net, routes, additional, begin, traffic, rec_child)
    finally:
        if rec_child is not None and not rec_child.taken:  # failed before the recording began: let it exit
            rec_child.close()
        if traffic is not None:
            traffic.close()


def _sim(a, net, routes, additional, begin, traffic, rec_child=None) -> int:
    from cosim.map import load_map
    from cosim.planners import check_name, make_planner
    from cosim.session import ScenarioSpec

    check_name(a.planner)  # fail fast; the planner itself is built once the expert's process is forked
    m = load_map(net)
    net_name = inputs.net_name(net)
    out = a.out or os.path.join("runs", f"{net_name}-{a.planner.replace(':', '_').replace('/', '_')}-s{a.seed}-{time.strftime('%Y%m%d-%H%M%S')}")
    spec = ScenarioSpec(net, routes if len(routes) != 1 else routes[0], a.seconds, a.seed, a.warmup, a.scenario,
                        additional, begin, a.ego_id, a.takeover_s)
    if a.scenario:
        from cosim.scenarios import prepare

        prepare(a.scenario, m, a.seed)  # fail fast: an unknown type, a bad parameter, a net with no place
    print(f"cosim sim: {net_name}, planner {a.planner}, seed {a.seed}, {a.seconds:.0f} s"
          + (f", scenario {a.scenario}" if a.scenario else "") + (f", ego: vehicle {a.ego_id}" if a.ego_id else ""),
          flush=True)
    observers = () if a.quiet or not sys.stderr.isatty() else (_progress(a.seconds),)
    wants_expert = not a.no_score and a.planner != "expert" and not a.no_human
    beside = None  # the expert reference, driven in a forked child while the planner drives here
    if wants_expert and not a.serial:
        from cosim.expert_reference import ExpertReference, spare_core

        try:  # forked before the planner is built: the child needs no torch, and drives while it is imported
            beside = ExpertReference(spec, m, traffic=traffic) if spare_core() else None
        except OSError:  # no process to be had (limits): the expert runs after the rollout, as with --serial
            beside = None
    try:
        planner = make_planner(a.planner)  # an unknown planner or a bad checkpoint: one line (the child is stopped)
        return _sim_rollout_and_score(a, spec, m, net, routes, additional, begin, out, observers, planner,
                                      wants_expert, beside, traffic, rec_child)
    finally:
        if beside is not None:
            beside.cancel()


def _sim_rollout_and_score(a, spec, m, net, routes, additional, begin, out, observers, planner,
                           wants_expert, beside, traffic, rec_child=None) -> int:
    from cosim.evaluation.report import evaluate, format_table
    from cosim.runio import save_rollout, write_json
    from cosim.session import run_scenario
    from cosim.summary import format_summary, summarize

    planner_controls = planner.controls_ego
    # --- recording (issue #5): cosim/recording writes <out>/rollout.mcap while the rollout runs ---
    from cosim.recording import NullRecorder, make_recorder
    rec = NullRecorder() if a.no_record else make_recorder(os.path.join(out, "rollout.mcap"), m, spec, a.planner,
                                                           child=rec_child)
    observers += (rec,)
    # --- end recording ---
    if beside is not None and planner_controls:  # the frames are scored beside the rollout as their windows complete
        observers += (beside.observer,)
    phase = {"start-up": _process_age_s()}  # imports, the map, the recorder: everything before the rollout
    t0 = time.perf_counter()
    _, scenario, log = run_scenario(spec, planner, out, m, observers,
                                    generated_in=traffic.wait if traffic is not None else None)
    phase["rollout"] = time.perf_counter() - t0
    if beside is not None and planner_controls:
        beside.finish(log)  # the rest of the log to the scoring beside the rollout
    write_json(os.path.join(out, "config.json"), {
        "net": os.path.abspath(net), "routes": os.path.abspath(routes[0]) if len(routes) == 1 else
        [os.path.abspath(r) for r in routes] or None, "planner": a.planner,
        "seconds": a.seconds, "seed": a.seed, "warmup_s": a.warmup, "ego_route": list(scenario.ego_route),
        "generated_traffic": scenario.generated, "scenario": log.scenario,
        "sumocfg": a.sumocfg and os.path.abspath(a.sumocfg), "additional": [os.path.abspath(f) for f in additional],
        "begin_s": begin, "ego_id": a.ego_id, "takeover_s": a.takeover_s, "argv": sys.argv})
    rec.end_rollout(log, os.path.join(out, "config.json"))  # recording (issue #5)
    save_rollout(log, os.path.join(out, "rollout.npz"))
    summary = summarize(log, log.route)
    write_json(os.path.join(out, "summary.json"), summary)
    print(format_summary(summary))
    if not a.no_score:  # a failed run is scored too: its missing frames count as failed
        expert = None
        if wants_expert:  # the human reference of the same scenario
            t0 = time.perf_counter()
            if beside is not None:
                expert = beside.result()
                phase["expert reference (beside the rollout, waited; its last frames scored in both processes)"] = time.perf_counter() - t0
            else:
                _, _, expert = run_scenario(spec, "expert", out, m,
                                            generated_in=traffic.wait if traffic is not None else None)
                phase["expert reference"] = time.perf_counter() - t0
            rec.add_expert(expert)  # recording (issue #5)
        artefacts: dict = {}
        t0 = time.perf_counter()
        done = (beside.beside if beside is not None else None) or {}  # scored beside the rollout
        scores = evaluate(log, m, expert, artefacts=artefacts, human=a.human, references=done.get("references"),
                          verdicts=done.get("verdicts"), blocks=done.get("blocks"))
        phase["scoring"] = time.perf_counter() - t0
        rec.add_references(artefacts.get("reference_plans"))  # recording (issue #5): re-scoring reuses them
        if a.robust and planner_controls and not log.error:
            from cosim.evaluation.robustness import two_stage
            t0 = time.perf_counter()
            scores["robustness"] = two_stage(spec, a.planner, log, m, out)
            phase["two-stage restarts"] = time.perf_counter() - t0
            r = scores["robustness"]
            if r.get("epdms_two_stage") is not None:
                print(f"two-stage (navhard-style): stage 1 {r['stage1_epdms']:.3f} x stage 2 {r['stage2_epdms']:.3f}"
                      f" = {r['epdms_two_stage']:.3f}  ({len(r['restarts'])} perturbed restarts at {r['t1_s']} s)")
            if r.get("replay_exact") is False:
                print("cosim sim: warning: a stage-2 restart did not replay the stage-1 world exactly "
                      "(scores.json robustness.restarts[*].replay_first_difference)", file=sys.stderr)
        write_json(os.path.join(out, "scores.json"), scores)
        rec.add_scores(scores)  # recording (issue #5)
        print(format_table(scores))
    t0 = time.perf_counter()
    rec.close()  # recording (issue #5)
    phase["recording (close)"] = time.perf_counter() - t0
    _print_timing(phase, log, out)
    if log.error:
        where = out
        if log.error_traceback:  # the planner's own bug: its traceback beside the run, the message on one line
            with open(os.path.join(out, "error.txt"), "w") as f:
                f.write(log.error_traceback)
            where = f"{out}; its traceback in error.txt"
        raise InputError(log.error + f" (the rollout so far is saved and scored in {where})")
    if getattr(rec, "error", None):
        print(f"cosim sim: warning: the recording is incomplete ({rec.error}); `cosim replay --salvage` can repair it",
              file=sys.stderr)
    print(f"  run folder: {out}")
    return 0


def _file_list(values) -> tuple[str, ...]:
    """Repeated options, each a comma list (SUMO's way), flattened; nested lists from nargs too."""
    out: list[str] = []
    for v in values or ():
        for item in (v if isinstance(v, list) else [v]):
            out += [x.strip() for x in item.split(",") if x.strip()]
    return tuple(out)


def _sumo_inputs(a: argparse.Namespace) -> tuple[str, tuple[str, ...], tuple[str, ...], float]:
    """net, route files, additional files and begin: from --sumocfg (if given), each overridden by its option."""
    given = {o for o, v in (("net-file", a.net), ("route-files", a.routes), ("additional-files", a.additional)) if v}
    cfg = inputs.read_sumocfg(a.sumocfg, given) if a.sumocfg else None
    net = a.net or (cfg.net if cfg else None)
    if not net:
        raise InputError("--net is required (or a --sumocfg whose config names a net-file)" if not cfg else
                         f"the SUMO config {a.sumocfg} names no net-file; give --net")
    routes = _file_list(a.routes) if a.routes else (cfg.routes if cfg else ())
    additional = _file_list(a.additional) if a.additional else (cfg.additional if cfg else ())
    begin = a.begin if a.begin is not None else (cfg.begin_s if cfg else 0.0)
    if cfg and cfg.ignored:
        print(f"cosim sim: note: options of {a.sumocfg} not used (cosim sets its own): {', '.join(cfg.ignored)}")
    return net, routes, additional, begin


def _process_age_s() -> float:
    """Seconds since this process started (Linux /proc; else since cosim.cli was imported)."""
    try:
        with open("/proc/self/stat") as f:
            start_ticks = float(f.read().rsplit(")", 1)[1].split()[19])
        with open("/proc/uptime") as f:
            uptime = float(f.read().split()[0])
        return max(uptime - start_ticks / os.sysconf("SC_CLK_TCK"), 0.0)
    except (OSError, ValueError, IndexError):
        return time.perf_counter() - _T_IMPORT


def _print_timing(phase: dict, log, out: str) -> None:
    """The whole command's wall time and real-time factor, phase by phase (also in the run's timing.json)."""
    from cosim.runio import write_json

    total = _process_age_s()
    sim_s = float(log.times_s[-1] - log.times_s[0]) if log.times_s else 0.0
    phase["other (writing files, summaries)"] = max(total - sum(phase.values()), 0.0)
    cells = ", ".join(f"{k} {v:.2f} s" for k, v in phase.items())
    print(f"  whole command {total:.2f} s for {sim_s:.1f} s simulated ({sim_s / max(total, 1e-9):.1f}x real time): {cells}")
    write_json(os.path.join(out, "timing.json"), {"whole_command_s": total, "simulated_s": sim_s,
                                                  "phases_s": phase, "recording_in_rollout_s": log.stage_s.get("observers")})


def _scenarios_parser(sub) -> None:
    p = sub.add_parser("scenarios", help="list the scripted hard scenarios (or describe one)",
                       description="The catalogue of scripted, reactive scenarios. Without TYPE: the type names, one per "
                                   "line. With TYPE: what it does, what a net needs for it, its time limit and parameter "
                                   "ranges. With --net: where on that net it can happen (for --seed).")
    p.add_argument("type", nargs="?", default=None, help="a scenario type")
    p.add_argument("--net", default=None, help="show the place and ego route this type gets on this net")
    p.add_argument("--seed", type=int, default=0)


def cmd_scenarios(a: argparse.Namespace) -> int:
    from cosim.scenarios import CATALOGUE, describe, parse_spec, prepare

    if a.type is None:
        print("\n".join(CATALOGUE))
        return 0
    t, _ = parse_spec(a.type)
    print(describe(t))
    if a.net:
        from cosim.map import load_map

        ps = prepare(a.type, load_map(a.net), a.seed)
        print(f"  on {a.net} (seed {a.seed}): ego route {' '.join(ps.placement.ego_route)}")
        print(f"  site: {ps.placement.site}   parameters: {ps.params}")
    return 0


def _score_plan_parser(sub) -> None:
    p = sub.add_parser("score-plan", help="score one frame's trajectory from a JSON scene (no SUMO)",
                       description="Score a plan against a self-contained JSON scene (map polygons, route, ego state, "
                                   "agents over 4 s, red lights, the plan, the EP reference, optionally the human plan, "
                                   "the previous frame's plan and the ego history) and print every NAVSIM subscore, "
                                   "EPDMS and PDMS as JSON. The format is documented in docs/score-plan.md.")
    p.add_argument("--scene", required=True, help="scene JSON file")
    p.add_argument("--out", default=None, help="also write the result to this JSON file")


def cmd_score_plan(a: argparse.Namespace) -> int:
    import json

    from cosim.runio import write_json
    from cosim.scoring.scene_json import main_score_plan

    result = main_score_plan(a.scene)
    print(json.dumps(result, indent=2))
    if a.out:
        write_json(a.out, result)
    return 0


def _progress(seconds: float):
    from tqdm import tqdm

    bar = tqdm(total=int(round(seconds * 10)), unit="step", leave=False)

    def update(log, step):
        bar.update(1)
        if step + 1 >= bar.total:
            bar.close()
    return update


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="cosim", description=DESCRIPTION,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    _sim_parser(sub)
    _score_plan_parser(sub)
    _scenarios_parser(sub)
    commands = {"sim": cmd_sim, "score-plan": cmd_score_plan, "scenarios": cmd_scenarios}
    # --- batch subcommand (issue #6): cosim/batch/cli.py ---
    from cosim.batch.cli import add_parser as _batch_parser, cmd_batch
    _batch_parser(sub)
    commands["batch"] = cmd_batch
    # --- end batch ---
    # --- replay subcommand (issue #5): cosim/recording/cli.py ---
    from cosim.recording.cli import add_replay_parser, cmd_replay
    add_replay_parser(sub)
    commands["replay"] = cmd_replay
    # --- end replay ---
    a = parser.parse_args(argv)
    try:
        return commands[a.command](a)
    except InputError as e:
        print(f"cosim: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130


def run() -> None:
    """The `cosim` command (and `python -m cosim`): main(), then the process ends as the interpreter would end it,
    without the teardown of every module and object that follows (~0.15 s a command, measured: the libraries'
    own finalisers included), which writes nothing: its non-daemon threads are joined and its exit handlers run
    first (the recorder's crash-safety close, multiprocessing's children), the standard streams flushed."""
    sys.stdout, sys.stderr = _PipeSafe(sys.stdout), _PipeSafe(sys.stderr)
    rc = main()
    exit_now(rc)


class _PipeSafe:
    """A standard stream that outlives its reader (`cosim sim ... | head`): once the pipe is closed, what is printed
    goes to /dev/null and the command finishes its work (scoring, the recording, its files) instead of ending on
    a BrokenPipeError at its next print."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text: str) -> int:
        try:
            return self._stream.write(text)
        except BrokenPipeError:
            self._to_devnull()
            return len(text)

    def flush(self) -> None:
        try:
            self._stream.flush()
        except BrokenPipeError:
            self._to_devnull()

    def _to_devnull(self) -> None:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, self._stream.fileno())
        os.close(devnull)

    def __getattr__(self, name: str):
        return getattr(self._stream, name)


def exit_now(rc: int | None) -> None:
    """End this process with exit status rc as Python's exit does, skipping the interpreter's teardown."""
    import atexit
    import threading

    for t in threading.enumerate():
        if t is not threading.main_thread() and not t.daemon:
            t.join()
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a closed pipe (`| head`), a closed stream: nothing more can reach it
            pass
    os._exit(0 if rc is None else rc if isinstance(rc, int) else 1)  # sys.exit's reading of a status


if __name__ == "__main__":
    run()
