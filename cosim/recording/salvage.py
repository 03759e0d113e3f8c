"""Salvage: rebuild a valid MCAP file from the readable prefix of one whose writer never finished.

The recorder flushes a complete, compressed chunk every second of simulated time; a killed run
leaves those chunks intact and at most a partial one after them. Reading record by record until
the first unreadable one and writing everything read into a new file recovers every flushed message.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

from mcap.writer import CompressionType, Writer

from cosim.errors import InputError
from cosim.recording.reader import check_file, read_raw


@dataclass(frozen=True)
class SalvageReport:
    out: str
    messages: int
    channels: int
    metadata: int
    was_complete: bool
    stopped_at: str | None  # why reading stopped (None: the file was whole)
    span_s: float | None  # log-time span of the recovered messages


def default_output(path: str) -> str:
    base = path[:-5] if path.endswith(".mcap") else path
    return base + ".salvaged.mcap"


def salvage(path: str, out: str | None = None) -> SalvageReport:
    """Write every readable record of `path` to `out` (default FILE.salvaged.mcap) as a valid MCAP file."""
    out = out or default_output(path)
    if os.path.abspath(out) == os.path.abspath(path):
        raise InputError("--salvage-out must differ from the input file")
    complete = check_file(path)
    raw = read_raw(path, tolerant=True)
    if raw.header is None:
        raise InputError(f"{path} holds no readable MCAP records (cut inside its header); nothing to salvage")
    if not raw.messages and not raw.metadata:
        raise InputError(f"{path} holds no flushed message; nothing to salvage")
    tmp = out + ".tmp"
    with open(tmp, "wb") as f:
        w = Writer(f, compression=CompressionType.ZSTD, chunk_size=4 << 20)
        w.start(profile=raw.header.profile, library=raw.header.library)
        for md in raw.metadata:
            w.add_metadata(md.name, dict(md.metadata))
        sids = {0: 0}
        for sid, s in raw.schemas.items():
            sids[sid] = w.register_schema(s.name, s.encoding, s.data)
        cids = {}
        for cid, c in raw.channels.items():
            cids[cid] = w.register_channel(c.topic, c.message_encoding, sids.get(c.schema_id, 0), dict(c.metadata))
        n = 0
        for msg in raw.messages:
            if msg.channel_id in cids:
                w.add_message(cids[msg.channel_id], msg.log_time, msg.data, msg.publish_time, msg.sequence)
                n += 1
        for a in raw.attachments:
            w.add_attachment(a.create_time, a.log_time, a.name, a.media_type, a.data)
        w.finish()
    os.replace(tmp, out)
    times = [m.log_time for m in raw.messages]
    return SalvageReport(out, n, len(cids), len(raw.metadata), complete and raw.error is None, raw.error,
                         (max(times) - min(times)) / 1e9 if times else None)
