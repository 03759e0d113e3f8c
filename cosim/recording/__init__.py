"""Rollout recording to MCAP (Foxglove-viewable, crash-safe) and replay: exact re-scoring, rerun, pictures.

cosim.recording.writer.Recorder writes; cosim.recording.reader.load_recording reads;
cosim.recording.salvage.salvage repairs a file whose writer was killed.

The writer (mcap, zstandard, the Foxglove schemas: ~0.1 s of imports) loads on first use: `cosim sim` records
in a forked child, which imports it there, on the other core, while the rollout's process starts up.
"""

from cosim.recording.background import BackgroundRecorder, NullRecorder, make_recorder

__all__ = ["FORMAT_VERSION", "BackgroundRecorder", "NullRecorder", "Recorder", "make_recorder"]


def __getattr__(name: str):
    if name in ("FORMAT_VERSION", "Recorder"):
        from cosim.recording import writer

        return getattr(writer, name)
    raise AttributeError(f"module 'cosim.recording' has no attribute {name!r}")
