"""The SUMO world: the only module that imports libsumo.

Background traffic is SUMO's own drivers; the ego is a real SUMO vehicle. When the ego is
controlled by a planner it is moved to the controller's pose every step (platform-notes §1:
moveToXY with keepRoute=2 every step, speed mode 0, lane-change mode 0, high speedFactor), so
followers brake for it and crossing traffic yields to it. When it is not (the `expert`), SUMO's
driver drives it along its route and the world only reads it back.
"""

from __future__ import annotations

import contextlib
import math
import os
import sys
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from cosim.errors import InputError
from cosim.types import AgentStates, agent_type_of_vclass
from cosim.vehicle import PACIFICA, sumo_angle_to_yaw_float, yaw_to_sumo_angle_float

EGO_ID = "ego"
EXPERT_ACCEL_MPS2 = 1.8
EXPERT_DECEL_MPS2 = 3.0
EXPERT_LANE_CHANGE_MODE = 0b011000000101  # strategic + cooperative only (SUMO's default is 1621)
EGO_MAX_DECEL_MPS2 = 4.05  # NAVSIM comfort bound; followers keep their gap for this braking (platform-notes §1)


@contextlib.contextmanager
def _quiet_stdout():
    """libsumo prints a harmless pyarrow warning on import (platform-notes §2), SUMO its start-up notes: keep the
    CLI clean."""
    try:
        saved = os.dup(1)
    except OSError:
        yield
        return
    sys.stdout.flush()
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    try:
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)


def _sumo_home() -> None:
    """SUMO_HOME (and PROJ_LIB) as libsumo's package sets them on import, from the sumo-data / eclipse-sumo wheels."""
    if os.environ.get("SUMO_HOME"):
        return
    try:
        import sumo_data  # a namespace package: its folder is SUMO's data home

        home = list(sumo_data.__path__)[0]
    except ImportError:
        try:
            import sumo

            home = sumo.SUMO_HOME
        except (ImportError, AttributeError):
            return
    os.environ["SUMO_HOME"] = home
    if not os.environ.get("PROJ_LIB") and not os.environ.get("PROJ_DATA"):
        os.environ["PROJ_LIB"] = os.environ["PROJ_DATA"] = os.path.join(home, "data", "proj")


def _import_libsumo():
    """(libsumo's API, traci's constants) without running the libsumo package's __init__.

    Why: that __init__ imports traci (and through it sumolib, urllib, ssl, email), importlib.metadata for two version
    strings, and asks for pyarrow's version to print a warning, none of which this module uses: 0.08-0.27 s of every
    process's start-up (alternating imports). Its API is the SWIG module libsumo.libsumo, which the __init__
    re-exports; the wrappers it adds there (step listeners, tracing) are not used here, so start / simulationStep /
    close are the SWIG calls they wrap. The bare package entry is taken out of sys.modules again: a later
    `import libsumo` elsewhere runs the real __init__ on the same extension (the same simulation). Any surprise (another
    libsumo layout): the plain import."""
    import importlib.util
    import types

    spec = importlib.util.find_spec("libsumo")
    tspec = importlib.util.find_spec("traci")
    if spec is None or spec.submodule_search_locations is None or tspec is None or "libsumo" in sys.modules:
        raise ImportError("libsumo is already imported, or not a package")
    _sumo_home()
    sys.modules["libsumo"] = importlib.util.module_from_spec(spec)  # the package, its __init__ not run
    try:
        api = importlib.import_module("libsumo.libsumo")
    finally:
        del sys.modules["libsumo"]
    cspec = importlib.util.spec_from_file_location(
        "cosim._traci_constants", os.path.join(list(tspec.submodule_search_locations)[0], "constants.py"))
    tc = importlib.util.module_from_spec(cspec)
    cspec.loader.exec_module(tc)  # plain constants, no imports
    sim = api.simulation
    return types.SimpleNamespace(
        start=sim.start, simulationStep=sim.step, close=sim.close, TraCIException=api.TraCIException,
        vehicle=api.vehicle, simulation=sim, person=api.person, lane=api.lane, route=api.route,
        trafficlight=api.trafficlight), tc


with _quiet_stdout():
    try:
        traci, tc = _import_libsumo()
    except Exception:  # noqa: BLE001 - another libsumo layout: the package as it is
        import libsumo as traci  # noqa: E402
        from libsumo import constants as tc  # noqa: E402

