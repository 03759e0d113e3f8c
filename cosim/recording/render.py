"""Bird's-eye pictures of a recording with its scores (matplotlib, headless): a PNG for papers and CI
artefacts, a GIF animation of the rollout."""

from __future__ import annotations

import numpy as np

from cosim.geometry.boxes import box_corners
from cosim.vehicle import PACIFICA, rear_axle_to_center

_KIND_COLORS = ["#428cf5", "#9466db", "#fa9e29", "#fadb38", "#ff7300"]  # by AgentType (the last: cones)
EGO_COLOR, PLAN_COLOR, EXPERT_COLOR = "#f24d38", "#26c95a", "#555555"


def _score_text(scores: dict | None) -> str:
    if not scores:
        return "not scored"
    if scores.get("epdms") is None:
        return scores.get("note", "not scored")

    def f(k):
        v = scores.get(k)
        return "  -  " if v is None else f"{v:.3f}"
    sc = scores.get("scenario", {})
    lines = [f"EPDMS {f('epdms')}   PDMS {f('pdms')}",
             "NC {} DAC {} DDC {} TLC {}".format(*(f(k) for k in ("nc", "dac", "ddc", "tlc"))),
             "EP {} TTC {} LK {} HC {} EC {}".format(*(f(k) for k in ("ep", "ttc", "lk", "hc", "ec")))]
    if sc:
        lines.append(f"route completion {100 * sc.get('route_completion', 0):.1f} %, collisions {sc.get('collisions', 0)}")
    return "\n".join(lines)


def _extent(rec, margin_m: float = 35.0):
    pts = [np.asarray(rec.planner.ego)[:, :2]]
    if rec.expert is not None and len(rec.expert.ego):
        pts.append(np.asarray(rec.expert.ego)[:, :2])
    p = np.vstack(pts)
    lo, hi = p.min(0) - margin_m, p.max(0) + margin_m
    c, half = (lo + hi) / 2, max(hi - lo) / 2
    return c[0] - half, c[0] + half, c[1] - half, c[1] + half


def _draw_map(ax, m) -> None:
    from matplotlib.collections import LineCollection, PolyCollection

    ax.add_collection(PolyCollection([p for p in m.junction_polygons], facecolors="#3e4046", edgecolors="none", zorder=0))
    ax.add_collection(PolyCollection([m.lane_polygons[i] for i in range(m.num_lanes)], facecolors="#484a50",
                                     edgecolors="none", zorder=0.1))
    normal = np.flatnonzero(~m.lane_is_connector)
    borders = []
    for i in normal:
        ring = m.lane_polygons[i]
        n = len(ring) // 2
        borders += [ring[:n], ring[n:]]
    ax.add_collection(LineCollection(borders, colors="#d8d8d8", linewidths=0.5, zorder=0.5))
    ax.add_collection(LineCollection([m.lane_centers[i].points for i in normal], colors="#e6c85a", linewidths=0.4,
                                     linestyles=(0, (4, 4)), zorder=0.6))


def _boxes(ax, cx, cy, yaw, length, width, colors, zorder, **kw):
    from matplotlib.collections import PolyCollection

    corners = box_corners(cx, cy, yaw, length, width)
    pc = PolyCollection(list(corners), facecolors=colors, edgecolors="black", linewidths=0.4, zorder=zorder, **kw)
    ax.add_collection(pc)
    return pc


def _figure(rec, scores, window=None):
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    has_series = bool(scores and scores.get("closed_loop"))
    fig = plt.figure(figsize=(11, 6.5) if has_series else (7.5, 7.5), dpi=110)
    ax = fig.add_axes([0.06, 0.07, 0.55, 0.85] if has_series else [0.08, 0.07, 0.8, 0.85])
    ax.set_facecolor("#6b8e5a")
    _draw_map(ax, rec.map)
    x0, x1, y0, y1 = _extent(rec) if window is None else window
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    log = rec.planner
    run = rec.run
    ax.set_title(f"{log.planner} on {run.get('net', log.network).split('/')[-1]}, seed {log.seed}: "
                 f"{log.times_s[-1] - log.times_s[0]:.1f} s, {log.end_reason}", fontsize=9)
    ts = None
    if has_series:
        ts = fig.add_axes([0.72, 0.42, 0.26, 0.5])
        cl = scores["closed_loop"]
        t = np.asarray(cl["time_s"], float)
        for k, style in (("epdms", "-"), ("nc", "--"), ("dac", "--"), ("ep", ":"), ("ttc", "-."), ("lk", ":"), ("hc", ":")):
            v = np.asarray([np.nan if x is None else x for x in cl["per_frame"].get(k, [])], float)
            if len(v) == len(t):
                ts.plot(t - log.times_s[0], v, style, lw=1.6 if k == "epdms" else 0.9, label=k.upper())
        ts.set_ylim(-0.05, 1.05)
        ts.set_xlabel("t [s]")
        ts.set_title("closed-loop subscores per frame", fontsize=9)
        ts.legend(fontsize=7, ncol=2, loc="lower left")
        fig.text(0.70, 0.05, _score_text(scores), family="monospace", fontsize=8.5, va="bottom")
    else:
        ax.text(0.02, 0.02, _score_text(scores), transform=ax.transAxes, family="monospace", fontsize=8,
                color="white", va="bottom", bbox=dict(facecolor="black", alpha=0.5, lw=0))
    return fig, ax, ts


def _ego_box(state):
    c = rear_axle_to_center(state[:2], state[2])
    return c[0], c[1], state[2]


