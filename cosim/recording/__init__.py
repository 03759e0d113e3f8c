"""Rollout recording to MCAP (Foxglove-viewable, crash-safe) and replay: exact re-scoring, rerun, pictures.

cosim.recording.writer.Recorder writes; cosim.recording.reader.load_recording reads;
cosim.recording.salvage.salvage repairs a file whose writer was killed.

The writer (mcap, zstandard, the Foxglove schemas: ~0.1 s of imports) loads on first use: `cosim sim` records
in a child process (cosim.recording.child), which imports it there, on the other core, while the rollout runs.
Everything here loads on first use, so that the child starts reading the rollout's messages before numpy is
imported.
"""

__all__ = ["FORMAT_VERSION", "BackgroundRecorder", "NullRecorder", "Recorder", "make_recorder"]


def __getattr__(name: str):
    if name in ("FORMAT_VERSION", "Recorder"):
        from cosim.recording import writer

        return getattr(writer, name)
    if name in ("BackgroundRecorder", "NullRecorder", "make_recorder"):
        from cosim.recording import background

        return getattr(background, name)
    raise AttributeError(f"module 'cosim.recording' has no attribute {name!r}")
