"""The pure-data scoring scene (no SUMO): map layers, route, objects and red lights over 4 s.

Mirrors what NAVSIM's metric cache hands the scorer (navsim-metrics §2.5, §2.6, §5.2):

* :class:`ScoringMap`: map polygons tagged with a :class:`MapLayer`, the on-route lane set and the
  route centerline, with one :class:`~cosim.geometry.polygons.PolygonIndex` over all polygons.
* :class:`ScoringAgents`: T >= 41 frames at 0.1 s of oriented object boxes, their speeds, whether each
  object is a dynamic agent, the first-appearance speed NAVSIM classifies collisions with (§4.1 ⚠),
  and the per-frame red-light mask over the map polygons.
* :class:`ScoringScene`: the two together.
* :class:`SceneBatch`: G scenes over one map side by side, scored in one call (a scene is a batch of one).
* :class:`AgentTracks`: a scene's objects before ``ScoringAgents.build``; ``SceneBatch.from_tracks`` builds
  many scenes' objects in one ``build`` instead of one per scene and a stack.

All arrays are read-only after ``build``.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from typing import Sequence

import numpy as np

from cosim.arrays import fold
from cosim.geometry.polygons import PolygonIndex
from cosim.map.polyline import Polyline

__all__ = ["AgentTracks", "MapLayer", "SceneBatch", "ScoringAgents", "ScoringMap", "ScoringScene"]


class MapLayer(IntEnum):
    """nuPlan semantic layers that NAVSIM's drivable map loads (§2.6)."""

    ROADBLOCK = 0
    LANE = 1
    LANE_CONNECTOR = 2
    INTERSECTION = 3
    CARPARK_AREA = 4


DRIVABLE_LAYERS = (MapLayer.ROADBLOCK, MapLayer.INTERSECTION, MapLayer.CARPARK_AREA)  # DAC set (§3)
LANE_LAYERS = (MapLayer.LANE, MapLayer.LANE_CONNECTOR)


