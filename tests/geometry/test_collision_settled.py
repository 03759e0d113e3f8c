"""The default narrow phase (separating-axis margin settles clear cases, fcl decides near-contacts)
gives fcl's answer on every pair, touching boxes included."""

import numpy as np

from cosim.geometry import collision as C


def _pairs(seed: int):
    rng = np.random.default_rng(seed)
    k = 20000

    def boxes():
        return np.column_stack([rng.uniform(-5, 5, k), rng.uniform(-5, 5, k), rng.uniform(-4, 4, k),
                                rng.uniform(0.5, 6, k), rng.uniform(0.5, 3, k)])

    a, b = boxes(), boxes()
    # exactly touching, front to back and side to side (closed boxes: fcl and shapely report an overlap)
    t = a[:4000].copy()
    front = t.copy()
    front[:, 0] += np.cos(t[:, 2]) * t[:, 3]
    front[:, 1] += np.sin(t[:, 2]) * t[:, 3]
    side = t.copy()
    side[:, 0] -= np.sin(t[:, 2]) * t[:, 4]
    side[:, 1] += np.cos(t[:, 2]) * t[:, 4]
    return np.vstack([a, t, t]), np.vstack([b, front, side])


def test_settled_narrow_phase_equals_fcl_everywhere():
    for seed in (0, 1):
        a, b = _pairs(seed)
        want = C._narrow_fcl(a, b)
        np.testing.assert_array_equal(C._narrow_fcl_settled(a, b), want)
        assert want[-8000:].mean() > 0.3  # the touching pairs really are borderline for fcl


def test_the_public_api_uses_it():
    a, b = _pairs(2)
    np.testing.assert_array_equal(C.pairwise_overlap(a, b), C._narrow_fcl(a, b) & (
        np.einsum("ij,ij->i", a[:, :2] - b[:, :2], a[:, :2] - b[:, :2])
        <= (0.5 * np.hypot(a[:, 3], a[:, 4]) + 0.5 * np.hypot(b[:, 3], b[:, 4])) ** 2))