PERSON_VARS = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED]


def _try_start(args: list[str]) -> str | None:
    """traci.start(args); None when SUMO started, else its first error line (SUMO's own stderr is kept off
    the terminal, so that the CLI reports one line)."""
    import tempfile

    with tempfile.TemporaryFile() as log:
        sys.stderr.flush()
        try:
            saved = os.dup(2)
        except OSError:  # no stderr to keep clean
            saved = None
        if saved is None:
            try:
                with _quiet_stdout():
                    traci.start(args)
                return None
            except Exception as e:
                return (str(e).strip().splitlines() or [type(e).__name__])[-1]
        os.dup2(log.fileno(), 2)
        try:
            with _quiet_stdout():
                traci.start(args)
            return None
        except Exception as e:  # libsumo raises TraCIException("Process Error") or a generic error
            generic = (str(e).strip().splitlines() or [type(e).__name__])[-1]
        finally:
            os.dup2(saved, 2)
            os.close(saved)
        log.seek(0)
        lines = [ln.strip() for ln in log.read().decode(errors="replace").splitlines()]
    errors = [ln.removeprefix("Error: ") for ln in lines if ln.startswith("Error:")]
    return errors[0] if errors else generic


@dataclass(frozen=True)
class WorldConfig:
    net_path: str
    route_files: tuple[str, ...] = ()
    additional_files: tuple[str, ...] = ()
    seed: int = 0
    step_s: float = 0.1
    warmup_s: float = 30.0  # background traffic fills the network before the ego appears
    begin_s: float = 0.0  # SUMO's begin time (a config's <begin>); the warm-up starts here
    controlled_ego: bool = True
    lanechange_duration_s: float = 3.0  # smooth background lane changes (platform-notes §1)
    extra_args: tuple[str, ...] = ()

    def sumo_args(self, additional: tuple[str, ...] | list[str]) -> list[str]:
        """SUMO's command line for this world with these additional files (the bench's bare baseline uses it
        too, so both step the same simulation)."""
        # libsumo runs in this process: the program name is never executed (sumolib.checkBinary cost 0.1 s of imports)
        args = ["sumo", "-n", self.net_path, "--begin", repr(float(self.begin_s)),
                "--step-length", str(self.step_s), "--seed", str(self.seed),
                "--time-to-teleport", "-1", "--collision.action", "warn", "--collision.check-junctions", "false",
                "--lanechange.duration", str(self.lanechange_duration_s),
                "--no-step-log", "true", "--no-warnings", "true", "--ignore-route-errors", "true",
                "--default.action-step-length", str(self.step_s)]
        if self.route_files:
            args += ["-r", ",".join(self.route_files)]
        args += list(self.extra_args)
        if additional:
            args += ["-a", ",".join(additional)]
        return args


@dataclass(frozen=True)
class EgoReadout:
    """The ego as SUMO sees it after a step (rear axle derived from SUMO's front bumper)."""

    rear_xy_m: np.ndarray  # (2,)
    yaw_rad: float
    speed_mps: float
    accel_mps2: float
    road_id: str
    lane_id: str


@dataclass(frozen=True)
class Snapshot:
    time_s: float
    ego: EgoReadout
    agents: AgentStates
    tls_states: tuple[str, ...]  # per MapData.tls_ids, SUMO's red-yellow-green string
    teleports: int  # cumulative
    sumo_collisions: int  # cumulative, SUMO's own detector (informational only)


class EgoLost(Exception):
    """The rollout cannot go on: the reason says why (ego left the network, removed, ...)."""


