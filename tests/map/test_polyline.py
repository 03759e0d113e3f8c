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