def _ro(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class ScoringMap:
    """P map polygons with layer tags, route membership and the route centerline.

    Attributes:
        polygons: P rings ``(Ni, 2)`` (world frame, m).
        poly_type: ``(P,)`` int8 :class:`MapLayer` values.
        poly_id: P string ids (a roadblock and a lane may share an id; ids are matched per layer).
        on_route: ``(P,)`` bool; True only for LANE / LANE_CONNECTOR polygons whose id is on the route.
        index: grid index over all P polygons (strict containment, like shapely ``contains``).
        centerline: route centerline (does not follow lane changes, §2.6).
        drivable_mask, lane_mask, intersection_mask: ``(P,)`` bool layer masks (derived);
            center_query_mask = on_route | intersection_mask.
        centerline_segments: (start ``(K, 2)``, direction ``(K, 2)``, squared length ``(K,)``) of
            the K centerline segments (derived; lengths floored at 1e-12).
    """

    polygons: tuple[np.ndarray, ...]
    poly_type: np.ndarray
    poly_id: tuple[str, ...]
    on_route: np.ndarray
    index: PolygonIndex
    centerline: Polyline
    drivable_mask: np.ndarray
    lane_mask: np.ndarray
    intersection_mask: np.ndarray
    center_query_mask: np.ndarray
    centerline_segments: tuple[np.ndarray, np.ndarray, np.ndarray]

    @classmethod
    def build(
        cls,
        polygons: Sequence[np.ndarray],
        types: Sequence[int | str | MapLayer],
        ids: Sequence[str],
        on_route_ids: Sequence[str],
        centerline_xy: np.ndarray,
        cell_m: float | None = None,
        index: PolygonIndex | None = None,
    ) -> "ScoringMap":
        """Build the map.

        Args:
            polygons: P arrays ``(Ni, 2)``.
            types: P layer tags (:class:`MapLayer`, its int value or its name, e.g. ``"LANE"``).
            ids: P string ids.
            on_route_ids: route lane ids (NAVSIM ``route_lane_ids``); only LANE / LANE_CONNECTOR
                polygons can be on route.
            centerline_xy: ``(M, 2)`` route centerline points, M >= 2.
            cell_m: grid cell of the polygon index (m); None: chosen by PolygonIndex.build.
            index: the index of these very polygons, built before (it depends on the polygons only, not
                on the route: one per map serves every route).
        """
        polys = tuple(_ro(np.asarray(p, dtype=np.float64).reshape(-1, 2)) for p in polygons)
        if not (len(polys) == len(types) == len(ids)):
            raise ValueError(f"polygons, types and ids differ in length: {len(polys)}, {len(types)}, {len(ids)}")
        if index is not None and index.n_polygons != len(polys):
            raise ValueError(f"the index holds {index.n_polygons} polygons, not these {len(polys)}")
        ptype = np.array([_layer(t) for t in types], dtype=np.int8)
        pid = tuple(str(i) for i in ids)
        route = set(str(i) for i in on_route_ids)
        lane = np.isin(ptype, [int(x) for x in LANE_LAYERS])
        on_route = lane & np.array([i in route for i in pid], dtype=bool)
        cl = np.asarray(centerline_xy, dtype=np.float64).reshape(-1, 2)
        if cl.shape[0] < 2:
            raise ValueError("centerline needs at least 2 points")
        line = Polyline.from_points(cl)
        seg_d = np.diff(line.points, axis=0)
        segments = (_ro(line.points[:-1]), _ro(seg_d), _ro(np.maximum((seg_d * seg_d).sum(-1), 1e-12)))
        return cls(
            polygons=polys,
            poly_type=_ro(ptype),
            poly_id=pid,
            on_route=_ro(on_route),
            index=index if index is not None else PolygonIndex.build(polys, cell_m=cell_m),
            centerline=line,
            drivable_mask=_ro(np.isin(ptype, [int(x) for x in DRIVABLE_LAYERS])),
            lane_mask=_ro(lane),
            intersection_mask=_ro(ptype == int(MapLayer.INTERSECTION)),
            center_query_mask=_ro(on_route | (ptype == int(MapLayer.INTERSECTION))),
            centerline_segments=segments,
        )

    @property
    def n_polygons(self) -> int:
        return len(self.polygons)

    def red_light_mask(self, red_ids_per_frame: Sequence[Sequence[str]], on_route_only: bool = True) -> np.ndarray:
        """Per-frame red lane ids -> ``(T, P)`` bool over this map's polygons (§5.2).

        An id selects the LANE_CONNECTOR (or LANE) polygons with that id. With ``on_route_only``
        (NAVSIM: only on-route connectors get red-light polygons) off-route ids are dropped.
        Raises ``KeyError`` naming an id that matches no lane polygon.
        """
        lookup: dict[str, list[int]] = {}
        for p in np.flatnonzero(self.lane_mask):
            lookup.setdefault(self.poly_id[p], []).append(int(p))
        out = np.zeros((len(red_ids_per_frame), self.n_polygons), dtype=bool)
        for t, ids in enumerate(red_ids_per_frame):
            for i in ids:
                if str(i) not in lookup:
                    raise KeyError(str(i))
                out[t, lookup[str(i)]] = True
        if on_route_only:
            out &= self.on_route[None]
        return out


def _layer(t: int | str | MapLayer) -> int:
    if isinstance(t, str):
        try:
            return int(MapLayer[t.upper()])
        except KeyError:
            raise ValueError(f"unknown map layer {t!r}; expected one of {[m.name for m in MapLayer]}") from None
    return int(MapLayer(int(t)))


@dataclass(frozen=True, eq=False)
class ScoringAgents:
    """Objects around the ego over T >= 41 frames at 0.1 s (frame 0 = now), and red lights.

    Attributes:
        boxes: ``(T, N, 5)`` box rows ``(cx, cy, yaw_rad, length_m, width_m)`` (box centre).
        valid: ``(T, N)`` bool, object present in frame t.
        speed_mps: ``(T, N)`` speed magnitude.
        is_agent: ``(N,)`` bool, VEHICLE / PEDESTRIAN / BICYCLE (NC value 0, can be "moving");
            False for static objects (cone, barrier, sign, generic: NC value 0.5, always "stopped").
        first_speed_mps: ``(N,)`` speed in the object's first valid frame (NaN if never present);
            NAVSIM's ``unique_objects`` classify collisions with it, not with the speed at t.
        ids: N object ids.
        red_light: ``(T_r, P)`` bool, map polygon p is a red on-route connector in frame t
            (T_r >= 41; frames past T_r count as no red light).
        radius_m: ``(T, N)`` bounding-circle radius ½·hypot(length, width) (NaN where invalid).
        max_radius_m: largest valid radius (0 without objects).
        track_bbox: ``(N, 4)`` (xmin, ymin, xmax, ymax) of the valid box centres over all frames
            (+inf / -inf for an object never present) for the collision broad phase.
    Frames beyond 41 are used only by the v1.1 TTC (t + offset up to 49, §4.4).
    """

    boxes: np.ndarray
    valid: np.ndarray
    speed_mps: np.ndarray
    is_agent: np.ndarray
    first_speed_mps: np.ndarray
    ids: tuple[str, ...]
    red_light: np.ndarray
    radius_m: np.ndarray
    max_radius_m: float
    track_bbox: np.ndarray

    @classmethod
    def build(
        cls,
        boxes: np.ndarray,
        valid: np.ndarray,
        speed_mps: np.ndarray,
        is_agent: np.ndarray,
        red_light: np.ndarray,
        ids: Sequence[str] | None = None,
    ) -> "ScoringAgents":
        boxes = np.asarray(boxes, dtype=np.float64)
        if boxes.ndim != 3 or boxes.shape[2] != 5:
            raise ValueError(f"boxes must be (T, N, 5), got {boxes.shape}")
        t, n = boxes.shape[:2]
        valid = np.asarray(valid, dtype=bool)
        speed = np.asarray(speed_mps, dtype=np.float64)
        agent = np.asarray(is_agent, dtype=bool)
        red = np.asarray(red_light, dtype=bool)
        if valid.shape != (t, n) or speed.shape != (t, n) or agent.shape != (n,):
            raise ValueError(f"valid/speed must be {(t, n)} and is_agent {(n,)}")
        if red.ndim != 2:
            raise ValueError(f"red_light must be (T, P), got {red.shape}")
        ids = tuple(map(str, range(n) if ids is None else ids))
        if len(ids) != n:
            raise ValueError(f"{len(ids)} ids for {n} objects")
        present = valid.any(axis=0)
        first = np.argmax(valid, axis=0)
        first_speed = np.where(present, speed[first, np.arange(n)], np.nan)
        ok = valid & fold(np.logical_and, np.isfinite(boxes))
        radius = 0.5 * np.hypot(boxes[..., 3], boxes[..., 4])
        bbox = np.full((n, 4), np.inf)
        bbox[:, 2:] = -np.inf
        if ok.all():  # every object at every instant (PDM-Closed's constant-velocity view): the plain reductions
            max_r = float(radius.max()) if radius.size else 0.0
            if n and t:
                bbox[:] = np.stack([boxes[..., 0].min(0), boxes[..., 1].min(0), boxes[..., 0].max(0),
                                    boxes[..., 1].max(0)], 1)
        else:
            radius = np.where(ok, radius, np.nan)
            max_r = float(np.nanmax(radius)) if ok.any() else 0.0
            x = np.where(ok, boxes[..., 0], np.nan)
            y = np.where(ok, boxes[..., 1], np.nan)
            seen = ok.any(axis=0)
            if seen.any():
                xs, ys = x[:, seen], y[:, seen]
                bbox[seen] = np.stack([np.nanmin(xs, 0), np.nanmin(ys, 0), np.nanmax(xs, 0), np.nanmax(ys, 0)], 1)
        arrays = (boxes, valid, speed, agent, first_speed)
        return cls(*(_ro(a) for a in arrays), ids, _ro(red), _ro(radius), max_r, _ro(bbox))

    @classmethod
    def empty(cls, n_frames: int, n_polygons: int) -> "ScoringAgents":
        return cls.build(
            np.zeros((n_frames, 0, 5)),
            np.zeros((n_frames, 0), bool),
            np.zeros((n_frames, 0)),
            np.zeros(0, bool),
            np.zeros((n_frames, n_polygons), bool),
        )

    @property
    def n_frames(self) -> int:
        return self.boxes.shape[0]

    @property
    def n_objects(self) -> int:
        return self.boxes.shape[1]


@dataclass(frozen=True, eq=False)
class AgentTracks:
    """One scene's objects as :meth:`ScoringAgents.build` takes them: boxes (T, N, 5), valid (T, N), speed_mps
    (T, N), is_agent (N,), red_light (T_r, P), ids (N) or None (0 .. N-1)."""

    boxes: np.ndarray
    valid: np.ndarray
    speed_mps: np.ndarray
    is_agent: np.ndarray
    red_light: np.ndarray
    ids: Sequence[str] | None = None

    def build(self) -> "ScoringAgents":
        return ScoringAgents.build(self.boxes, self.valid, self.speed_mps, self.is_agent, self.red_light, self.ids)


@dataclass(frozen=True, eq=False)
class ScoringScene:
    map: ScoringMap
    agents: ScoringAgents

    def __post_init__(self) -> None:
        if self.agents.red_light.shape[1] != self.map.n_polygons:
            raise ValueError(
                f"red_light covers {self.agents.red_light.shape[1]} polygons, map has {self.map.n_polygons}"
            )


@dataclass(frozen=True, eq=False)
class SceneBatch:
    """G scenes over one map, for scoring G groups of B proposals in one call (group g's proposals only meet
    group g's objects and red lights).

    Attributes:
        map: the scenes' shared map.
        agents: every scene's objects side by side, ``(T, N = sum N_g, ...)`` (its ``red_light`` is the first
            scene's; use ``red_light``). ``ids`` are the scenes' own (unique within a group only).
        red_light: ``(G, T_r, P)`` bool, each scene's red-light mask.
        obj_start: ``(G + 1,)`` int64, group g's objects are ``obj_start[g] : obj_start[g + 1]``.
        obj_group: ``(N,)`` int64 group of each object.
    """

    map: ScoringMap
    agents: ScoringAgents
    red_light: np.ndarray
    obj_start: np.ndarray
    obj_group: np.ndarray

    @classmethod
    def stack(cls, scenes: Sequence[ScoringScene]) -> "SceneBatch":
        """Scenes over the same map (the same object), agents over the same number of frames."""
        if not scenes:
            raise ValueError("a scene batch needs at least one scene")
        smap = scenes[0].map
        if any(s.map is not smap for s in scenes):
            raise ValueError("the scenes of a batch must share one ScoringMap")
        ags = [s.agents for s in scenes]
        if len({a.n_frames for a in ags}) != 1 or len({a.red_light.shape for a in ags}) != 1:
            raise ValueError("the scenes of a batch must cover the same frames")
        if len(ags) == 1:
            a = ags[0]
            red = a.red_light[None]
        else:
            cat = np.concatenate
            a = ScoringAgents(
                boxes=_ro(cat([x.boxes for x in ags], axis=1)), valid=_ro(cat([x.valid for x in ags], axis=1)),
                speed_mps=_ro(cat([x.speed_mps for x in ags], axis=1)), is_agent=_ro(cat([x.is_agent for x in ags])),
                first_speed_mps=_ro(cat([x.first_speed_mps for x in ags])),
                ids=tuple(i for x in ags for i in x.ids), red_light=ags[0].red_light,
                radius_m=_ro(cat([x.radius_m for x in ags], axis=1)), max_radius_m=max(x.max_radius_m for x in ags),
                track_bbox=_ro(cat([x.track_bbox for x in ags])))
            red = np.stack([x.red_light for x in ags])
        counts = np.array([x.n_objects for x in ags], dtype=np.int64)
        start = np.concatenate([[0], np.cumsum(counts)])
        return cls(smap, a, _ro(red), _ro(start), _ro(np.repeat(np.arange(len(ags), dtype=np.int64), counts)))

    @classmethod
    def from_tracks(cls, smap: "ScoringMap", tracks: Sequence[AgentTracks]) -> "SceneBatch":
        """stack() of the scenes (smap, tracks[g].build()), with every scene's objects built in one
        ScoringAgents.build: each object's derived columns (first speed, radius, track box) are its own, and the
        largest radius is the largest of the scenes', so the batch is the same (tests/scoring/test_scene.py)."""
        if not tracks:
            raise ValueError("a scene batch needs at least one scene")
        if len(tracks) == 1:
            return cls.stack([ScoringScene(smap, tracks[0].build())])
        shapes = {(np.shape(t.boxes)[0], np.shape(t.red_light)) for t in tracks}
        if len(shapes) != 1:
            raise ValueError("the scenes of a batch must cover the same frames")
        red = np.stack([np.asarray(t.red_light, dtype=bool) for t in tracks])
        if red.ndim != 3 or red.shape[2] != smap.n_polygons:
            raise ValueError(f"red_light covers {red.shape[-1]} polygons, map has {smap.n_polygons}")
        counts = np.array([np.shape(t.is_agent)[0] for t in tracks], dtype=np.int64)
        ids = [str(i) for t, n in zip(tracks, counts) for i in (range(n) if t.ids is None else t.ids)]
        cat = np.concatenate
        return cls.from_columns(smap, cat([t.boxes for t in tracks], axis=1), cat([t.valid for t in tracks], axis=1),
                                cat([t.speed_mps for t in tracks], axis=1), cat([t.is_agent for t in tracks]), red, ids,
                                counts)

    @classmethod
    def from_columns(cls, smap: "ScoringMap", boxes: np.ndarray, valid: np.ndarray, speed_mps: np.ndarray,
                     is_agent: np.ndarray, red_light: np.ndarray, ids: Sequence[str], counts: np.ndarray) -> "SceneBatch":
        """from_tracks of G scenes whose objects come end to end already: boxes (T, N, 5), valid and speed_mps
        (T, N), is_agent (N,), ids (N), counts (G,) objects per scene, red_light (G, T_r, P)."""
        red = np.asarray(red_light, dtype=bool)
        if red.ndim != 3 or red.shape[2] != smap.n_polygons:
            raise ValueError(f"red_light covers {red.shape[-1]} polygons, map has {smap.n_polygons}")
        counts = np.asarray(counts, dtype=np.int64)
        a = ScoringAgents.build(boxes, valid, speed_mps, is_agent, red[0], ids)
        start = np.concatenate([[0], np.cumsum(counts)])
        return cls(smap, a, _ro(red), _ro(start), _ro(np.repeat(np.arange(len(counts), dtype=np.int64), counts)))

    @property
    def n_groups(self) -> int:
        return self.red_light.shape[0]

    @property
    def max_objects(self) -> int:
        """The most objects any one group has."""
        return int(np.diff(self.obj_start).max())
