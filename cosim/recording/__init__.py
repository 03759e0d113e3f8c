"""Rollout recording to MCAP (Foxglove-viewable, crash-safe) and replay: exact re-scoring, rerun, pictures.

cosim.recording.writer.Recorder writes; cosim.recording.reader.load_recording reads;
cosim.recording.salvage.salvage repairs a file whose writer was killed.
"""

from cosim.recording.background import BackgroundRecorder, NullRecorder, make_recorder
from cosim.recording.writer import FORMAT_VERSION, Recorder

__all__ = ["FORMAT_VERSION", "BackgroundRecorder", "NullRecorder", "Recorder", "make_recorder"]