def render_png(rec, out: str, scores: dict | None = None, instant: int | None = None,
               window_m: float | None = None) -> str:
    """Bird's-eye picture: the driven trajectory (by speed), the expert's, the agents and plan at `instant` (last);
    window_m: show only that many metres around the ego at that instant."""
    import matplotlib.pyplot as plt

    log = rec.planner
    ego = np.asarray(log.ego)
    i = len(ego) - 1 if instant is None else int(instant)
    win = None if window_m is None else (ego[i, 0] - window_m / 2, ego[i, 0] + window_m / 2,
                                         ego[i, 1] - window_m / 2, ego[i, 1] + window_m / 2)
    fig, ax, _ = _figure(rec, scores, win)
    if rec.expert is not None and len(rec.expert.ego):
        ee = np.asarray(rec.expert.ego)
        ax.plot(ee[:, 0], ee[:, 1], "--", color=EXPERT_COLOR, lw=1.2, zorder=2, label="expert (human reference)")
    sc = ax.scatter(ego[:, 0], ego[:, 1], c=ego[:, 3], cmap="plasma", s=4, zorder=3)
    box = ax.get_position()
    fig.colorbar(sc, cax=fig.add_axes([box.x1 + 0.008, box.y0, 0.012, box.height]), label="ego speed [m/s]")
    a = log.agents[i]
    if len(a):
        _boxes(ax, a.xy_m[:, 0], a.xy_m[:, 1], a.yaw_rad, a.length_m, a.width_m,
               [_KIND_COLORS[min(max(int(k), 0), 4)] for k in a.kind], 4)
    f = next((f for f in reversed(log.frames) if f.step <= i and f.plan_poses is not None), None)
    if f is not None:
        if f.candidates is not None:
            for c in np.asarray(f.candidates):
                ax.plot(c[:, 0], c[:, 1], color="#dddddd", lw=0.6, alpha=0.6, zorder=4.5)
        p = np.asarray(f.plan_poses)
        ax.plot(p[:, 0], p[:, 1], color=PLAN_COLOR, lw=2, zorder=5, label="chosen plan")
    x, y, yaw = _ego_box(ego[i])
    _boxes(ax, [x], [y], [yaw], PACIFICA.length_m, PACIFICA.width_m, [EGO_COLOR], 6)
    ax.legend(fontsize=7, loc="upper right")
    fig.savefig(out)
    plt.close(fig)
    return out


def render_gif(rec, out: str, scores: dict | None = None, stride: int = 5, fps: int = 10, dpi: int = 80) -> str:
    """An animation over the PNG's view, one picture every `stride` steps (0.5 s by default).

    The static part (map, axes, subscores) is drawn once; each picture only redraws the moving
    artists on a copy of it (blitting), so a 60 s rollout renders in a few seconds.
    """
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    from PIL import Image

    fig, ax, ts = _figure(rec, scores)
    fig.set_dpi(dpi)
    log = rec.planner
    ego = np.asarray(log.ego)
    t0 = log.times_s[0]
    agents = PolyCollection([], edgecolors="black", linewidths=0.4, zorder=4, animated=True)
    ego_poly = PolyCollection([], facecolors=[EGO_COLOR], edgecolors="black", linewidths=0.4, zorder=6, animated=True)
    cands = LineCollection([], colors="#dddddd", linewidths=0.6, alpha=0.6, zorder=4.5, animated=True)
    for art in (agents, ego_poly, cands):
        ax.add_collection(art)
    trail, = ax.plot([], [], color=EGO_COLOR, lw=1.2, zorder=3, animated=True)
    plan_line, = ax.plot([], [], color=PLAN_COLOR, lw=2, zorder=5, animated=True)
    clock = ax.text(0.98, 0.98, "", transform=ax.transAxes, ha="right", va="top", color="white", fontsize=9,
                    bbox=dict(facecolor="black", alpha=0.5, lw=0), animated=True)
    marker = ts.axvline(0, color="black", lw=0.8, animated=True) if ts is not None else None
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    frames = sorted(((f.step, k) for k, f in enumerate(log.frames) if f.plan_poses is not None))
    idx = list(range(0, len(ego), max(1, int(stride))))
    if idx[-1] != len(ego) - 1:
        idx.append(len(ego) - 1)
    images = []
    j, cur = 0, None
    for i in idx:
        while j < len(frames) and frames[j][0] <= i:
            cur = log.frames[frames[j][1]]
            j += 1
        canvas.restore_region(background)
        a = log.agents[i]
        agents.set_verts(list(box_corners(a.xy_m[:, 0], a.xy_m[:, 1], a.yaw_rad, a.length_m, a.width_m)) if len(a) else [])
        agents.set_facecolors([_KIND_COLORS[min(max(int(k), 0), 4)] for k in a.kind] if len(a) else [])
        x, y, yaw = _ego_box(ego[i])
        ego_poly.set_verts(list(box_corners([x], [y], [yaw], PACIFICA.length_m, PACIFICA.width_m)))
        trail.set_data(ego[: i + 1, 0], ego[: i + 1, 1])
        if cur is not None:
            p = np.asarray(cur.plan_poses)
            plan_line.set_data(p[:, 0], p[:, 1])
            cands.set_segments([c[:, :2] for c in np.asarray(cur.candidates)] if cur.candidates is not None else [])
        clock.set_text(f"t = {log.times_s[i] - t0:5.1f} s   v = {ego[i, 3]:4.1f} m/s")
        for art in (trail, cands, agents, plan_line, ego_poly, clock):
            ax.draw_artist(art)
        if marker is not None:
            marker.set_xdata([log.times_s[i] - t0])
            ts.draw_artist(marker)
        rgba = np.asarray(canvas.buffer_rgba())
        images.append(Image.fromarray(rgba[..., :3].copy()).quantize(colors=128, method=Image.Quantize.MEDIANCUT))
    plt.close(fig)
    images[0].save(out, save_all=True, append_images=images[1:], duration=int(round(1000 / fps)), loop=0)
    return out
