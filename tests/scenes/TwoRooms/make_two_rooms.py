#!/usr/bin/env python3
"""Writes the two-room test scenes (CC0, made for SLC's visibility tests): two rooms of 4 x 3 x 4 m side by
side along x, sharing the wall x = 0, a spot light in the left room pointing at its floor, the camera in the
right room looking at the shared wall.
  TwoRoomsClosed.gltf   the shared wall is whole: no light reaches the right room (its truth is black)
  TwoRoomsDoorway.gltf  the shared wall has a doorway 1 m wide and 2 m high at z = 0
Every surface is a white diffuse quad, two-sided, so each side of the shared wall is a surface of its room.
Run from this folder: python3 make_two_rooms.py"""
import base64, json, struct

def quad(corner, u, v):
    c = corner
    return [c, [c[i] + u[i] for i in range(3)], [c[i] + u[i] + v[i] for i in range(3)], [c[i] + v[i] for i in range(3)]]

def box_room(x0, x1):
    # floor, ceiling, back (z = -2), front (z = 2), outer side wall
    w = x1 - x0
    quads = [quad([x0, 0, 2], [w, 0, 0], [0, 0, -4]), quad([x0, 3, -2], [w, 0, 0], [0, 0, 4]),
             quad([x0, 0, -2], [w, 0, 0], [0, 3, 0]), quad([x1, 0, 2], [-w, 0, 0], [0, 3, 0])]
    outer = x0 if x0 < 0 else x1
    quads.append(quad([outer, 0, -2], [0, 0, 4], [0, 3, 0]))
    return quads

def shared_wall(doorway):
    if not doorway:
        return [quad([0, 0, -2], [0, 0, 4], [0, 3, 0])]
    return [quad([0, 0, -2], [0, 0, 1.5], [0, 3, 0]),      # z in [-2, -0.5]
            quad([0, 0, 0.5], [0, 0, 1.5], [0, 3, 0]),      # z in [0.5, 2]
            quad([0, 2, -0.5], [0, 0, 1.0], [0, 1, 0])]     # the lintel over the doorway

def write(name, doorway):
    quads = box_room(-4, 0) + box_room(0, 4) + shared_wall(doorway)
    positions, normals, indices = [], [], []
    for q in quads:
        a, b, d = q[0], q[1], q[3]
        e1 = [b[i] - a[i] for i in range(3)]
        e2 = [d[i] - a[i] for i in range(3)]
        n = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
        length = sum(x * x for x in n) ** 0.5
        n = [x / length for x in n]
        base = len(positions)
        positions += q
        normals += [n] * 4
        indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    pos = b"".join(struct.pack("<3f", *p) for p in positions)
    nrm = b"".join(struct.pack("<3f", *p) for p in normals)
    idx = b"".join(struct.pack("<I", i) for i in indices)
    data = pos + nrm + idx
    lo = [min(p[i] for p in positions) for i in range(3)]
    hi = [max(p[i] for p in positions) for i in range(3)]
    gltf = {
        "asset": {"version": "2.0", "generator": "SLC tests/scenes/TwoRooms/make_two_rooms.py"},
        "extensionsUsed": ["KHR_lights_punctual"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "spot", "color": [1.0, 0.95, 0.85], "intensity": 40.0,
             "spot": {"innerConeAngle": 0.5, "outerConeAngle": 0.75}}]}},
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(nrm), "target": 34962},
                        {"buffer": 0, "byteOffset": len(pos) + len(nrm), "byteLength": len(idx), "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3", "min": lo, "max": hi},
                      {"bufferView": 1, "componentType": 5126, "count": len(normals), "type": "VEC3"},
                      {"bufferView": 2, "componentType": 5125, "count": len(indices), "type": "SCALAR"}],
        "materials": [{"name": "white", "doubleSided": True,
                       "pbrMetallicRoughness": {"baseColorFactor": [0.75, 0.75, 0.75, 1.0], "metallicFactor": 0.0,
                                                "roughnessFactor": 1.0}}],
        "meshes": [{"name": "rooms", "primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "material": 0}]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 1.1, "znear": 0.05, "zfar": 50.0, "aspectRatio": 1.7778}}],
        # The light at (-2, 2.8, 0) looking straight down (a node's -z), the camera at (3.6, 1.5, 0) looking
        # along -x at the shared wall.
        "nodes": [{"name": "rooms", "mesh": 0},
                  {"name": "light", "translation": [-2.0, 2.8, 0.0], "rotation": [-0.70710678, 0.0, 0.0, 0.70710678],
                   "extensions": {"KHR_lights_punctual": {"light": 0}}},
                  {"name": "camera", "translation": [3.6, 1.5, 0.0], "rotation": [0.0, 0.70710678, 0.0, 0.70710678],
                   "camera": 0}],
        "scenes": [{"nodes": [0, 1, 2]}],
        "scene": 0,
    }
    with open(name, "w") as f:
        json.dump(gltf, f, indent=1)
        f.write("\n")

write("TwoRoomsClosed.gltf", False)
write("TwoRoomsDoorway.gltf", True)
