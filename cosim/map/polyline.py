"""Arc-length parameterised polylines: projection and interpolation, vectorised."""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from cosim.arrays import norm_xy


@dataclass(frozen=True)
class Polyline:
    """A 2-D polyline with cumulative arc length.

    points: (N, 2) world coordinates, consecutive duplicates removed; s_m: (N,) arc length.
    """

    points: np.ndarray
    s_m: np.ndarray = field(repr=False)

    @staticmethod
    def from_points(points: np.ndarray) -> "Polyline":
        p = np.asarray(points, dtype=float).reshape(-1, 2)
        if len(p) > 1:
            keep = np.ones(len(p), bool)
            keep[1:] = norm_xy(np.diff(p, axis=0)) > 1e-6
            p = p[keep]
        if len(p) == 1:
            p = np.vstack([p, p + [1e-3, 0.0]])
        s = np.concatenate([[0.0], np.cumsum(norm_xy(np.diff(p, axis=0)))])
        return Polyline(p, s)

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    @cached_property
    def _segments(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Per segment (N-1,): its vector (N-1, 2), its length (at least 1e-9), its heading and its left normal
        (N-1, 2): what interpolate would otherwise compute again for every arc length it is given."""
        seg = self.points[1:] - self.points[:-1]
        heading = np.arctan2(seg[:, 1], seg[:, 0])
        return seg, np.maximum(self.s_m[1:] - self.s_m[:-1], 1e-9), heading, np.stack([-np.sin(heading), np.cos(heading)], 1)

    def _segment_at(self, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(...,) arc lengths -> (clamped arc lengths, their segment (...,))."""
        # minimum/maximum rather than np.clip: the same values, a fraction of the per-call cost
        s = np.minimum(np.maximum(np.asarray(s_m, dtype=float), 0.0), self.length_m)
        return s, np.minimum(np.maximum(np.searchsorted(self.s_m, s, side="right") - 1, 0), len(self.s_m) - 2)

    def interpolate(self, s_m: np.ndarray) -> np.ndarray:
        """(...,) arc lengths -> (..., 3) poses (x, y, heading); clamped to the ends."""
        return self._poses_at(s_m)[0]

    def interpolate_with_normals(self, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """interpolate, and the left normals (-sin, cos of the heading) (..., 2) at those arc lengths."""
        poses, i = self._poses_at(s_m)
        return poses, self._segments[3][i]

    def _poses_at(self, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(interpolate's poses, their segments (...,))."""
        s, i = self._segment_at(s_m)
        seg, seg_len, heading, _ = self._segments
        t = ((s - self.s_m[i]) / seg_len[i])[..., None]
        xy = self.points[i] + t * seg[i]
        return np.concatenate([xy, heading[i][..., None]], axis=-1), i

    def heading_at(self, s_m: np.ndarray) -> np.ndarray:
        """interpolate(s_m)[..., 2] without the positions."""
        return self._segments[2][self._segment_at(s_m)[1]]

    def window(self, s_range_m: tuple[float, float]) -> tuple[int, int]:
        """(i0, i1): the vertices ``points[i0:i1 + 1]`` of the segments overlapping that arc-length window."""
        i0 = max(int(np.searchsorted(self.s_m, s_range_m[0], side="right")) - 1, 0)
        i1 = min(max(int(np.searchsorted(self.s_m, s_range_m[1])), i0 + 1), len(self.points) - 1)
        return i0, i1

    def project(self, xy: np.ndarray, s_range_m: tuple[float, float] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(..., 2) points -> (arc length (...,), signed lateral offset (...,), left positive).

        s_range_m restricts the search to the segments overlapping that arc-length window (cheaper
        on long routes, and disambiguates routes that pass the same place twice).
        """
        q = np.asarray(xy, dtype=float)
        i0, i1 = (0, len(self.points) - 1) if s_range_m is None else self.window(s_range_m)
        s, lat = self._nearest(q.reshape(-1, 2), i0, i1)
        return s.reshape(q.shape[:-1]), lat.reshape(q.shape[:-1])

    @cached_property
    def origin(self) -> tuple[float, float]:
        """project() of the point (0, 0) as floats, once per line: an ego-frame line's arc length and lateral offset
        of the ego, which a plan's post-processing asks up to three times (~80 us a call on arrays)."""
        s, lat = self.project(np.zeros(2))
        return float(s), float(lat)

    def windows(self, lo_m: np.ndarray, hi_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """window() of many arc-length windows at once: (i0 (W,), i1 (W,)), the same indices."""
        i0 = np.maximum(np.searchsorted(self.s_m, lo_m, side="right") - 1, 0)
        return i0, np.minimum(np.maximum(np.searchsorted(self.s_m, hi_m), i0 + 1), len(self.points) - 1)

    def project_in_windows(self, xy: np.ndarray, i0: np.ndarray, i1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """project() of points ``(P, 2)`` each restricted to its own segments ``i0[p] <= j < i1[p]`` (window()'s
        indices): the same bits as one project() call per window, in one pass over the segments of their union
        (a segment outside a point's window is infinitely far from it)."""
        return self._nearest(np.asarray(xy, dtype=float).reshape(-1, 2), int(i0.min()), int(i1.max()), (i0, i1))

    def _nearest(self, flat: np.ndarray, u0: int, u1: int, own: tuple | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(arc length, signed lateral offset) (P,) of points (P, 2) on their nearest of the segments u0 .. u1 - 1
        (own: (i0 (P,), i1 (P,)), each point's own part of them)."""
        a = self.points[u0:u1]
        d = self.points[u0 + 1:u1 + 1] - a
        # x and y as separate (points, segments) planes: the same arithmetic as on (points, segments, 2)
        # arrays summed over the last axis (a sum of two is one addition), without the 3-D temporaries
        ax, ay, dx, dy = a[:, 0], a[:, 1], d[:, 0], d[:, 1]
        qx, qy = flat[:, 0:1], flat[:, 1:2]
        dd = np.maximum(dx * dx + dy * dy, 1e-12)
        rx, ry = qx - ax, qy - ay
        t = np.minimum(np.maximum((rx * dx + ry * dy) / dd, 0.0), 1.0)
        ex, ey = qx - (ax + t * dx), qy - (ay + t * dy)
        dist2 = ex * ex + ey * ey
        if own is not None:
            j = np.arange(u0, u1)
            dist2[(j < own[0][:, None]) | (j >= own[1][:, None])] = np.inf
        k = np.argmin(dist2, axis=1)
        rows = np.arange(len(flat))
        s = self.s_m[u0 + k] + t[rows, k] * np.sqrt(dd[k])
        cross = dx[k] * ry[rows, k] - dy[k] * rx[rows, k]
        return s, np.sign(cross) * np.sqrt(dist2[rows, k])

    @cached_property
    def _floats(self) -> tuple[list, list, list]:
        return self.points[:, 0].tolist(), self.points[:, 1].tolist(), self.s_m.tolist()

    def project_point(self, x: float, y: float, s_range_m: tuple[float, float] | None = None) -> tuple[float, float]:
        """project() of one point, on floats: numpy's operations in its order (the same bits) without ~25 array
        calls, for the per-step route progress (0.23 ms a call on arrays)."""
        px, py, sm = self._floats
        if s_range_m is None:
            i0, i1 = 0, len(px) - 1
        else:  # window(): searchsorted right / left are bisect right / left
            i0 = max(bisect.bisect_right(sm, s_range_m[0]) - 1, 0)
            i1 = min(max(bisect.bisect_left(sm, s_range_m[1]), i0 + 1), len(px) - 1)
        best = None
        for j in range(i0, i1):
            ax, ay = px[j], py[j]
            dx, dy = px[j + 1] - ax, py[j + 1] - ay
            dd = dx * dx + dy * dy  # max(., 1e-12), then min(max(., 0), 1), as builtin max / min decide it
            if 1e-12 > dd:
                dd = 1e-12
            rx, ry = x - ax, y - ay
            t = (rx * dx + ry * dy) / dd
            if 0.0 > t:
                t = 0.0
            if 1.0 < t:
                t = 1.0
            ex, ey = x - (ax + t * dx), y - (ay + t * dy)
            d2 = ex * ex + ey * ey
            if best is None or d2 < best[0]:  # argmin: the first of equal distances
                best = (d2, j, t, dd, dx, dy, rx, ry)
        d2, j, t, dd, dx, dy, rx, ry = best
        cross = dx * ry - dy * rx
        return sm[j] + t * math.sqrt(dd), ((cross > 0) - (cross < 0)) * math.sqrt(d2)

    def resample(self, n: int) -> np.ndarray:
        """(n, 2) points equally spaced in arc length."""
        return self.interpolate(np.linspace(0.0, self.length_m, n))[:, :2]

    def offset(self, lateral_m: float) -> "Polyline":
        """A parallel polyline, `lateral_m` to the left (negative: right)."""
        tang = np.gradient(self.points, axis=0)
        tang /= np.maximum(np.linalg.norm(tang, axis=1, keepdims=True), 1e-9)
        normal = np.stack([-tang[:, 1], tang[:, 0]], axis=1)
        return Polyline.from_points(self.points + lateral_m * normal)
