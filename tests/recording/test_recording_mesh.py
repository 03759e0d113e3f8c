"""The road surface mesh: ear clipping and lane strips cover the polygons exactly; the GLB loads."""

import io

import numpy as np

from cosim.recording.mesh import ear_clip, lane_strip, road_glb, signed_area


def _area(v, faces):
    return sum(signed_area(v[f]) for f in faces)


def test_ear_clip_concave_both_orientations():
    u = np.array([[0, 0], [6, 0], [6, 6], [4, 6], [4, 2], [2, 2], [2, 6], [0, 6], [0, 0]], float)  # a U, closed
    for poly in (u, u[::-1]):
        v, f = ear_clip(poly)
        assert len(f) == len(v) - 2
        assert all(signed_area(v[t]) > 0 for t in f)  # all counter-clockwise, none degenerate
        assert np.isclose(_area(v, f), 28.0)


def test_lane_strip_area():
    c = np.column_stack([np.linspace(0, 100, 11), np.zeros(11)])
    v, f = lane_strip(c, 3.5)
    assert len(f) == 20 and np.isclose(_area(v, f), 350.0)


def test_road_glb_in_gltf_axes(nets):
    import trimesh

    from cosim.map import load_map

    m = load_map(nets["cross"])
    glb = road_glb(m)
    assert glb[:4] == b"glTF"
    scene = trimesh.load(io.BytesIO(glb), file_type="glb")
    lo, hi = scene.bounds
    allpts = np.vstack(m.lane_polygons)
    # world (x, y, z) is stored as glTF (x, z, -y): flat in glTF's y
    assert np.isclose(lo[1], 0) and np.isclose(hi[1], 0)
    assert np.isclose(lo[0], allpts[:, 0].min(), atol=1.0) and np.isclose(-hi[2], allpts[:, 1].min(), atol=1.0)


def test_road_glb_reads_back_in_trimesh_as_written(nets):
    """trimesh, an independent glTF reader, gets back each colour's mesh: vertices (float32), faces, colour."""
    import trimesh

    from cosim.map import load_map
    from cosim.recording.mesh import road_meshes

    m = load_map(nets["cross"])
    scene = trimesh.load(io.BytesIO(road_glb(m)), file_type="glb")
    meshes = road_meshes(m)
    assert sorted(scene.geometry) == sorted(name for name, *_ in meshes) and len(meshes) == 2
    for name, v, f, rgba in meshes:
        g = scene.geometry[name]
        assert np.allclose(g.vertices, v, atol=1e-4) and np.array_equal(g.faces, f)
        assert tuple(g.visual.material.baseColorFactor) == rgba
