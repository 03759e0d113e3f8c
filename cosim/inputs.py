"""The inputs SUMO users already have: gzipped XML, file names, and SUMO configuration files (.sumocfg).

Pure Python (no sumolib, no libsumo). SUMO reads gzip by content, whatever the file is called;
so does open_xml. read_sumocfg reads the options the evaluator takes from a config the way SUMO
does: an option is an element named by its long name or its one-letter synonym, anywhere in the
file, with its value in `value` (or `v`); relative paths are relative to the config's folder.
"""

from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass

from cosim.errors import InputError

STEP_S = 0.1  # the evaluator's step; a config asking for another is refused


def is_gzip(path: str) -> bool:
    with open(path, "rb") as f:
        return f.read(2) == b"\x1f\x8b"


def parse_xml(path: str, what: str) -> ET.Element:
    """The root element of a (possibly gzipped) XML file; InputError when missing or malformed."""
    if not os.path.isfile(path):
        raise InputError(f"{what} file not found: {path}")
    try:
        if is_gzip(path):
            with gzip.open(path, "rb") as f:
                return ET.parse(f).getroot()
        return ET.parse(path).getroot()
    except ET.ParseError as e:
        raise InputError(f"malformed {what} XML {path}: {e}") from None
    except (OSError, EOFError) as e:  # a damaged gzip stream
        raise InputError(f"unreadable {what} file {path}: {e}") from None


def _stem(path: str) -> str:
    return os.path.basename(path).removesuffix(".gz")


def net_name(path: str) -> str:
    """`ingolstadt` for …/ingolstadt.net.xml(.gz)."""
    return _stem(path).removesuffix(".net.xml").removesuffix(".xml")


def routes_name(path: str) -> str:
    """`demand` for …/demand.rou.xml(.gz)."""
    return _stem(path).removesuffix(".xml").removesuffix(".rou")


def config_name(path: str) -> str:
    return _stem(path).removesuffix(".sumocfg").removesuffix(".cfg").removesuffix(".xml")


@dataclass(frozen=True)
class SumoConfig:
    path: str  # absolute
    net: str | None  # absolute paths
    routes: tuple[str, ...]
    additional: tuple[str, ...]
    begin_s: float
    ignored: tuple[str, ...]  # options of the config the evaluator does not take (it sets its own)


# the options taken from a config: long name -> (synonyms, kind)
_OPTIONS = {"net-file": ("n",), "route-files": ("r",), "additional-files": ("a",), "begin": ("b",),
            "step-length": ()}
_SYNONYM = {s: name for name, syns in _OPTIONS.items() for s in (name, *syns)}
_HARMLESS = {"end", "e", "configuration-file", "c"}  # the evaluator's own duration replaces end


def parse_time(text: str, what: str) -> float:
    """SUMO's time values: seconds, or [[[d:]h:]m:]s."""
    try:
        parts = [float(p) for p in text.strip().split(":")]
    except ValueError:
        raise InputError(f"{what}: not a time: {text!r}") from None
    if len(parts) > 4:
        raise InputError(f"{what}: not a time: {text!r}")
    sec = 0.0
    for p, unit in zip(reversed(parts), (1, 60, 3600, 86400)):
        sec += p * unit
    return sec


def read_sumocfg(path: str, overridden: frozenset | set = frozenset()) -> SumoConfig:
    """Net, route and additional files, begin and step length of a SUMO config, checked.

    Missing files are named; a step length other than STEP_S is refused (the evaluator, its
    controller and its scoring run at 0.1 s). overridden: options the command line replaces
    ("net-file", "route-files", "additional-files"): neither read nor checked, as with SUMO."""
    root = parse_xml(path, "SUMO config")
    if root.tag != "configuration":
        raise InputError(f"{path} is not a SUMO config (root element <{root.tag}>, expected <configuration>)")
    base = os.path.dirname(os.path.abspath(path))
    found: dict[str, str] = {}
    ignored: list[str] = []
    for el in root.iter():
        value = el.get("value", el.get("v"))
        if el is root or value is None:
            continue
        name = _SYNONYM.get(el.tag)
        if name is None:
            if el.tag not in _HARMLESS:
                ignored.append(el.tag)
            continue
        found[name] = value  # SUMO: the last one wins

    def files(option: str) -> tuple[str, ...]:
        out = []
        if option in overridden:
            return ()
        for p in (x.strip() for x in found.get(option, "").split(",")):
            if not p:
                continue
            full = os.path.normpath(os.path.join(base, os.path.expanduser(p)))
            if not os.path.isfile(full):
                raise InputError(f"SUMO config {path}: {option} names a missing file: {p} (looked for {full})")
            out.append(full)
        return tuple(out)

    net = files("net-file")
    if len(net) > 1:
        raise InputError(f"SUMO config {path}: net-file names {len(net)} files; a simulation has one network")
    step = parse_time(found["step-length"], f"SUMO config {path}: step-length") if "step-length" in found else STEP_S
    if abs(step - STEP_S) > 1e-9:
        raise InputError(f"SUMO config {path}: step-length {step:g} s is not supported; the evaluator runs SUMO at "
                         f"{STEP_S:g} s (set step-length to {STEP_S:g} or remove it)")
    begin = parse_time(found["begin"], f"SUMO config {path}: begin") if "begin" in found else 0.0
    return SumoConfig(os.path.abspath(path), net[0] if net else None, files("route-files"), files("additional-files"),
                      begin, tuple(dict.fromkeys(ignored)))


def check_files(paths, what: str) -> tuple[str, ...]:
    """Every path exists and is well-formed XML (gzip allowed); returns them unchanged."""
    for p in paths:
        parse_xml(p, what)
    return tuple(paths)