@dataclass
class World:
    READOUT_RADIUS_M = 120.0
    MATCH_RADIUS_M = 10.0  # moveToXY's lane search radius (measured: 49 -> 27 us a call on the junction)

    cfg: WorldConfig
    tls_ids: tuple[str, ...] = ()
    # edge id -> edges that may follow it; keeps the controlled ego's SUMO route from running out
    continuation: Callable[[str], list[str]] | None = None
    _uids: dict = field(default_factory=dict)
    _static: dict = field(default_factory=dict)
    _teleports: int = 0
    _collisions: int = 0
    _running: bool = False
    _route_len: int = 0
    _last_road: str = ""
    _off_lane: bool = False
    sumo_step_s: float = 0.0  # time spent inside SUMO's own simulationStep (for the benchmark)
    script: object | None = None  # a cosim.scenarios Script: its commands are executed here after each step
    _props: dict = field(default_factory=dict)  # pid -> PlaceProp (cones, scripted pedestrians)
    _pending: list = field(default_factory=list)  # commands waiting for their vehicle to enter
    _braking_for_prop: bool = False  # the expert is braking for a prop SUMO cannot see
    ego_id: str = EGO_ID  # the ego's SUMO id: "ego" when inserted, the demand vehicle's id after take_over
    _taken_over: bool = False

    # ---- lifecycle -------------------------------------------------------------------------
    def start(self) -> None:
        ego_types = self._ego_types_file()
        try:
            self._start_sumo(ego_types)
        finally:  # SUMO has read it (or failed): one file per start would pile up in the temp folder
            with contextlib.suppress(OSError):
                os.remove(ego_types)
        self._running = True
        self._taken_over = False
        self.ego_id = EGO_ID
        self._uids.clear()
        self._static.clear()
        self._props.clear()
        self._pending.clear()
        self._braking_for_prop = False
        self._teleports = self._collisions = 0
        self._last_road = ""

    def _start_sumo(self, ego_types: str) -> None:
        args = self.cfg.sumo_args([*self.cfg.additional_files, ego_types])
        if self._running:
            self.close()
        err = _try_start(args)
        if err is not None:
            # name the additional file (traffic-light programs, vTypes, detectors, ...) SUMO rejects: the one
            # without which it starts
            for f in self.cfg.additional_files:
                rest = [a for a in self.cfg.additional_files if a != f]
                if _try_start(args[:-1] + [",".join([*rest, ego_types])]) is None:
                    traci.close()
                    raise InputError(f"SUMO rejects the additional file {f}: {err}")
            raise InputError(f"SUMO refused the scenario: {err}")

    @staticmethod
    def _ego_types_file() -> str:
        """The ego's vTypes: a Pacifica box; the expert drives it with SUMO's IDM (continuous
        acceleration, unlike Krauss' step changes) as a comfortable human: 1.8 m/s² up (SUMO's
        default 2.6 exceeds NAVSIM's 2.40 m/s² bound), 3 m/s² braking, no driver imperfection."""
        import tempfile

        p = PACIFICA
        common = (f'vClass="passenger" length="{p.length_m}" width="{p.width_m}" height="{p.height_m}" '
                  f'minGap="2.5" speedFactor="1" speedDev="0" color="255,40,40"')
        xml = (f'<additional>\n  <vType id="cosim_ego" {common} sigma="0" accel="3.0" '
               f'decel="{EGO_MAX_DECEL_MPS2}" apparentDecel="{EGO_MAX_DECEL_MPS2}"/>\n'
               f'  <vType id="cosim_ego_expert" {common} carFollowModel="IDM" accel="{EXPERT_ACCEL_MPS2}" '
               f'decel="{EXPERT_DECEL_MPS2}" apparentDecel="{EXPERT_DECEL_MPS2}" tau="1.2"/>\n'
               '  <vType id="cosim_scenario_car" vClass="passenger" length="4.6" width="1.9" minGap="2.5" accel="2.6" '
               'decel="4.5" emergencyDecel="9.0" sigma="0" speedFactor="1" speedDev="0" color="255,200,0"/>\n'
               '</additional>\n')
        path = os.path.join(tempfile.gettempdir(), f"cosim_ego_types_{os.getpid()}.add.xml")
        with open(path, "w") as f:
            f.write(xml)
        return path

    def close(self) -> None:
        if self._running:
            with contextlib.suppress(Exception):
                traci.close()
        self._running = False

    # ---- ego ---------------------------------------------------------------------------------
    def insert_ego(self, route_edges: tuple[str, ...], max_wait_s: float = 60.0) -> Snapshot:
        """Run the warm-up, insert the ego on its route and step until it is in the network (after take_over: take
        control of that vehicle where it is now)."""
        if not self._taken_over:
            self._add_ego(route_edges, max_wait_s)
        self._control_ego()
        snap = self._snapshot()
        self._run_script(snap)
        return snap

    def take_over(self, vid: str, not_before_s: float | None = None, max_wait_s: float = 600.0) -> tuple[str, ...]:
        """Run the warm-up, then wait until vehicle `vid` of the demand has departed (and the time is
        `not_before_s`, SUMO time, if given) and is on a normal edge; it becomes the ego. Returns its remaining
        route (the ego route). A vehicle that has not appeared within max_wait_s after that, or that has already
        left, is an InputError."""
        self._advance(self.cfg.warmup_s)
        v = traci.vehicle
        t_from = max(traci.simulation.getTime(), not_before_s if not_before_s is not None else -np.inf)
        seen = False
        while True:
            t = traci.simulation.getTime()
            present = vid in v.getIDList()
            seen = seen or present
            if present and t >= t_from - 1e-6 and not v.getRoadID(vid).startswith(":"):
                break
            if seen and not present:
                raise InputError(f"--ego-id {vid}: the vehicle left the simulation at {t:.1f} s, before the takeover "
                                 f"(at {t_from:.1f} s; take it over earlier: --warmup, --takeover-s)")
            if t > t_from + max_wait_s:
                raise InputError(f"--ego-id {vid}: the vehicle never departed (not in the simulation by {t:.1f} s, "
                                 f"{max_wait_s:.0f} s after the takeover time {t_from:.1f} s)")
            traci.simulationStep()
            self._teleports += traci.simulation.getStartingTeleportNumber()
        route = v.getRoute(vid)
        remaining = tuple(route[v.getRouteIndex(vid):])
        self.ego_id, self._taken_over = vid, True
        p = PACIFICA  # the scored ego box; SUMO's front bumper stays where it is
        if self.cfg.controlled_ego:
            v.setType(vid, "cosim_ego")  # the inserted ego's type: a Pacifica, its braking as followers expect
            ext = self.continuation(remaining[-1]) if self.continuation else []
            with contextlib.suppress(traci.TraCIException):
                v.setRoute(vid, list(remaining) + list(ext))  # the ego's SUMO route must not run out (as inserted)
        else:  # SUMO's driver keeps driving it along its own route; only its box becomes the ego's
            v.setLength(vid, p.length_m)
            v.setWidth(vid, p.width_m)
            v.setLaneChangeMode(vid, EXPERT_LANE_CHANGE_MODE)  # the same human reference as an inserted expert
        self._route_len = len(v.getRoute(vid))
        return remaining

    def _add_ego(self, route_edges: tuple[str, ...], max_wait_s: float) -> None:
        self._advance(self.cfg.warmup_s)
        ego_type = "cosim_ego" if self.cfg.controlled_ego else "cosim_ego_expert"
        route_edges = list(route_edges) + (self.continuation(route_edges[-1]) if self.continuation else [])
        self._route_len = len(route_edges)
        try:
            traci.route.add("cosim_ego_route", route_edges)
            # a few metres into the first edge, so that the whole box starts on the road
            first_len = traci.lane.getLength(f"{route_edges[0]}_0")
            depart_pos = min(PACIFICA.length_m + 5.0, 0.5 * first_len)
            traci.vehicle.add(EGO_ID, "cosim_ego_route", typeID=ego_type, depart="now",
                              departLane="best", departPos=f"{depart_pos:.2f}", departSpeed="max")
        except traci.TraCIException as e:
            raise InputError(f"cannot insert the ego on its route: {e}") from None
        waited = 0.0
        while EGO_ID not in traci.vehicle.getIDList():
            traci.simulationStep()
            waited += self.cfg.step_s
            if waited > max_wait_s:
                raise InputError(f"the ego could not enter its first edge '{route_edges[0]}' within {max_wait_s:.0f} s")
        if not self.cfg.controlled_ego:
            # the expert changes lanes only where its route needs it: no speed-gain or keep-right
            # changes, which NAVSIM's lane keeping (a centre line that does not follow them) penalises
            traci.vehicle.setLaneChangeMode(EGO_ID, EXPERT_LANE_CHANGE_MODE)

    def _control_ego(self) -> None:
        if self.cfg.controlled_ego:
            traci.vehicle.setSpeedMode(self.ego_id, 0)
            traci.vehicle.setLaneChangeMode(self.ego_id, 0)
            traci.vehicle.setSpeedFactor(self.ego_id, 2.0)  # SUMO must not clamp the reported speed
            traci.vehicle.setMaxSpeed(self.ego_id, 70.0)
        vars_ = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION]
        traci.vehicle.subscribeContext(self.ego_id, tc.CMD_GET_VEHICLE_VARIABLE, self.READOUT_RADIUS_M, vars_)
        # the ego's own readout in one call per step
        traci.vehicle.subscribe(self.ego_id, vars_ + [tc.VAR_ROAD_ID, tc.VAR_LANE_ID])
        # persons: a variable subscription each (all read in one call per step), not a second context
        # subscription on the ego, which makes libsumo mix persons into the vehicle context results; those
        # departing later are subscribed in the step they depart
        for pid in traci.person.getIDList():
            traci.person.subscribe(pid, PERSON_VARS)

    def step(self, ego_rear_state: np.ndarray | None = None) -> Snapshot:
        """Move the controlled ego to `ego_rear_state` (x, y, yaw, v, ...) for the end of this step and advance 0.1 s."""
        if self.cfg.controlled_ego:
            if ego_rear_state is None:
                raise ValueError("a controlled ego needs its next state every step")
            if self._off_lane and traci.vehicle.getRouteIndex(self.ego_id) >= len(traci.vehicle.getRoute(self.ego_id)) - 1:
                # SUMO 1.28 segfaults stepping an off-lane (moveToXY keepRoute=2) vehicle on its route's last
                # edge (measured: arterial, generated traffic, seed 2000); end the rollout before that step
                raise EgoLost("ego left the road network (off every lane at the end of its SUMO route)")
            x, y, yaw, v = np.asarray(ego_rear_state, dtype=float)[:4].tolist()
            d = PACIFICA.front_length_m
            fx, fy = x + d * math.cos(yaw), y + d * math.sin(yaw)  # rear_axle_to_front on floats
            try:
                traci.vehicle.setPreviousSpeed(self.ego_id, max(v, 0.0))
                # lanes are searched within MATCH_RADIUS_M, not SUMO's 100 m: a lane is assigned only within about a
                # lane width of the ego anyway (farther it is off every lane either way), at half the call's cost
                traci.vehicle.moveToXY(self.ego_id, "", -1, fx, fy, yaw_to_sumo_angle_float(yaw), keepRoute=2,
                                       matchThreshold=self.MATCH_RADIUS_M)
            except traci.TraCIException as e:
                raise EgoLost(f"ego left the road network ({e})") from None
        t0 = time.perf_counter()
        traci.simulationStep()
        self.sumo_step_s += time.perf_counter() - t0
        self._teleports += traci.simulation.getStartingTeleportNumber()
        self._collisions += traci.simulation.getCollidingVehiclesNumber()
        if self.ego_id in traci.simulation.getArrivedIDList():
            raise EgoLost("SUMO removed the ego (it reached the end of its SUMO route)")
        snap = self._snapshot()
        if self.cfg.controlled_ego:
            self._keep_route_alive(snap.ego.road_id)
            self._off_lane = not snap.ego.lane_id
        self._run_script(snap)
        return snap

    def _keep_route_alive(self, road: str) -> None:
        # moveToXY(keepRoute=2) replaces the ego's SUMO route by the edge it lands on when that edge is
        # off-route; at that edge's end SUMO would retire the ego. Extend the route before that happens.
        if not road or road.startswith(":") or self.continuation is None or road == self._last_road:
            return
        self._last_road = road
        if traci.vehicle.getRouteIndex(self.ego_id) < self._route_len - 1:
            return
        ext = self.continuation(road)
        if ext:
            with contextlib.suppress(traci.TraCIException):
                traci.vehicle.setRoute(self.ego_id, [road] + ext)
                self._route_len = 1 + len(ext)

    # ---- scripted scenarios (cosim/scenarios): their commands, executed in SUMO -----------------------
    def _run_script(self, snap: Snapshot) -> None:
        if self.script is None:
            return
        actors = {}
        live = set(traci.vehicle.getIDList())
        for vid in self.script.watch:
            if vid in live:
                x, y = traci.vehicle.getPosition(vid)
                actors[vid] = (x, y, traci.vehicle.getSpeed(vid), traci.vehicle.getLaneID(vid),
                               traci.vehicle.getLanePosition(vid))
        from cosim.scenarios.base import View

        view = View(snap.time_s, snap.ego.rear_xy_m, snap.ego.yaw_rad, snap.ego.speed_mps, snap.ego.lane_id,
                    actors, snap.tls_states)
        pending, self._pending = self._pending, []
        for cmd in pending + list(self.script.step(view)):
            self._execute(cmd, live)
        if not self.cfg.controlled_ego:
            self._expert_sees_props(snap)

    def _expert_sees_props(self, snap: Snapshot) -> None:
        """SUMO's driver cannot see what SUMO does not know (cones, a scripted pedestrian): the expert
        brakes (at its 3 m/s²) for one in its corridor within its stopping distance, like a human."""
        e = snap.ego
        near = False
        if self._props:
            u = np.array([np.cos(e.yaw_rad), np.sin(e.yaw_rad)])
            p = np.array([[q.x_m, q.y_m, q.yaw_rad, q.speed_mps, q.width_m] for q in self._props.values()])  # (P, 5)
            t = np.array([0.0, 0.5, 1.0, 1.5, 2.0])[:, None]  # where each is now and walks to in the next 2 s
            x = p[:, 0] + t * p[:, 3] * np.cos(p[:, 2]) - e.rear_xy_m[0]  # (5, P)
            y = p[:, 1] + t * p[:, 3] * np.sin(p[:, 2]) - e.rear_xy_m[1]
            ahead, lat = x * u[0] + y * u[1], -x * u[1] + y * u[0]
            reach = e.speed_mps ** 2 / (2 * EXPERT_DECEL_MPS2) + PACIFICA.front_length_m + 6.0 + t * e.speed_mps
            near = bool(((ahead > 0.0) & (ahead < reach) & (np.abs(lat) < 0.5 * (PACIFICA.width_m + p[:, 4]) + 0.6)).any())
        if near:
            traci.vehicle.setSpeed(self.ego_id, max(e.speed_mps - EXPERT_DECEL_MPS2 * self.cfg.step_s, 0.0))
            self._braking_for_prop = True
        elif self._braking_for_prop:
            traci.vehicle.setSpeed(self.ego_id, -1.0)
            self._braking_for_prop = False

    def _execute(self, cmd, live: set) -> None:
        from cosim.scenarios import base as sc

        v = traci.vehicle
        try:
            if isinstance(cmd, sc.AddVehicle):
                route_id = f"cosim_route_{cmd.vid}"
                traci.route.add(route_id, list(cmd.route_edges))
                limit = traci.lane.getMaxSpeed(f"{cmd.route_edges[0]}_{cmd.lane}")
                v.add(cmd.vid, route_id, typeID="cosim_scenario_car", depart="now", departLane=str(cmd.lane),
                      departPos=f"{max(cmd.pos_m, 0.0):.2f}", departSpeed=f"{min(max(cmd.speed_mps, 0.0), limit):.2f}")
                v.setLength(cmd.vid, cmd.length_m)
                v.setWidth(cmd.vid, cmd.width_m)
                if cmd.speed_mode is not None:
                    v.setSpeedMode(cmd.vid, cmd.speed_mode)
                if cmd.lane_change_mode is not None:
                    v.setLaneChangeMode(cmd.vid, cmd.lane_change_mode)
                live.add(cmd.vid)  # SUMO takes a SetSpeed for a vehicle waiting for its insertion
            elif isinstance(cmd, sc.SetSpeed):
                if cmd.vid in live:
                    v.setSpeed(cmd.vid, cmd.speed_mps)
                    if cmd.speed_mps < 0:
                        v.setSpeedMode(cmd.vid, 31)
                        v.setLaneChangeMode(cmd.vid, 1621)
            elif isinstance(cmd, sc.ChangeLane):
                if cmd.vid in live:
                    v.changeLane(cmd.vid, cmd.lane, cmd.duration_s)
                else:
                    self._pending.append(cmd)  # it has not entered yet
            elif isinstance(cmd, sc.CloseLane):
                traci.lane.setDisallowed(cmd.lane_id, ["passenger", "truck", "trailer", "bus", "coach", "delivery",
                                                       "motorcycle", "moped", "taxi", "evehicle", "emergency"])
                if self.cfg.controlled_ego:  # the planner may drive into the work zone: moveToXY must still map it
                    v.setVehicleClass(self.ego_id, "ignoring")
            elif isinstance(cmd, sc.SwitchLight):
                if not self._switch_light(cmd) and self.script is not None:
                    # the script logged its intent; the log must not claim a switch that did not happen
                    self.script.note(traci.simulation.getTime(), "light not switched: no phase of its program qualifies",
                                     tls=self.tls_ids[cmd.tls], link=cmd.link, wanted=cmd.states)
            elif isinstance(cmd, sc.PlaceProp):
                self._props[cmd.pid] = cmd
            elif isinstance(cmd, sc.RemoveProp):
                self._props.pop(cmd.pid, None)
        except traci.TraCIException as e:
            raise InputError(f"the scenario could not {type(cmd).__name__} ({e})") from None

    def _switch_light(self, cmd) -> bool:
        """Whether a phase qualified (and was started)."""
        tid = self.tls_ids[cmd.tls]
        prog = traci.trafficlight.getProgram(tid)
        logic = next((lg for lg in traci.trafficlight.getAllProgramLogics(tid) if lg.programID == prog), None)
        if logic is None:
            return False
        states = [ph.state for ph in logic.phases]
        for want in cmd.states:
            for i, st in enumerate(states):
                if st[cmd.link] == want and (cmd.other_link < 0 or st[cmd.other_link] in cmd.other_states):
                    traci.trafficlight.setPhase(tid, i)
                    if cmd.hold_s > 0:
                        traci.trafficlight.setPhaseDuration(tid, cmd.hold_s)
                    return True
        return False

    def _props_as_agents(self) -> AgentStates | None:
        if not self._props:
            return None
        ps = list(self._props.values())
        uid = np.array([self._prop_uid(p) for p in ps], int)
        f = np.array([[p.x_m, p.y_m, p.yaw_rad, p.speed_mps, p.length_m, p.width_m] for p in ps], float)
        return AgentStates(uid, f[:, :2], f[:, 2], f[:, 3], np.zeros(len(ps)), f[:, 4], f[:, 5],
                           np.array([p.kind for p in ps], np.int8))

    def _prop_uid(self, p) -> int:
        key = f"prop:{p.pid}"
        if key not in self._static:
            self._static[key] = (len(self._static) + 1, p.length_m, p.width_m, int(p.kind))
        return self._static[key][0]

    # ---- readout -----------------------------------------------------------------------------
    def _advance(self, seconds: float) -> None:
        for _ in range(int(round(seconds / self.cfg.step_s))):
            traci.simulationStep()
            self._teleports += traci.simulation.getStartingTeleportNumber()

    def _uid(self, sid: str, is_person: bool) -> tuple[int, float, float, int]:
        st = self._static.get(sid)
        if st is None:
            dom = traci.person if is_person else traci.vehicle
            vclass = "pedestrian" if is_person else dom.getVehicleClass(sid)
            st = (len(self._static) + 1, dom.getLength(sid), dom.getWidth(sid), int(agent_type_of_vclass(vclass)))
            self._static[sid] = st
        return st

    def _snapshot(self) -> Snapshot:
        v = traci.vehicle
        ego = v.getSubscriptionResults(self.ego_id)
        if not ego:
            raise EgoLost("the ego is no longer in the simulation")
        res = v.getContextSubscriptionResults(self.ego_id)
        if self.ego_id not in res:  # SUMO occasionally skips a context update (ego on some internal lanes)
            res = self._vehicles_near()
        res.pop(self.ego_id, None)
        pres = self._persons_near(ego[tc.VAR_POSITION])
        agents = self._agents(res, pres)
        props = self._props_as_agents()
        if props is not None:
            agents = AgentStates.concat(agents, props) if len(agents) else props
        eyaw = sumo_angle_to_yaw_float(ego[tc.VAR_ANGLE])
        (fx, fy), d = ego[tc.VAR_POSITION], PACIFICA.front_length_m
        rear = np.array([fx - d * math.cos(eyaw), fy - d * math.sin(eyaw)])  # front_to_rear_axle on floats
        ego_ro = EgoReadout(rear, eyaw, ego[tc.VAR_SPEED], ego[tc.VAR_ACCELERATION],
                            ego[tc.VAR_ROAD_ID], ego[tc.VAR_LANE_ID])
        tls = tuple(traci.trafficlight.getRedYellowGreenState(t) for t in self.tls_ids)
        return Snapshot(traci.simulation.getTime(), ego_ro, agents, tls, self._teleports, self._collisions)

    def _persons_near(self, ego_xy) -> dict:
        """The persons within READOUT_RADIUS_M of the ego (position, angle, speed), from their subscriptions:
        two calls a step instead of three getters a person (measured on the junction: ~33 us a step)."""
        for pid in traci.simulation.getDepartedPersonIDList():
            traci.person.subscribe(pid, PERSON_VARS)
        res = traci.person.getAllSubscriptionResults()
        if not res:
            return res
        ex, ey = ego_xy
        r2, pos = World.READOUT_RADIUS_M ** 2, tc.VAR_POSITION
        return {i: r for i, r in res.items() if (r[pos][0] - ex) ** 2 + (r[pos][1] - ey) ** 2 <= r2}

    def _vehicles_near(self) -> dict:
        """The context subscription's result read with getters (for the steps where SUMO skips it)."""
        v = traci.vehicle
        ego = np.array(v.getPosition(self.ego_id))
        out = {}
        for i in v.getIDList():
            p = v.getPosition(i)
            if (p[0] - ego[0]) ** 2 + (p[1] - ego[1]) ** 2 <= World.READOUT_RADIUS_M ** 2:
                out[i] = {tc.VAR_POSITION: p, tc.VAR_ANGLE: v.getAngle(i), tc.VAR_SPEED: v.getSpeed(i),
                          tc.VAR_ACCELERATION: v.getAcceleration(i)}
        return out

    def _agents(self, veh: dict, per: dict) -> AgentStates:
        n = len(veh) + len(per)
        if n == 0:
            return AgentStates.empty()
        P, A, V, ACC = tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION
        # one pass on floats, then one array each for the per-step and the static columns: SUMO reports the front
        # bumper centre, the box centre is half a length behind it. sumo_angle_to_yaw_float and math's cos / sin
        # are numpy's bits (tests/test_vehicle_floats.py), so the boxes are those of the same steps on arrays
        # (~15 numpy calls a step, which SUMO's step between two of ours leaves cold)
        dyn, st = [], []
        add_dyn, add_st = dyn.extend, st.extend
        static = self._static
        cos, sin, rad, pi, two_pi = math.cos, math.sin, math.radians, math.pi, 2.0 * math.pi
        for rows, is_person in ((veh, False), (per, True)):
            for sid, r in rows.items():
                s = static.get(sid) or self._uid(sid, is_person)
                x, y = r[P]
                yaw = (rad(90.0 - r[A]) + pi) % two_pi - pi  # sumo_angle_to_yaw_float, inline
                half = s[1] / 2
                add_dyn((x - half * cos(yaw), y - half * sin(yaw), yaw, r[V], r.get(ACC, 0.0)))
                add_st(s)
        dyn = np.array(dyn, float).reshape(n, 5)
        st = np.array(st, float).reshape(n, 4)
        return AgentStates(st[:, 0].astype(int), dyn[:, :2].copy(), dyn[:, 2].copy(), dyn[:, 3].copy(),
                           dyn[:, 4].copy(), st[:, 1], st[:, 2], st[:, 3].astype(np.int8))

    def agent_names(self) -> dict[int, str]:
        return {v[0]: k for k, v in self._static.items()}


