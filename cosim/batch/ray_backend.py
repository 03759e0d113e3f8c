"""Ray backend (`pip install .[ray]`): the same runs as the local pool, spread over a Ray cluster.

`--address auto` (or ray://…, host:port) joins a running cluster; without it a private local Ray is
started that listens on 127.0.0.1 only. Each run is a Ray task with one CPU; a worker process runs one simulation at a time
(libsumo allows one per process) and is reused for the next run (a fresh Ray worker costs seconds of
imports; `COSIM_RAY_FRESH_WORKERS=1` gives every run its own). A run past its time limit has its
worker killed. Network and routes files
travel through the object store, so a cluster worker needs nothing but the installed package; results
come back to the driver, which alone writes the output folder.
"""

from __future__ import annotations

import logging
import os
import time

from cosim.threads import SINGLE_THREAD_ENV
from cosim.errors import InputError

_remote = None


def _execute(payload: dict, reference: bytes | None) -> dict:
    import ray

    from cosim.batch.worker import execute

    files = payload.get("files")
    if files:
        payload = dict(payload, files={k: (name, ray.get(ref)) for k, (name, ref) in files.items()})
    return execute(payload, reference)


def _loopback_only() -> None:
    """Make a local Ray use 127.0.0.1 as its node address, so that GCS, raylet, agents and workers listen on
    loopback only (by default Ray on Linux takes the machine's outward IP and listens on all interfaces).
    Ray's switch for this is the one it uses on macOS/Windows; it is read when Ray is imported, and from
    ray_constants at call time, so both are set."""
    os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    try:
        import ray._private.ray_constants as rc

        rc.ENABLE_RAY_CLUSTER = os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] not in ("0", "false", "False")
    except Exception:
        pass


class RayBackend:
    name = "ray"

    def __init__(self, workers: int | None, address: str | None = None):
        global _remote
        if not address:
            _loopback_only()
        try:
            import ray
        except ImportError:
            raise InputError("the Ray backend needs Ray: pip install 'sumo-cosim[ray]' (or pip install 'ray[default]')") from None
        self.ray = ray
        env = {"env_vars": dict(SINGLE_THREAD_ENV)}
        self.started_here = not ray.is_initialized()
        if self.started_here:
            kw = dict(runtime_env=env, log_to_driver=False, logging_level=logging.WARNING, configure_logging=True)
            try:
                if address:
                    ray.init(address=address, **kw)
                else:  # a private local cluster, reachable from this machine only
                    ray.init(num_cpus=workers, include_dashboard=False, **kw)
            except (ConnectionError, RuntimeError, ValueError) as e:
                raise InputError(f"cannot start or join Ray ({address or 'local'}): {e}") from None
        cpus = int(ray.cluster_resources().get("CPU", 1))
        self.workers = max(1, int(workers or cpus))
        try:
            node_ip = ray.util.get_node_ip_address()
        except Exception:
            node_ip = "?"
        self.address = f"{address or 'local'}, node {node_ip}"
        if _remote is None:
            fresh = os.environ.get("COSIM_RAY_FRESH_WORKERS", "") not in ("", "0")
            _remote = ray.remote(num_cpus=1, max_calls=1 if fresh else 0, max_retries=0)(_execute)
        self.remote = _remote
        self.running: dict = {}  # ObjectRef -> (key, deadline, limit)
        self._files: dict = {}  # path -> ObjectRef of its bytes
        self._refs: dict = {}  # reference key -> ObjectRef

    @property
    def capacity(self) -> int:
        return self.workers - len(self.running)

    def describe(self) -> str:
        return f"ray ({self.address}), {self.workers} concurrent runs"

    def _put_file(self, path: str):
        if path not in self._files:
            with open(path, "rb") as f:
                self._files[path] = self.ray.put(f.read())
        return self._files[path]

    def submit(self, key, payload: dict, reference: bytes | None, timeout_s: float, reference_key=None) -> None:
        files = {"net": (os.path.basename(payload["net"]), self._put_file(payload["net"]))}
        routes = payload.get("routes")
        for i, r in enumerate([routes] if isinstance(routes, str) else routes or ()):  # several: a SUMO config's
            files[f"routes{i}"] = (os.path.basename(r), self._put_file(r))
        for i, f in enumerate(payload.get("additional") or ()):
            files[f"additional{i}"] = (os.path.basename(f), self._put_file(f))
        ref = None
        if reference is not None:
            ref = self._refs.get(reference_key) if reference_key is not None else None
            if ref is None:
                ref = self.ray.put(reference)
                if reference_key is not None:
                    self._refs[reference_key] = ref
        payload = {k: v for k, v in payload.items() if k != "scratch"}  # a cluster node has its own disk
        obj = self.remote.remote(dict(payload, files=files), ref)
        self.running[obj] = (key, time.monotonic() + timeout_s, timeout_s)

    def release_reference(self, reference_key) -> None:
        self._refs.pop(reference_key, None)

    def poll(self, timeout_s: float) -> list[tuple[object, dict]]:
        if not self.running:
            return []
        now = time.monotonic()
        next_deadline = min(d for _, d, _ in self.running.values())
        ready, _ = self.ray.wait(list(self.running), num_returns=len(self.running),
                                 timeout=max(0.0, min(timeout_s, next_deadline - now)))
        done = []
        for obj in ready:
            key, _, _ = self.running.pop(obj)
            try:
                res = self.ray.get(obj)
            except Exception as e:  # the worker died (WorkerCrashedError) or the task raised outside execute
                res = {"ok": False, "reason": f"Ray run failed: {type(e).__name__}: {str(e).strip().splitlines()[0] if str(e).strip() else ''}",
                       "timing": {}}
            done.append((key, res))
        now = time.monotonic()
        for obj, (key, deadline, limit) in list(self.running.items()):
            if now > deadline:
                self.ray.cancel(obj, force=True)
                del self.running[obj]
                done.append((key, {"ok": False, "reason": f"timed out after {limit:g} s (worker killed)", "timing": {}}))
        return done

    def shutdown(self) -> None:
        for obj in list(self.running):
            try:
                self.ray.cancel(obj, force=True)
            except Exception:
                pass
        self.running.clear()
        self._files.clear()
        self._refs.clear()
        if self.started_here:
            self.ray.shutdown()
