"""The road surface as a triangle mesh (lanes by strip triangulation, junctions by ear clipping),
exported as a binary glTF (written here, see `_glb`) for a foxglove.ModelPrimitive.

glTF is y-up; Foxglove turns loaded glTF scenes +90° about x into its z-up world, so a world point
(x, y, z) is stored as (x, z, -y) and shows where it belongs (any other glTF viewer shows the road
lying flat, as the format expects).
"""

from __future__ import annotations

import json
import struct

import numpy as np

from cosim.map.netmap import MapData

ROAD_RGBA = (72, 74, 80, 255)
JUNCTION_RGBA = (64, 66, 72, 255)


def lane_strip(center: np.ndarray, width_m: float) -> tuple[np.ndarray, np.ndarray]:
    """A lane's surface from its centre line: (2n, 2) vertices (right border, then left), (2n-2, 3) faces (ccw)."""
    c = np.asarray(center, float)
    n = len(c)
    tang = np.gradient(c, axis=0)
    tang /= np.maximum(np.linalg.norm(tang, axis=1, keepdims=True), 1e-9)
    normal = np.stack([-tang[:, 1], tang[:, 0]], axis=1)
    right, left = c - width_m / 2 * normal, c + width_m / 2 * normal
    i = np.arange(n - 1)
    faces = np.concatenate([np.stack([i, i + 1, n + i], 1), np.stack([i + 1, n + i + 1, n + i], 1)])
    return np.vstack([right, left]), faces


def _clean_ring(poly: np.ndarray) -> np.ndarray:
    p = np.asarray(poly, float).reshape(-1, 2)
    if len(p) > 1 and np.allclose(p[0], p[-1]):
        p = p[:-1]
    keep = np.ones(len(p), bool)
    keep[1:] = np.linalg.norm(np.diff(p, axis=0), axis=1) > 1e-6
    return p[keep]


def signed_area(p: np.ndarray) -> float:
    x, y = p[:, 0], p[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def ear_clip(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Triangulate a simple polygon (either orientation, concave allowed): (V, 2) vertices, (V-2, 3) ccw faces.

    O(n^2) ear clipping; on a degenerate or self-intersecting remainder it falls back to a fan so it
    always terminates with n-2 triangles.
    """
    p = _clean_ring(poly)
    n = len(p)
    if n < 3:
        return p, np.zeros((0, 3), int)
    idx = list(range(n)) if signed_area(p) >= 0 else list(range(n - 1, -1, -1))
    faces = []

    def cross(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    def inside(q, a, b, c):
        return cross(a, b, q) >= 0 and cross(b, c, q) >= 0 and cross(c, a, q) >= 0

    guard = 0
    i = 0
    while len(idx) > 3 and guard < 2 * len(idx) + 2:
        m = len(idx)
        ia, ib, ic = idx[(i - 1) % m], idx[i % m], idx[(i + 1) % m]
        a, b, c = p[ia], p[ib], p[ic]
        ear = cross(a, b, c) > 1e-12
        if ear:
            for j in idx:
                if j in (ia, ib, ic):
                    continue
                if inside(p[j], a, b, c):
                    ear = False
                    break
        if ear:
            faces.append((ia, ib, ic))
            idx.pop(i % m)
            guard = 0
            i = max(i - 1, 0)
        else:
            i += 1
            guard += 1
    if len(idx) > 3:  # no ear found (degenerate remainder): fan it
        faces += [(idx[0], idx[k], idx[k + 1]) for k in range(1, len(idx) - 1)]
    elif len(idx) == 3:
        faces.append(tuple(idx))
    return p, np.array(faces, int).reshape(-1, 3)


def road_triangles(m: MapData) -> list[tuple[np.ndarray, np.ndarray, tuple]]:
    """[(vertices (V, 2), faces (F, 3), rgba)] for every lane (connectors included) and junction."""
    parts = []
    for i, c in enumerate(m.lane_centers):
        v, f = lane_strip(c.points, float(m.lane_width_m[i]))
        parts.append((v, f, ROAD_RGBA))
    for poly in m.junction_polygons:
        v, f = ear_clip(poly)
        if len(f):
            parts.append((v, f, JUNCTION_RGBA))
    return parts


def _glb(meshes: list[tuple[str, np.ndarray, np.ndarray, tuple]]) -> bytes:
    """Binary glTF 2.0 of triangle meshes [(name, vertices (V, 3) float, faces (F, 3) int, rgba 0-255)], one
    node and one PBR material (double-sided, matte) each. Written here rather than with trimesh: importing
    trimesh (it pulls in scipy.spatial) costs ~0.6 s per process; the junction's 7 kB road, triangulation
    included, takes ~5 ms here."""
    blob, views, accessors, gmeshes, materials, nodes = bytearray(), [], [], [], [], []

    def view(data: bytes, target: int) -> int:
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data), "target": target})
        blob.extend(data)
        blob.extend(b"\0" * (-len(blob) % 4))
        return len(views) - 1

    for k, (name, verts, faces, rgba) in enumerate(meshes):
        v = np.ascontiguousarray(verts, dtype="<f4")
        f = np.ascontiguousarray(faces, dtype="<u4")
        accessors.append({"bufferView": view(v.tobytes(), 34962), "componentType": 5126, "count": len(v), "type": "VEC3",
                          "min": [float(x) for x in v.min(0)], "max": [float(x) for x in v.max(0)]})
        accessors.append({"bufferView": view(f.tobytes(), 34963), "componentType": 5125, "count": f.size, "type": "SCALAR"})
        materials.append({"pbrMetallicRoughness": {"baseColorFactor": [c / 255.0 for c in rgba], "metallicFactor": 0.0,
                                                   "roughnessFactor": 1.0}, "doubleSided": True})
        gmeshes.append({"name": name, "primitives": [{"attributes": {"POSITION": 2 * k}, "indices": 2 * k + 1,
                                                      "material": k, "mode": 4}]})
        nodes.append({"name": name, "mesh": k})
    doc = {"asset": {"version": "2.0", "generator": "cosim"}, "scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}],
           "nodes": nodes, "meshes": gmeshes, "materials": materials, "accessors": accessors, "bufferViews": views,
           "buffers": [{"byteLength": len(blob)}]}
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * (-len(js) % 4)
    chunks = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(blob), 0x004E4942) + bytes(blob)
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks


def road_meshes(m: MapData, z_m: float = 0.0) -> list[tuple[str, np.ndarray, np.ndarray, tuple]]:
    """The road surface in glTF (y-up) coordinates, one mesh per surface colour:
    [(name, vertices (V, 3), faces (F, 3), rgba)]."""
    groups: dict[tuple, list] = {}
    for v, f, rgba in road_triangles(m):
        groups.setdefault(rgba, []).append((v, f))
    out = []
    for k, (rgba, parts) in enumerate(groups.items()):
        offs = np.cumsum([0] + [len(v) for v, _ in parts[:-1]])
        v2 = np.vstack([v for v, _ in parts])
        faces = np.vstack([f + o for (_, f), o in zip(parts, offs)])
        verts = np.column_stack([v2[:, 0], np.full(len(v2), z_m), -v2[:, 1]])  # world (x, y, z) -> glTF (x, z, -y)
        out.append((f"road_{k}", verts, faces, rgba))
    return out


def road_glb(m: MapData) -> bytes:
    """The road surface as binary glTF bytes."""
    return _glb(road_meshes(m))
