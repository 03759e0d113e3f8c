"""Oriented-box overlap: bounding-circle broad phase + fcl (and numpy SAT) narrow phase."""

from __future__ import annotations

import numpy as np
import pytest

from cosim.geometry import collision
from cosim.geometry.boxes import box_corners
from cosim.geometry.collision import boxes_overlap, boxes_overlap_batch, pairwise_overlap

PHASES = ["fcl", "sat"]


def ov(a, b, phase):
    """Overlap of two box rows, through both public entry points (which must agree)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    pair = bool(pairwise_overlap(a, b, narrow_phase=phase))
    grid = boxes_overlap(a[None], b[None, None], narrow_phase=phase)
    assert grid.shape == (1, 1) and bool(grid[0, 0]) == pair
    return pair


@pytest.mark.parametrize("phase", PHASES)
def test_separated_and_overlapping_axis_aligned(phase):
    a = [0, 0, 0, 4, 2]
    assert not ov(a, [4.1, 0, 0, 4, 2], phase)  # 0.1 m gap along x
    assert ov(a, [3.9, 0, 0, 4, 2], phase)
    assert not ov(a, [0, 2.05, 0, 4, 2], phase)  # 0.05 m gap along y
    assert ov(a, [0, 1.95, 0, 4, 2], phase)
    assert ov(a, [0.5, 0.2, 0, 1, 1], phase)  # fully contained


@pytest.mark.parametrize("phase", PHASES)
def test_rotated_boxes_overlapping_only_at_corners(phase):
    yaw = 0.3
    f, l = np.array([np.cos(yaw), np.sin(yaw)]), np.array([-np.sin(yaw), np.cos(yaw)])
    # Same yaw, offset (L - 0.1, W - 0.1) in the box frame: a 0.1 x 0.1 corner overlap.
    c = 3.9 * f + 1.9 * l
    assert ov([0, 0, yaw, 4, 2], [c[0], c[1], yaw, 4, 2], phase)
    # Offset (L + 0.05, W - 1): circles intersect (4.17 < 4.47) but separated along the heading.
    c = 4.05 * f + 1.0 * l
    assert not ov([0, 0, yaw, 4, 2], [c[0], c[1], yaw, 4, 2], phase)


@pytest.mark.parametrize("phase", PHASES)
def test_45_degree_box_near_axis_aligned_box(phase):
    a = [0, 0, 0, 4, 2]  # corner (2, 1)
    # A 2 x 2 square turned 45° is |x - cx| + |y - cy| <= sqrt(2).
    # Centre (2.9, 1.9): |2 - 2.9| + |1 - 1.9| = 1.8 > 1.414, no overlap, though the bounding circles
    # (2.236 + 1.414 = 3.65 > |c| = 3.47) do.
    far = [2.9, 1.9, np.pi / 4, 2, 2]
    assert np.hypot(2.9, 1.9) < 0.5 * np.hypot(4, 2) + np.sqrt(2)
    assert not ov(a, far, phase)
    # Centre (2.5, 1.5): A's corner (2, 1) lies inside the diamond (1.0 < 1.414) while no corner of the
    # diamond lies in A: only a corner of A pokes in.
    near = [2.5, 1.5, np.pi / 4, 2, 2]
    assert ov(a, near, phase)


@pytest.mark.parametrize("phase", PHASES)
def test_rotation_sign_and_quaternion_order(phase):
    # A long thin box along (1, 1) covers (3, 3) but not (3, -3): catches a wrong yaw sign or a
    # quaternion given in (x, y, z, w) order.
    rod = [0, 0, np.pi / 4, 10, 1]
    assert ov(rod, [3, 3, 0, 1, 1], phase)
    assert not ov(rod, [3, -3, 0, 1, 1], phase)
    assert ov([0, 0, np.pi / 2, 10, 1], [0, 4, 0, 1, 1], phase)
    assert not ov([0, 0, 0, 10, 1], [0, 4, 0, 1, 1], phase)


@pytest.mark.parametrize("phase", PHASES)
def test_boxes_overlap_shapes_and_validity(phase):
    t, n = 5, 3
    ego = np.tile([0.0, 0.0, 0.0, 4.0, 2.0], (t, 1))
    ego[:, 0] = np.arange(t) * 3.0  # ego drives along x
    agents = np.tile([0.0, 0.0, 0.0, 4.0, 2.0], (t, n, 1))
    agents[:, 0, :2] = ego[:, :2]  # agent 0 sits on the ego every step
    agents[:, 1, 0], agents[:, 1, 1] = 6.0, 0.0  # agent 1 parked at x = 6: overlap when |x_ego - 6| < 4
    agents[:, 2, 1] = 50.0  # agent 2 far away
    valid = np.ones((t, n), bool)
    valid[2, 0] = False
    out = boxes_overlap(ego, agents, valid, narrow_phase=phase)
    assert out.shape == (t, n) and out.dtype == bool
    assert out[:, 0].tolist() == [True, True, False, True, True]  # invalid at t=2 never collides
    assert out[:, 1].tolist() == [False, True, True, True, False]  # ego x = 0, 3, 6, 9, 12
    assert not out[:, 2].any()
    assert not boxes_overlap(ego, agents, np.zeros((t, n), bool), narrow_phase=phase).any()
    # Non-finite rows are ignored, not errors.
    agents_nan = agents.copy()
    agents_nan[0, 0] = np.nan
    assert not boxes_overlap(ego, agents_nan, valid, narrow_phase=phase)[0, 0]
    # Only the yaw is NaN, or the box has no width: still never an overlap, even sitting on the ego.
    agents_bad = agents.copy()
    agents_bad[1, 0, 2] = np.nan
    agents_bad[3, 0, 4] = 0.0
    out_bad = boxes_overlap(ego, agents_bad, valid, narrow_phase=phase)
    assert out_bad[:, 0].tolist() == [True, False, False, False, True]


@pytest.mark.parametrize("phase", PHASES)
def test_batch_matches_single(phase):
    rng = np.random.default_rng(5)
    b, t, n = 4, 6, 7
    ego = np.zeros((b, t, 5))
    ego[..., :2] = rng.uniform(-6, 6, (b, t, 2))
    ego[..., 2] = rng.uniform(-np.pi, np.pi, (b, t))
    ego[..., 3:] = (5.2, 2.3)
    agents = np.zeros((t, n, 5))
    agents[..., :2] = rng.uniform(-8, 8, (t, n, 2))
    agents[..., 2] = rng.uniform(-np.pi, np.pi, (t, n))
    agents[..., 3:] = rng.uniform(1, 5, (t, n, 2))
    valid = rng.random((t, n)) > 0.2
    out = boxes_overlap_batch(ego, agents, valid, narrow_phase=phase)
    assert out.shape == (b, t, n)
    for i in range(b):
        np.testing.assert_array_equal(out[i], boxes_overlap(ego[i], agents, valid, narrow_phase=phase))
    assert 0 < out.sum() < out.size
    assert not out[:, ~valid].any()


def _segments_cross(p, q, r, s):
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    return orient(p, q, r) * orient(p, q, s) < 0 and orient(r, s, p) * orient(r, s, q) < 0


def _point_in_convex(pt, quad):
    # quad is counter-clockwise (FL, RL, RR, FR)
    return all(
        (quad[(i + 1) % 4][0] - quad[i][0]) * (pt[1] - quad[i][1])
        - (quad[(i + 1) % 4][1] - quad[i][1]) * (pt[0] - quad[i][0])
        > 0
        for i in range(4)
    )


def _reference_overlap(a_row, b_row):
    qa, qb = box_corners(*a_row).tolist(), box_corners(*b_row).tolist()
    if any(_point_in_convex(p, qb) for p in qa) or any(_point_in_convex(p, qa) for p in qb):
        return True
    return any(
        _segments_cross(qa[i], qa[(i + 1) % 4], qb[j], qb[(j + 1) % 4]) for i in range(4) for j in range(4)
    )


def test_random_pairs_match_pure_python_reference():
    rng = np.random.default_rng(42)
    k = 600
    a = np.c_[rng.uniform(-1, 1, (k, 2)), rng.uniform(-np.pi, np.pi, k), rng.uniform(0.5, 6, (k, 2))]
    b = np.c_[rng.uniform(-6, 6, (k, 2)), rng.uniform(-np.pi, np.pi, k), rng.uniform(0.5, 6, (k, 2))]
    ref = np.array([_reference_overlap(a[i], b[i]) for i in range(k)])
    assert 50 < ref.sum() < k - 50
    np.testing.assert_array_equal(pairwise_overlap(a, b, "fcl"), ref)
    np.testing.assert_array_equal(pairwise_overlap(a, b, "sat"), ref)


def test_fcl_objects_are_reused():
    ego = np.tile([0.0, 0.0, 0.0, 4.0, 2.0], (10, 1))
    agents = np.tile([1.0, 0.5, 0.2, 4.0, 2.0], (10, 2, 1))
    boxes_overlap(ego, agents)
    cache = collision._cache()
    sizes = (len(cache._slots[0]), len(cache._slots[1]))
    for _ in range(3):
        assert boxes_overlap(ego, agents).all()
    assert (len(cache._slots[0]), len(cache._slots[1])) == sizes
    assert not cache.result.contacts  # the shared result does not accumulate contacts


def test_bad_shapes_raise():
    with pytest.raises(ValueError):
        boxes_overlap(np.zeros((3, 5)), np.zeros((4, 2, 5)))
    with pytest.raises(ValueError):
        boxes_overlap(np.zeros((3, 5)), np.zeros((3, 2, 5)), np.ones((3, 3), bool))
    with pytest.raises(ValueError):
        boxes_overlap_batch(np.zeros((3, 5)), np.zeros((3, 2, 5)))
