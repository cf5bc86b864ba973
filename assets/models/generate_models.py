#!/usr/bin/env python3
"""Generates assets/models/sphere.gltf and shaderball.gltf (+ .bin) with the standard library only.

    python3 assets/models/generate_models.py            # writes next to this script

Both are our own geometry, released CC0. Conventions (glTF 2.0): right-handed, +Y up, metres,
counter-clockwise front faces, UV origin at the top left (v grows downwards), tangent.w chosen so
that cross(normal, tangent.xyz) * w points along -dP/dv ("up" the texture).

sphere:     UV sphere, radius 1 at the origin, 128 x 64 segments; normals = positions, tangents
            = d/dphi (along increasing u), analytic.
shaderball: a sphere shell with a quarter cut out of its upper front (showing an inner core
            sphere through the cut), standing on a lathed pedestal. Three nodes; the shell and the
            core carry a translation and the shell a rotation, so loaders must apply node
            transforms.
"""

import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


class Part:
    """One triangle primitive: per-vertex position, normal, uv, tangent (vec4), uint indices."""

    def __init__(self):
        self.p, self.n, self.uv, self.t, self.idx = [], [], [], [], []

    def grid(self, nu, nv, surface):
        """surface(a, b) -> (position, normal, tangent_xyz, uv) for a, b in [0, 1].

        Triangles are wound counter-clockwise as seen from the side the normal points to, and
        zero-area triangles (poles, axis points) are dropped.
        """
        base = len(self.p)
        for j in range(nv + 1):
            for i in range(nu + 1):
                a, b = i / nu, j / nv
                pos, nor, tan, uv = surface(a, b)
                # dP/dv by a central difference (v = uv[1]), for the bitangent sign.
                eps = 1e-4
                lo = surface(a, max(b - eps, 0.0))
                hi = surface(a, min(b + eps, 1.0))
                dv = hi[3][1] - lo[3][1]
                dpdv = [(h - l) / dv if dv != 0 else 0.0 for h, l in zip(hi[0], lo[0])]
                w = -1.0 if dot(cross(nor, tan), dpdv) > 0 else 1.0
                self.p.append(pos)
                self.n.append(normalize(nor))
                self.uv.append(uv)
                self.t.append(normalize(tan) + [w])
        stride = nu + 1
        for j in range(nv):
            for i in range(nu):
                v00 = base + j * stride + i
                v10, v01, v11 = v00 + 1, v00 + stride, v00 + stride + 1
                for tri in ((v00, v01, v11), (v00, v11, v10)):
                    self.add_triangle(tri)

    def add_triangle(self, tri):
        a, b, c = (self.p[k] for k in tri)
        face = cross(sub(b, a), sub(c, a))
        if length(face) < 1e-12:
            return
        normal = [sum(self.n[k][d] for k in tri) for d in range(3)]
        if dot(face, normal) < 0:
            tri = (tri[0], tri[2], tri[1])
        self.idx.extend(tri)


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def length(a):
    return math.sqrt(dot(a, a))


def normalize(a):
    n = length(a)
    return [x / n for x in a] if n > 0 else [0.0, 1.0, 0.0]


def sphere_point(radius, theta, phi):
    """theta from +Y (0) to -Y (pi); phi = 0 on +Z, pi/2 on +X."""
    s = math.sin(theta)
    return [radius * s * math.sin(phi), radius * math.cos(theta), radius * s * math.cos(phi)]


def sphere_patch(part, radius, theta0, theta1, phi0, phi1, nu, nv, inward=False):
    """A (theta, phi) patch of a sphere; u = phi / 2pi, v = theta / pi over the whole sphere."""

    def surface(a, b):
        phi = phi0 + (phi1 - phi0) * a
        theta = theta0 + (theta1 - theta0) * b
        pos = sphere_point(radius, theta, phi)
        nor = sphere_point(1.0, theta, phi)
        if inward:
            nor = [-x for x in nor]
        tan = [math.cos(phi), 0.0, -math.sin(phi)]
        return pos, nor, tan, [phi / (2 * math.pi), theta / math.pi]

    part.grid(nu, nv, surface)


