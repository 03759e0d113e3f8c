"""NAVSIM PDMS (v1.1) / EPDMS (v2.2) scorer on a pure-data scene (navsim-metrics §1-5).

Entry points: :func:`score_proposals` (B simulated proposals), :func:`score_proposal_batch` (G frames of
them at once, over a :class:`SceneBatch`), :func:`score_plan` (one frame:
reference + agent plans, human filter, EC) and :func:`cosim.scoring.scene_json.main_score_plan`
(``cosim score-plan --scene SCENE.json``).
"""

from cosim.scoring.config import ScorerConfig
from cosim.scoring.scene import MapLayer, SceneBatch, ScoringAgents, ScoringMap, ScoringScene
from cosim.scoring.scorer import Plan, PreviousFrame, score_plan, score_proposal_batch, score_proposals

__all__ = [
    "MapLayer",
    "Plan",
    "PreviousFrame",
    "SceneBatch",
    "ScorerConfig",
    "ScoringAgents",
    "ScoringMap",
    "ScoringScene",
    "score_plan",
    "score_proposal_batch",
    "score_proposals",
]
