"""A recording as a rerun .rrd: bird's-eye view (lanes, agents, ego, plan candidates, chosen plan)
and the per-frame subscores over time.

rerun's 2-D views have y pointing down, so world y is negated: north stays up on screen.
rerun does not turn foxglove.SceneUpdate into shapes itself: everything is logged as archetypes here.
"""

from __future__ import annotations

import numpy as np

from cosim.geometry.boxes import box_corners
from cosim.vehicle import PACIFICA, rear_axle_to_center

TIMELINE = "sim_time"
SUBSCORES = ("epdms", "pdms", "nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "hc", "ec")
_KIND_RGB = np.array([[66, 140, 245], [148, 102, 219], [250, 158, 41], [250, 219, 56], [255, 115, 0]], np.uint8)


def _flip(xy: np.ndarray) -> np.ndarray:
    p = np.array(xy, float, copy=True)
    p[..., 1] *= -1.0
    return p


def _closed(corners: np.ndarray) -> np.ndarray:
    """(N, 4, 2) -> (N, 5, 2) closed outlines."""
    return np.concatenate([corners, corners[:, :1]], axis=1)


def write_rrd(rec, out: str, scores: dict | None = None, recording_id: str | None = None) -> str:
    """Write `rec` (a cosim.recording.reader.Recording with its map) to the rerun file `out`."""
    import rerun as rr
    import rerun.blueprint as rrb

    log, m = rec.planner, rec.map
    rid = recording_id or f"cosim-{log.planner}-{log.seed}"
    stream = rr.RecordingStream("cosim_replay", recording_id=rid, send_properties=False)
    blueprint = rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial2DView(origin="world", name="bird's-eye view"),
            rrb.Vertical(rrb.TimeSeriesView(origin="scores", name="subscores (closed loop, per frame)"),
                         rrb.TextDocumentView(origin="summary", name="scores"), row_shares=[3, 2]),
            column_shares=[3, 2]),
        collapse_panels=True)
    stream.save(out, default_blueprint=blueprint)

    # the map (static)
    normal = np.flatnonzero(~m.lane_is_connector)
    borders = []
    for i in normal:
        ring = m.lane_polygons[i]
        n = len(ring) // 2
        borders += [_flip(ring[:n]), _flip(ring[n:][::-1])]
    stream.log("world/map/borders", rr.LineStrips2D(borders, colors=[200, 200, 200], radii=0.12, draw_order=1.0), static=True)
    stream.log("world/map/centres", rr.LineStrips2D([_flip(m.lane_centers[i].points) for i in normal],
                                                    colors=[230, 200, 90], radii=0.06, draw_order=1.1), static=True)
    conn = np.flatnonzero(m.lane_is_connector)
    if len(conn):
        stream.log("world/map/connectors", rr.LineStrips2D([_flip(m.lane_centers[i].points) for i in conn],
                                                           colors=[140, 130, 90], radii=0.04, draw_order=1.0), static=True)
    if m.junction_polygons:
        stream.log("world/map/junctions", rr.LineStrips2D([_flip(np.vstack([p, p[:1]])) for p in m.junction_polygons],
                                                          colors=[150, 150, 160], radii=0.1, draw_order=0.9), static=True)
    if log.route is not None:
        stream.log("world/route", rr.LineStrips2D([_flip(log.route.centerline.points)], colors=[60, 160, 255, 90],
                                                  radii=0.8, draw_order=0.5), static=True)

    ego = np.asarray(log.ego)
    centre = rear_axle_to_center(ego[:, :2], ego[:, 2])
    ego_box = _closed(box_corners(centre[:, 0], centre[:, 1], ego[:, 2], PACIFICA.length_m, PACIFICA.width_m))
    exp = rec.expert
    if exp is not None and len(exp.ego):
        ee = np.asarray(exp.ego)
        ec = rear_axle_to_center(ee[:, :2], ee[:, 2])
        exp_box = _closed(box_corners(ec[:, 0], ec[:, 1], ee[:, 2], PACIFICA.length_m, PACIFICA.width_m))
    frames = {f.step: f for f in log.frames}
    for i, t in enumerate(log.times_s):
        stream.set_time(TIMELINE, duration=float(t))
        a = log.agents[i]
        if len(a):
            boxes = _closed(box_corners(a.xy_m[:, 0], a.xy_m[:, 1], a.yaw_rad, a.length_m, a.width_m))
            k = np.clip(np.asarray(a.kind, int), 0, 4)
            stream.log("world/agents", rr.LineStrips2D(_flip(boxes), colors=_KIND_RGB[k], radii=0.15,
                                                       labels=[str(u) for u in a.uid], show_labels=False, draw_order=3.0))
        else:
            stream.log("world/agents", rr.Clear(recursive=False))
        stream.log("world/ego", rr.LineStrips2D([_flip(ego_box[i])], colors=[242, 77, 56], radii=0.25, draw_order=4.0))
        stream.log("world/ego/trail", rr.LineStrips2D([_flip(ego[: i + 1, :2])], colors=[242, 77, 56, 120], radii=0.1, draw_order=2.0))
        if exp is not None and i < len(exp.ego):
            stream.log("world/expert", rr.LineStrips2D([_flip(exp_box[i])], colors=[255, 255, 255, 110], radii=0.12, draw_order=3.5))
        stream.log("ego/speed_mps", rr.Scalars(float(ego[i, 3])))
        f = frames.get(i)
        if f is not None and f.plan_poses is not None:
            if f.candidates is not None and len(f.candidates):
                stream.log("world/plan/candidates", rr.LineStrips2D(_flip(np.asarray(f.candidates)[..., :2]),
                                                                    colors=[200, 200, 200, 110], radii=0.08, draw_order=2.5))
            stream.log("world/plan/chosen", rr.LineStrips2D([_flip(np.vstack([ego[i, :2], np.asarray(f.plan_poses)[:, :2]]))],
                                                            colors=[38, 230, 90], radii=0.2, draw_order=2.6))
    if scores and scores.get("closed_loop"):
        pf, times = scores["closed_loop"]["per_frame"], scores["closed_loop"]["time_s"]
        for j, t in enumerate(times):
            stream.set_time(TIMELINE, duration=float(t))
            for k in SUBSCORES:
                v = pf.get(k, [None] * len(times))[j]
                if v is not None and np.isfinite(v):
                    stream.log(f"scores/{k}", rr.Scalars(float(v)))
    if scores:
        from cosim.evaluation.report import format_table

        stream.log("summary", rr.TextDocument("```\n" + format_table(scores) + "\n```", media_type=rr.MediaType.MARKDOWN), static=True)
    stream.flush()
    stream.disconnect()
    return out
