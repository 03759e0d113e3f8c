"""agent_table: a log's per-instant agents padded into one (S+1, N, 5) box table with uids (-1: no agent)."""

import numpy as np

from cosim.rollout_log import RolloutLog, agent_table
from cosim.types import AgentStates


def _agents(rng, uids):
    n = len(uids)
    return AgentStates(np.array(uids, int), rng.normal(0, 50, (n, 2)), rng.uniform(-3, 3, n), rng.uniform(0, 15, n),
                       rng.normal(0, 1, n), rng.uniform(3, 12, n), rng.uniform(1.5, 2.6, n), np.zeros(n, np.int8))


def test_the_agent_table_holds_each_instants_agents_in_its_order_and_pads_the_rest():
    rng = np.random.default_rng(3)
    per_instant = [[], [4, 2], [2, 4, 9], [], [9], [1, 2, 3, 4, 5], []]
    log = RolloutLog("idm", 0, "net", ("e",), agents=[_agents(rng, u) if u else AgentStates.empty() for u in per_instant])
    boxes, uid = agent_table(log)
    assert boxes.shape == (7, 5, 5) and uid.shape == (7, 5)
    for t, a in enumerate(log.agents):  # what each instant must hold, slot by slot
        n = len(a)
        assert boxes[t, :n].tobytes() == np.column_stack([a.xy_m, a.yaw_rad, a.length_m, a.width_m]).tobytes(), t
        assert uid[t, :n].tolist() == a.uid.tolist() and (uid[t, n:] == -1).all() and not boxes[t, n:].any(), t
    empty = RolloutLog("idm", 0, "net", ("e",), agents=[AgentStates.empty()] * 3)
    b, u = agent_table(empty)
    assert b.shape == (3, 1, 5) and not b.any() and (u == -1).all()
    assert agent_table(RolloutLog("idm", 0, "net", ("e",)))[0].shape == (0, 1, 5)
