"""Suite files (TOML): networks x routes (or generated traffic) x seeds x planners x durations.

    name = "default"
    seconds = 60            # rollout length; a number or a list (each is a scenario)
    warmup_s = 30           # background traffic before the ego enters
    seeds = [2000, 2001]    # the scenario seeds
    human = true            # run the expert once per scenario as the human reference (penalty filter, EP, L2)
    timeout_s = 600         # wall-clock limit per run; a run past it is killed and recorded as failed
    planners = ["pdm", "idm", {spec = "momadv2:ssmq=off", label = "w/o SSM-Q", group = "components"}]

    [[scenarios]]           # one or more blocks; each may override seconds, warmup_s, seeds, planners
    net = "../networks/junction.net.xml"          # or nets = [...]
    routes = ["../routes/junction.rou.xml", "generated"]   # a .rou.xml, "generated" (default), or a list

    hard = ["cut-in", "dense-merge:headway_s=1.5"]   # scripted scenarios (cosim/scenarios), or "all";
                            # a type a net has no place for is skipped and listed in the summary

    [[scenarios]]           # instead of net/routes: a SUMO config (or a list of them), read as SUMO reads it
    sumocfg = "../scenarios/ingolstadt.sumocfg"   # its net-file, route-files, additional-files, begin

Relative paths are relative to the suite file (a config's own paths to the config). Nets and routes may be
gzipped. Every run is identified by a readable id `<net>-<routes|gen|config>-s<seed>-<seconds>s/<planner>`;
results, resume and the tables use it.
"""

from __future__ import annotations

import hashlib
import os
import re
import tomllib
from dataclasses import dataclass, field

from cosim import inputs
from cosim.errors import InputError

GENERATED = "generated"
_TOP_KEYS = {"name", "description", "seconds", "warmup_s", "seeds", "human", "timeout_s", "planners", "scenarios"}
_BLOCK_KEYS = {"net", "nets", "routes", "sumocfg", "seconds", "warmup_s", "seeds", "planners", "hard"}
_PLANNER_KEYS = {"spec", "label", "group"}


@dataclass(frozen=True)
class PlannerEntry:
    spec: str  # as the suite writes it (ids and tables use it)
    label: str  # what the tables show
    group: str | None = None  # ablation table the variant belongs to
    target: str = ""  # what make_planner gets: spec with a planner file's path made absolute

    @property
    def make_spec(self) -> str:
        return self.target or self.spec

    @property
    def slug(self) -> str:
        """The run id's planner part: the spec, with a planner file shown by its name only."""
        file, sep, cls = self.spec.rpartition(":")
        if sep and file.endswith(".py"):
            return _slug(f"{os.path.basename(file)[:-3]}:{cls}")
        return _slug(self.spec)


@dataclass(frozen=True)
class ScenarioKey:
    """One scenario: everything the rollout depends on except the planner."""

    net: str  # absolute path
    routes: str | tuple[str, ...] | None  # absolute path(s) (several: a SUMO config's), None = generated traffic
    seed: int
    seconds: float
    warmup_s: float
    scenario: str | None = None  # a scripted hard scenario, TYPE[:p=v,...]
    sumocfg: str | None = None  # the SUMO config the net, routes, additional files and begin come from
    additional: tuple[str, ...] = ()  # absolute paths
    begin_s: float = 0.0

    @property
    def scenario_type(self) -> str | None:
        return self.scenario.partition(":")[0] if self.scenario else None

    @property
    def net_name(self) -> str:
        return inputs.net_name(self.net)

    @property
    def routes_name(self) -> str:
        if self.sumocfg:
            return inputs.config_name(self.sumocfg)
        return "gen" if self.routes is None else inputs.routes_name(self.routes)

    @property
    def id(self) -> str:
        w = "" if self.warmup_s == 30.0 else f"-w{self.warmup_s:g}"
        h = "" if not self.scenario else "-" + _slug(self.scenario)
        return f"{self.net_name}-{self.routes_name}{h}-s{self.seed}-{self.seconds:g}s{w}"


@dataclass(frozen=True)
class Task:
    scenario: ScenarioKey
    planner: PlannerEntry

    @property
    def id(self) -> str:
        return f"{self.scenario.id}/{self.planner.slug}"


