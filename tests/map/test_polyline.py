"""Polyline.project_point (the per-step route progress, on floats) is project() of one point, bit for bit."""

import numpy as np

from cosim.map.polyline import Polyline


def test_project_point_is_project_bit_for_bit():
    rng = np.random.default_rng(0)
    # a winding line with short and long segments, a hairpin (a point near two segments) and a repeated stretch
    t = np.concatenate([np.linspace(0, 3 * np.pi, 40), np.linspace(3 * np.pi, 3.2 * np.pi, 3)])
    pts = np.stack([t * 10.0, 15.0 * np.sin(t)], 1)
    pts = np.vstack([pts, pts[-1] + [0.0, 0.4], pts[::-1][:10] + [0.0, 0.8]])
    line = Polyline.from_points(pts)
    n = 0
    for _ in range(3000):
        s0 = rng.uniform(0, line.length_m - 1.0)
        xy = line.interpolate(s0)[:2] + rng.normal(0, 4.0, 2) * rng.choice([0.0, 0.01, 1.0])
        window = None if rng.random() < 0.3 else (s0 - rng.uniform(0, 10), s0 + rng.uniform(0.5, 60))
        if rng.random() < 0.2:  # a window starting or ending exactly at a vertex (searchsorted's sides)
            k = int(rng.integers(1, len(line.s_m) - 2))
            window = (float(line.s_m[k]), float(line.s_m[k + 1])) if rng.random() < 0.5 else (s0 - 5.0, float(line.s_m[k]))
            s0 = window[0]
            xy = line.interpolate(s0 + 0.3)[:2] + rng.normal(0, 2.0, 2)
        want = line.project(xy, window)
        got = line.project_point(float(xy[0]), float(xy[1]), window)
        assert (float(want[0]), float(want[1])) == got, (xy, window)
        n += got[1] == 0.0
    assert n > 100  # points on the line itself (lateral offset exactly 0) were among them


def test_interpolate_from_the_segment_tables_is_the_direct_arithmetic():
    """interpolate, interpolate_with_normals and heading_at read per-segment tables (vector, length, heading,
    normal) computed once: the same bits as the segment's arithmetic done at each arc length, at vertices, at and
    past both ends, and over a segment shorter than 1e-6 m that from_points keeps apart from its neighbours."""
    rng = np.random.default_rng(1)
    t = np.linspace(0, 2 * np.pi, 30)
    line = Polyline.from_points(np.vstack([np.stack([t * 7.0, 9.0 * np.sin(t)], 1), [[44.0, -0.5], [44.0, -0.5 + 2e-6]]]))
    s = np.concatenate([rng.uniform(-5, line.length_m + 5, 500), line.s_m, [0.0, line.length_m, -1.0, 1e9]])
    s = s.reshape(2, -1, 2)  # any leading shape

    sc = np.minimum(np.maximum(s, 0.0), line.length_m)
    i = np.minimum(np.maximum(np.searchsorted(line.s_m, sc, side="right") - 1, 0), len(line.s_m) - 2)
    seg = line.points[i + 1] - line.points[i]
    frac = (sc - line.s_m[i]) / np.maximum(line.s_m[i + 1] - line.s_m[i], 1e-9)
    xy = line.points[i] + frac[..., None] * seg
    heading = np.arctan2(seg[..., 1], seg[..., 0])

    poses = line.interpolate(s)
    assert poses.shape == s.shape + (3,)
    assert poses[..., :2].tobytes() == xy.tobytes() and poses[..., 2].tobytes() == heading.tobytes()
    poses2, normals = line.interpolate_with_normals(s)
    assert poses2.tobytes() == poses.tobytes()
    assert normals.tobytes() == np.stack([-np.sin(heading), np.cos(heading)], -1).tobytes()
    assert line.heading_at(s).tobytes() == heading.tobytes()