# ---- what the bench and the batch ask of SUMO (the libsumo handle never leaves this module) ----------
def close_leftover_simulation() -> None:
    """A reused worker (Ray) must not inherit a simulation an earlier run left loaded."""
    with contextlib.suppress(Exception):
        if traci.simulation.isLoaded():
            traci.close()


def bare_stepping(net: str, routes: list[str], additional: list[str], seed: int, warmup_s: float, seconds: float,
                  between_steps: Callable[[], None] | None = None) -> dict:
    """The bench's baseline: the same scenario stepped by bare libsumo (no ego, no readout); ms per step of
    simulationStep alone. between_steps: work run between two steps, outside the timing (what an evaluator does
    there evicts SUMO's data from the caches)."""
    traci.start(WorldConfig(net, tuple(routes), tuple(additional), seed=seed).sumo_args(list(additional)))
    for _ in range(int(warmup_s * 10)):
        traci.simulationStep()
    n = int(seconds * 10)
    try:
        dt = 0.0
        for _ in range(n):
            t0 = time.perf_counter()
            traci.simulationStep()
            dt += time.perf_counter() - t0
            if between_steps is not None:
                between_steps()
        count = traci.vehicle.getIDCount()
    finally:
        traci.close()
    return {"step_ms": 1000 * dt / n, "vehicles_at_end": count}