@dataclass
class Suite:
    path: str
    name: str
    description: str
    human: bool
    timeout_s: float
    tasks: list[Task]
    planners: list[PlannerEntry]  # in suite order, unique by spec
    scenarios: list[ScenarioKey]  # in suite order, unique
    text: str = field(repr=False, default="")
    skipped: list[str] = field(default_factory=list)  # hard scenarios a net has no place for, with why

    @property
    def digest(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()[:16]


def _slug(s: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.=+-]+", "_", s.replace(":", "__").replace(",", "_").replace("/", "_"))


def _err(path: str, msg: str) -> InputError:
    return InputError(f"suite {path}: {msg}")


def _list(v, what: str, path: str) -> list:
    v = v if isinstance(v, list) else [v]
    if not v:
        raise _err(path, f"'{what}' is empty")
    return v


def _planner_entry(p, path: str, base: str) -> PlannerEntry:
    from cosim.planners import available

    if isinstance(p, str):
        spec, label, group = p, p, None
    elif isinstance(p, dict):
        bad = set(p) - _PLANNER_KEYS
        if bad or "spec" not in p:
            raise _err(path, f"a planner table needs 'spec' (and optionally 'label', 'group'), got {sorted(p)}")
        spec, label, group = p["spec"], p.get("label", p["spec"]), p.get("group")
        if not all(isinstance(x, str) for x in (spec, label)) or not (group is None or isinstance(group, str)):
            raise _err(path, f"planner spec, label and group must be strings: {p}")
    else:
        raise _err(path, f"a planner is a spec string or a table {{spec=…, label=…}}, not {p!r}")
    spec = spec.strip()
    name = spec.partition(":")[0]
    target = ""
    if "." in name or "/" in name:  # a researcher's planner: file.py:Class (relative to the suite or cwd) or module:Class
        file, _, cls = spec.rpartition(":")
        if file.endswith(".py"):
            found = next((c for c in (os.path.join(base, file), file) if os.path.isfile(c)), None)
            if found is None:
                raise _err(path, f"planner file not found: {file}")
            target = f"{os.path.abspath(found)}:{cls}"
    elif name not in available():
        raise _err(path, f"unknown planner '{name}'; choose one of: {', '.join(available())}")
    return PlannerEntry(spec, label.strip(), group, target)


def load_suite(path: str) -> Suite:
    if not os.path.isfile(path):
        raise InputError(f"suite file not found: {path}")
    with open(path, "rb") as f:
        raw = f.read()
    try:
        d = tomllib.loads(raw.decode())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
        raise InputError(f"malformed suite TOML {path}: {e}") from None
    base = os.path.dirname(os.path.abspath(path))
    bad = set(d) - _TOP_KEYS
    if bad:
        raise _err(path, f"unknown key(s) {', '.join(sorted(bad))} (allowed: {', '.join(sorted(_TOP_KEYS))})")
    blocks = d.get("scenarios")
    if not isinstance(blocks, list) or not blocks or not all(isinstance(b, dict) for b in blocks):
        raise _err(path, "needs at least one [[scenarios]] block with a 'net'")
    human = d.get("human", True)
    timeout_s = d.get("timeout_s", 600)
    if not isinstance(human, bool):
        raise _err(path, "'human' must be true or false")
    if not isinstance(timeout_s, (int, float)) or isinstance(timeout_s, bool) or timeout_s <= 0:
        raise _err(path, "'timeout_s' must be a positive number")

    def resolve(p, what: str) -> str:
        if not isinstance(p, str) or not p:
            raise _err(path, f"{what} must be a path string, not {p!r}")
        full = os.path.normpath(os.path.join(base, os.path.expanduser(p)))
        if not os.path.isfile(full):
            raise _err(path, f"{what} file not found: {p} (looked for {full})")
        return full

    tasks: list[Task] = []
    skipped: list[str] = []
    for i, b in enumerate(blocks):
        where = f"[[scenarios]] #{i + 1}"
        bad = set(b) - _BLOCK_KEYS
        if bad:
            raise _err(path, f"{where}: unknown key(s) {', '.join(sorted(bad))} (allowed: {', '.join(sorted(_BLOCK_KEYS))})")
        cfgs = []
        if "sumocfg" in b:
            if {"net", "nets", "routes"} & set(b):
                raise _err(path, f"{where}: give 'sumocfg' or 'net'/'nets' (with 'routes'), not both")
            try:
                cfgs = [inputs.read_sumocfg(resolve(c, "SUMO config")) for c in _list(b["sumocfg"], "sumocfg", path)]
            except InputError as e:
                raise _err(path, f"{where}: {e}") from None
            if missing := [c.path for c in cfgs if not c.net]:
                raise _err(path, f"{where}: the SUMO config {missing[0]} names no net-file")
        elif ("net" in b) == ("nets" in b):
            raise _err(path, f"{where}: give exactly one of 'net', 'nets' or 'sumocfg'")
        nets = [resolve(n, "network") for n in _list(b.get("net", b.get("nets")), "nets", path)] if not cfgs else []
        routes = [None if r == GENERATED else resolve(r, "routes") for r in _list(b.get("routes", GENERATED), "routes", path)]
        seconds = _list(b.get("seconds", d.get("seconds", 60)), "seconds", path)
        warmup = b.get("warmup_s", d.get("warmup_s", 30.0))
        seeds = _list(b.get("seeds", d.get("seeds", [0])), "seeds", path)
        planners = [_planner_entry(p, path, base) for p in _list(b.get("planners", d.get("planners", ["pdm"])), "planners", path)]
        if not all(isinstance(s, (int, float)) and not isinstance(s, bool) and s > 0 for s in seconds):
            raise _err(path, f"{where}: 'seconds' must be positive numbers")
        if not isinstance(warmup, (int, float)) or isinstance(warmup, bool) or warmup < 0:
            raise _err(path, f"{where}: 'warmup_s' must be a non-negative number")
        if not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in seeds):
            raise _err(path, f"{where}: 'seeds' must be non-negative integers")
        hard = _hard(b.get("hard"), path, where)
        # (net, routes, sumocfg, additional, begin) per scenario source
        sources = [(c.net, (c.routes[0] if len(c.routes) == 1 else c.routes) or None, c.path, c.additional, c.begin_s)
                   for c in cfgs] or [(n, r, None, (), 0.0) for n in nets for r in routes]
        for net in dict.fromkeys(src[0] for src in sources):
            for h in hard:
                for seed in seeds:
                    if h is not None and not _placeable(net, h, int(seed), skipped):
                        continue
                    for n, r, cfg, add, begin in sources:
                        if n != net:
                            continue
                        for secs in seconds:
                            sk = ScenarioKey(net, r, int(seed), float(secs), float(warmup), h, cfg, add, begin)
                            tasks.extend(Task(sk, p) for p in planners)

    # unique, ordered; readable ids must not collide
    seen: dict[str, Task] = {}
    uniq: list[Task] = []
    for t in tasks:
        other = seen.get(t.id)
        if other is None:
            seen[t.id] = t
            uniq.append(t)
        elif other != t:
            raise _err(path, f"two runs share the id '{t.id}' ({other.scenario.net} vs {t.scenario.net}, "
                             f"{other.planner} vs {t.planner}); rename a network or planner")
    planners, labels = {}, {}
    for t in uniq:
        p = t.planner
        if p.spec in planners and planners[p.spec] != p:
            raise _err(path, f"planner '{p.spec}' is given with two different labels/groups")
        if p.label in labels and labels[p.label] != p.spec:
            raise _err(path, f"label '{p.label}' names two planners ({labels[p.label]}, {p.spec})")
        planners[p.spec], labels[p.label] = p, p.spec
    scenarios = list(dict.fromkeys(t.scenario for t in uniq))
    name = d.get("name") or os.path.basename(path).removesuffix(".toml")
    return Suite(os.path.abspath(path), str(name), str(d.get("description", "")), human, float(timeout_s), uniq,
                 list(planners.values()), scenarios, raw.decode(), list(dict.fromkeys(skipped)))


