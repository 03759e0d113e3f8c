"""results.jsonl: one JSON line per finished run, appended and fsync'ed the moment it finishes.

A batch killed mid-write leaves at most one partial last line; reading ignores it and `repair`
cuts it off before a resumed batch appends. The last record of a run id wins.
"""

from __future__ import annotations

import json
import os

from cosim.runio import json_default

RESULTS = "results.jsonl"


def read_records(path: str) -> list[dict]:
    if not os.path.isfile(path):
        return []
    out = []
    with open(path, "rb") as f:
        for line in f:
            if not line.endswith(b"\n"):
                break  # a partial last line from a killed batch
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(rec, dict) and "id" in rec and "status" in rec:
                out.append(rec)
    return out


def latest(records: list[dict]) -> dict[str, dict]:
    d: dict[str, dict] = {}
    for r in records:
        d.pop(r["id"], None)
        d[r["id"]] = r
    return d


def repair(path: str) -> None:
    """Cut a partial last line (the batch was killed while writing it)."""
    if not os.path.isfile(path):
        return
    with open(path, "rb+") as f:
        data = f.read()
        if data and not data.endswith(b"\n"):
            f.truncate(data.rfind(b"\n") + 1)


def rewrite(path: str, records: list[dict]) -> None:
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        for r in records:
            f.write(json.dumps(r, default=json_default) + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


class ResultsWriter:
    def __init__(self, path: str):
        repair(path)
        self.f = open(path, "a")

    def append(self, rec: dict) -> None:
        self.f.write(json.dumps(rec, default=json_default) + "\n")  # one write per line
        self.f.flush()
        os.fsync(self.f.fileno())

    def close(self) -> None:
        self.f.close()
