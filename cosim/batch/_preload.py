"""What the local backend's forkserver imports once, so that every forked run starts warm.

Extra modules (e.g. planner.agent for MomADv2: its numpy engine and post-processing) come from COSIM_BATCH_PRELOAD;
one that fails to import is skipped here, and the run that needs it reports the error itself.
"""

import importlib
import os

import cosim.batch.worker  # noqa: F401

for _name in filter(None, os.environ.get("COSIM_BATCH_PRELOAD", "").split(",")):
    try:
        importlib.import_module(_name)
    except BaseException:  # noqa: BLE001 - a broken optional module must not take the forkserver down
        pass
