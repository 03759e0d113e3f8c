"""Preloaded into the batch's forkserver by a test (COSIM_BATCH_PRELOAD): each traffic generation leaves a mark."""

import os
import uuid

import cosim.traffic as traffic

_generate = traffic.generate_traffic


def _marked(*a, **k):
    marks = os.environ.get("COSIM_TEST_TRAFFIC_MARKS")
    if marks:
        open(os.path.join(marks, uuid.uuid4().hex), "w").close()
    return _generate(*a, **k)


traffic.generate_traffic = _marked