def _hard(v, path: str, where: str) -> list:
    """A block's hard scenarios: [None] (free traffic), every catalogue type for "all", or the list given."""
    if v is None:
        return [None]
    from cosim.scenarios import CATALOGUE, parse_spec

    if v == "all":
        return list(CATALOGUE)
    specs = v if isinstance(v, list) else [v]
    if not specs or not all(isinstance(x, str) for x in specs):
        raise _err(path, f"{where}: 'hard' must be a scenario type, a list of them, or \"all\"")
    try:
        for x in specs:
            parse_spec(x)
    except InputError as e:
        raise _err(path, f"{where}: {e}") from None
    return specs


_MAPS: dict = {}  # (path, mtime) -> MapData while suites load in this process: a rebuilt net is read anew


def _placeable(net: str, spec: str, seed: int, skipped: list[str]) -> bool:
    """Whether the scenario has a place on the net for this seed (else noted in `skipped`)."""
    from cosim.map import load_map
    from cosim.scenarios import NoPlace, prepare

    key = (net, os.path.getmtime(net))
    m = _MAPS.get(key)
    if m is None:
        _MAPS.clear()  # one net at a time: suites list their blocks net by net
        m = _MAPS[key] = load_map(net)
    try:
        prepare(spec, m, seed)
        return True
    except NoPlace as e:
        skipped.append(str(e))
        return False