def plane_patch(part, corner, edge_u, edge_v, normal, nu, nv):
    """A flat parallelogram corner + a*edge_u + b*edge_v with a constant normal."""

    def surface(a, b):
        pos = [c + a * eu + b * ev for c, eu, ev in zip(corner, edge_u, edge_v)]
        return pos, list(normal), list(edge_u), [a, b]

    part.grid(nu, nv, surface)


def wedge_face(part, r_in, r_out, phi, normal_sign, nv):
    """The flat cut face in the half-plane at azimuth phi, between radii r_in..r_out, upper half."""
    d = [math.sin(phi), 0.0, math.cos(phi)]
    normal = [normal_sign * math.cos(phi), 0.0, -normal_sign * math.sin(phi)]

    def surface(a, b):
        r = r_in + (r_out - r_in) * a
        theta = 0.5 * math.pi * b
        radial = [math.sin(theta) * d[0], math.cos(theta), math.sin(theta) * d[2]]
        return [r * x for x in radial], normal, radial, [a, b]

    part.grid(4, nv, surface)


def equator_face(part, r_in, r_out, phi0, phi1, nu):
    """The flat cut face on the equator plane (normal +Y) between azimuths phi0..phi1."""

    def surface(a, b):
        phi = phi0 + (phi1 - phi0) * a
        r = r_in + (r_out - r_in) * b
        d = [math.sin(phi), 0.0, math.cos(phi)]
        return [r * x for x in d], [0.0, 1.0, 0.0], [math.cos(phi), 0.0, -math.sin(phi)], [a, b]

    part.grid(nu, 4, surface)


def lathe(part, profile, nu):
    """Revolve a polyline of (radius, y) points about +Y. Each segment gets its own ring strip,
    so corners stay sharp; the profile normal is the segment's outward 2D normal."""
    total = sum(math.dist(profile[k], profile[k + 1]) for k in range(len(profile) - 1))
    travelled = 0.0
    for k in range(len(profile) - 1):
        (r0, y0), (r1, y1) = profile[k], profile[k + 1]
        seg = math.dist(profile[k], profile[k + 1])
        # Outward normal of a profile traversed top-to-bottom on the right side: (dy, -dr).
        nr, ny = (y0 - y1) / seg, (r1 - r0) / seg
        v0, v1 = travelled / total, (travelled + seg) / total

        def surface(a, b, r0=r0, y0=y0, r1=r1, y1=y1, nr=nr, ny=ny, v0=v0, v1=v1):
            phi = 2 * math.pi * a
            r, y = r0 + (r1 - r0) * b, y0 + (y1 - y0) * b
            s, c = math.sin(phi), math.cos(phi)
            return [r * s, y, r * c], [nr * s, ny, nr * c], [c, 0.0, -s], [a, v0 + (v1 - v0) * b]

        part.grid(nu, 1, surface)
        travelled += seg


