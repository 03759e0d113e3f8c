"""SUMO's randomTrips as a subprocess: the seeded background traffic of a net without routes.

Light on purpose (no numpy, no sumolib, no `import sumo`): `cosim sim` starts it before its own imports, so the
0.7-1.0 s of randomTrips on the roundabout (a Python start, sumolib, duarouter's validation) run while this process imports and loads
the map, and the expert reference's process copies the same files instead of generating them a second time.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
import tempfile
import threading

from cosim.errors import InputError

GENERATED = ("generated.trips.xml", "generated.rou.xml")  # the trips (SUMO's input) and duarouter's routes


def _sumo_home() -> str:
    """The eclipse-sumo wheel's folder (what `sumo.SUMO_HOME` is), without importing it (~70 ms)."""
    spec = importlib.util.find_spec("sumo")
    if spec is None or not spec.origin:
        raise InputError("the eclipse-sumo package is not installed (randomTrips generates the traffic)")
    return os.path.dirname(spec.origin)


def random_trips(net_path: str, out_dir: str, seed: int, seconds: float, density_per_km_h: float = 60.0) -> subprocess.Popen:
    """randomTrips started on net_path, writing GENERATED into out_dir."""
    home = _sumo_home()
    cmd = [sys.executable, os.path.join(home, "tools", "randomTrips.py"), "-n", net_path,
           "-o", os.path.join(out_dir, GENERATED[0]), "--seed", str(seed), "-b", "0",
           "-e", str(int(seconds + 120)), "--insertion-density", str(density_per_km_h), "--fringe-factor", "5",
           "--min-distance", "100", "--vehicle-class", "passenger", "--validate", "--prefix", "bg",
           "--route-file", os.path.join(out_dir, GENERATED[1])]  # keep duarouter's output out of the cwd
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=dict(os.environ, SUMO_HOME=home))


def finish(proc: subprocess.Popen, net_path: str, out_dir: str) -> str:
    """Wait for random_trips; the trips file's path, or InputError with randomTrips' last line."""
    out, err = proc.communicate()
    trips = os.path.join(out_dir, GENERATED[0])
    if proc.returncode != 0 or not os.path.isfile(trips):
        msg = (err or out).strip().splitlines()
        raise InputError(f"randomTrips could not generate traffic for {net_path}: {msg[-1] if msg else 'no output'}")
    return trips


class PendingTraffic:
    """randomTrips running in its own scratch folder from the moment the command knows its net and seed. wait() (any
    thread, any number of times) gives that folder or raises finish()'s InputError; close() stops and removes it."""

    def __init__(self, net_path: str, seed: int, seconds: float):
        self.net_path, self.dir = net_path, tempfile.mkdtemp(prefix="cosim-traffic-")
        self._proc = random_trips(net_path, self.dir, seed, seconds)
        self._lock, self._done = threading.Lock(), None  # (folder, None) or (None, InputError)

    def wait(self) -> str:
        with self._lock:
            if self._done is None:
                try:
                    self._done = (os.path.dirname(finish(self._proc, self.net_path, self.dir)), None)
                except InputError as e:
                    self._done = (None, e)
        if self._done[1] is not None:
            raise InputError(str(self._done[1]))
        return self._done[0]

    def close(self) -> None:
        if self._proc.poll() is None:
            self._proc.kill()
            self._proc.wait()
        shutil.rmtree(self.dir, ignore_errors=True)


def copy_generated(src_dir: str, out_dir: str) -> str:
    """The GENERATED files of src_dir in out_dir (the paths in their header renamed): the trips file's path."""
    if os.path.abspath(src_dir) == os.path.abspath(out_dir):
        return os.path.join(out_dir, GENERATED[0])
    for name in GENERATED:
        with open(os.path.join(src_dir, name)) as f:
            text = f.read()
        with open(os.path.join(out_dir, name), "w") as f:
            f.write(text.replace(os.path.join(src_dir, ""), os.path.join(out_dir, "")))
    return os.path.join(out_dir, GENERATED[0])