def write_gltf(name, nodes):
    """nodes: list of (node name, Part, extra node fields). Writes name.gltf + name.bin."""
    blob = bytearray()
    views, accessors, meshes, gltf_nodes = [], [], [], []

    def add_view(data, target):
        while len(blob) % 4:
            blob.append(0)
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data),
                      "target": target})
        blob.extend(data)
        return len(views) - 1

    def add_floats(rows, kind, with_bounds=False):
        width = len(rows[0])
        data = struct.pack("<%df" % (width * len(rows)), *[x for row in rows for x in row])
        acc = {"bufferView": add_view(data, 34962), "componentType": 5126, "count": len(rows),
               "type": kind}
        if with_bounds:
            # Bounds of the float32 values actually stored (glTF requires POSITION min/max).
            stored = struct.unpack("<%df" % (width * len(rows)), data)
            acc["min"] = [min(stored[d::width]) for d in range(width)]
            acc["max"] = [max(stored[d::width]) for d in range(width)]
        accessors.append(acc)
        return len(accessors) - 1

    for node_name, part, extra in nodes:
        wide = len(part.p) > 65535
        fmt, ctype = ("<%dI", 5125) if wide else ("<%dH", 5123)
        index_view = add_view(struct.pack(fmt % len(part.idx), *part.idx), 34963)
        accessors.append({"bufferView": index_view, "componentType": ctype,
                          "count": len(part.idx), "type": "SCALAR"})
        indices = len(accessors) - 1
        attributes = {
            "POSITION": add_floats(part.p, "VEC3", with_bounds=True),
            "NORMAL": add_floats(part.n, "VEC3"),
            "TEXCOORD_0": add_floats(part.uv, "VEC2"),
            "TANGENT": add_floats(part.t, "VEC4"),
        }
        meshes.append({"name": node_name,
                       "primitives": [{"attributes": attributes, "indices": indices, "mode": 4}]})
        node = {"name": node_name, "mesh": len(meshes) - 1}
        node.update(extra)
        gltf_nodes.append(node)

    doc = {
        "asset": {"version": "2.0", "generator": "pbrview assets/models/generate_models.py",
                  "copyright": "CC0 1.0 (public domain)"},
        "scene": 0,
        "scenes": [{"nodes": list(range(len(gltf_nodes)))}],
        "nodes": gltf_nodes,
        "meshes": meshes,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"uri": name + ".bin", "byteLength": len(blob)}],
    }
    with open(os.path.join(HERE, name + ".bin"), "wb") as f:
        f.write(blob)
    with open(os.path.join(HERE, name + ".gltf"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")


def make_sphere():
    part = Part()
    sphere_patch(part, 1.0, 0.0, math.pi, 0.0, 2 * math.pi, 128, 64)
    write_gltf("sphere", [("sphere", part, {})])


def make_shaderball():
    r_out, r_in, r_core = 0.8, 0.68, 0.6
    cut0, cut1 = 0.0, 0.5 * math.pi  # the removed quarter of the upper half, +Z to +X
    shell = Part()
    # Outer surface: the whole lower half, the upper half outside the cut.
    sphere_patch(shell, r_out, 0.5 * math.pi, math.pi, 0.0, 2 * math.pi, 128, 32)
    sphere_patch(shell, r_out, 0.0, 0.5 * math.pi, cut1, cut0 + 2 * math.pi, 96, 32)
    # Inner surface of the shell (normals inward, towards the cavity), same extent.
    sphere_patch(shell, r_in, 0.5 * math.pi, math.pi, 0.0, 2 * math.pi, 96, 24, inward=True)
    sphere_patch(shell, r_in, 0.0, 0.5 * math.pi, cut1, cut0 + 2 * math.pi, 72, 24, inward=True)
    # The three flat faces of the cut: the solid lies at phi < cut0 and phi > cut1, below y = 0.
    wedge_face(shell, r_in, r_out, cut0, +1.0, 32)
    wedge_face(shell, r_in, r_out, cut1, -1.0, 32)
    equator_face(shell, r_in, r_out, cut0, cut1, 32)

    core = Part()
    sphere_patch(core, r_core, 0.0, math.pi, 0.0, 2 * math.pi, 96, 48)

    pedestal = Part()
    # (radius, y) from the top of the neck (inside the shell) down to the base's centre.
    lathe(pedestal, [(0.0, -0.5), (0.22, -0.5), (0.22, -0.8), (0.55, -0.86), (0.62, -0.9),
                     (0.62, -1.0), (0.0, -1.0)], 96)

    center = [0.0, 0.15, 0.0]
    # The cut faces the default camera (on +Z) a little from the right: rotate -20 deg about Y.
    half = math.radians(-20.0) / 2
    rotation = [0.0, math.sin(half), 0.0, math.cos(half)]
    write_gltf("shaderball", [
        ("shell", shell, {"translation": center, "rotation": rotation}),
        ("core", core, {"translation": center}),
        ("pedestal", pedestal, {}),
    ])


if __name__ == "__main__":
    make_sphere()
    make_shaderball()
