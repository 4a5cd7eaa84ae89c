#!/usr/bin/env python3
"""Generates Nacre's own glTF 2.0 scenes into assets/ (see assets/README.md for what each shows).

    python3 scripts/make-assets.py           # (re)write every file under assets/
    python3 scripts/make-assets.py --check   # exit 1 if a file on disk differs from what would be written

Standard library only. Deterministic: the same bytes on every run (floats rounded for the JSON, keys in
a fixed order, zlib at a fixed level), so the generated files are committed and --check can tell when
someone edited one by hand or changed this script without regenerating.

Units follow KHR_lights_punctual: directional lights in lux, point and spot lights in candela, lengths
in metres. Nacre's exposure 0 maps scene radiance 1.0 to display 1.0 before tone mapping, so a Lambert
surface of albedo a under E lux has radiance E * a / pi: the default scene keeps that within about
0.2 to 0.8.
"""

import base64
import json
import math
import struct
import sys
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ASSETS = ROOT / "assets"

FLOAT = 5126
UNSIGNED_SHORT = 5123
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963

# ---- small vector helpers ---------------------------------------------------------------------


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def scale(a, s):
    return [a[i] * s for i in range(3)]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalize(a):
    length = math.sqrt(dot(a, a))
    return [c / length for c in a]


def tidy(value):
    """Rounds floats for the JSON so files stay readable and identical across runs."""
    if isinstance(value, float):
        rounded = round(value, 7)
        return 0.0 if rounded == 0 else rounded  # no "-0.0"
    if isinstance(value, list):
        return [tidy(v) for v in value]
    if isinstance(value, dict):
        return {k: tidy(v) for k, v in value.items()}
    return value


def quaternion_from_basis(x, y, z):
    """Unit quaternion [x, y, z, w] of the rotation whose matrix has columns x, y, z."""
    m00, m01, m02 = x[0], y[0], z[0]
    m10, m11, m12 = x[1], y[1], z[1]
    m20, m21, m22 = x[2], y[2], z[2]
    trace = m00 + m11 + m22
    if trace > 0:
        s = math.sqrt(trace + 1.0) * 2
        q = [(m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s]
    elif m00 > m11 and m00 > m22:
        s = math.sqrt(1.0 + m00 - m11 - m22) * 2
        q = [0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s]
    elif m11 > m22:
        s = math.sqrt(1.0 + m11 - m00 - m22) * 2
        q = [(m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s]
    else:
        s = math.sqrt(1.0 + m22 - m00 - m11) * 2
        q = [(m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s]
    if q[3] < 0:
        q = [-c for c in q]  # one canonical sign, for stable output
    return q


def rotation_looking_along(direction, up=(0.0, 1.0, 0.0)):
    """Rotation taking local -Z (where glTF cameras and lights point) onto `direction`."""
    forward = normalize(list(direction))
    if abs(dot(forward, list(up))) > 0.999:
        up = (0.0, 0.0, -1.0)  # looking straight up or down: any horizontal up will do
    right = normalize(cross(forward, list(up)))
    true_up = cross(right, forward)
    return quaternion_from_basis(right, true_up, scale(forward, -1.0))


# ---- geometry -----------------------------------------------------------------------------------


class Mesh:
    """Triangle lists with optional attributes; None means the attribute is absent from the file."""

    def __init__(self, positions, indices, normals=None, uvs=None, tangents=None):
        self.positions = positions
        self.indices = indices
        self.normals = normals
        self.uvs = uvs
        self.tangents = tangents


def uv_sphere(radius, segments, rings, with_tangents=False):
    """Sphere around the origin; u runs with longitude, v from the north pole (v = 0) down.
    Longitude 0 faces +Z. Pole rows emit only their non-degenerate triangle, so the mesh has no
    zero-area triangles (those belong in assets/stiff/ on purpose, not here by accident)."""
    positions, normals, uvs, tangents, indices = [], [], [], [], []
    for ring in range(rings + 1):
        theta = math.pi * ring / rings
        for segment in range(segments + 1):
            phi = 2.0 * math.pi * segment / segments
            normal = [math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)]
            positions.append(scale(normal, radius))
            normals.append(normal)
            uvs.append([segment / segments, ring / rings])
            # d(position)/d(phi) without the sin(theta) factor: defined at the poles too. w = 1 makes
            # cross(N, T) point to decreasing v, glTF's bitangent convention.
            tangents.append([math.cos(phi), 0.0, -math.sin(phi), 1.0])
    stride = segments + 1
    for ring in range(rings):
        for segment in range(segments):
            top_left = ring * stride + segment
            bottom_left = top_left + stride
            bottom_right = bottom_left + 1
            top_right = top_left + 1
            if ring != 0:
                indices += [top_left, bottom_left, top_right]
            if ring != rings - 1:
                indices += [top_right, bottom_left, bottom_right]
    return Mesh(positions, indices, normals, uvs, tangents if with_tangents else None)


def plane_y(half_size, uv_repeat=1.0):
    """Square in the XZ plane facing +Y."""
    s = half_size
    positions = [[-s, 0.0, -s], [-s, 0.0, s], [s, 0.0, s], [s, 0.0, -s]]
    uvs = [[0.0, 0.0], [0.0, uv_repeat], [uv_repeat, uv_repeat], [uv_repeat, 0.0]]
    return Mesh(positions, [0, 1, 2, 0, 2, 3], [[0.0, 1.0, 0.0]] * 4, uvs, [[1.0, 0.0, 0.0, 1.0]] * 4)


def cube(half_size):
    positions, normals, uvs, indices = [], [], [], []
    for axis in range(3):
        for sign in (1.0, -1.0):
            normal = [0.0, 0.0, 0.0]
            normal[axis] = sign
            u_axis = [0.0, 0.0, 0.0]
            u_axis[(axis + 1) % 3] = 1.0
            v_axis = cross(normal, u_axis)
            base = len(positions)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                corner = add(scale(normal, half_size), add(scale(u_axis, du * half_size), scale(v_axis, dv * half_size)))
                positions.append(corner)
                normals.append(list(normal))
                uvs.append([(du + 1) / 2, (1 - dv) / 2])
            # Corners go counter-clockwise seen from outside exactly when cross(u, v) == normal.
            if dot(cross(u_axis, v_axis), normal) > 0:
                indices += [base, base + 1, base + 2, base, base + 2, base + 3]
            else:
                indices += [base, base + 2, base + 1, base, base + 3, base + 2]
    return Mesh(positions, indices, normals, uvs)


# ---- PNG (stdlib only) --------------------------------------------------------------------------


def png_bytes(width, height, rows):
    """8-bit RGB PNG from rows of [r, g, b, r, g, b, ...] byte values, top row first."""

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + bytes(row) for row in rows)  # filter type 0 on every row
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def bumpy_normal_map():
    """4x4 tangent-space normal map tilting alternately along +-X and +-Y, so that shading depends
    on the tangent frame (a flat map would hide a broken one)."""
    rows = []
    for y in range(4):
        row = []
        for x in range(4):
            tilt = 0.45
            n = [tilt if x % 2 == 0 else -tilt, tilt if y % 2 == 0 else -tilt, 1.0]
            n = normalize(n)
            row += [round((c * 0.5 + 0.5) * 255) for c in n]
        rows.append(row)
    return png_bytes(4, 4, rows)


# ---- glTF builder -------------------------------------------------------------------------------


class Gltf:
    def __init__(self, generator_note):
        self.doc = {
            "asset": {"version": "2.0", "generator": "Nacre scripts/make-assets.py", "extras": {"note": generator_note}},
            "scene": 0,
            "scenes": [],
            "nodes": [],
            "meshes": [],
            "materials": [],
            "accessors": [],
            "bufferViews": [],
            "buffers": [],
        }
        self.binary = bytearray()
        self.extensions = []
        self.lights = []

    # -- buffers
    def _view(self, data, target):
        while len(self.binary) % 4:
            self.binary.append(0)
        view = {"buffer": 0, "byteOffset": len(self.binary), "byteLength": len(data)}
        if target is not None:
            view["target"] = target
        self.binary += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def _float_accessor(self, rows, kind, with_bounds=False):
        width = len(rows[0])
        data = b"".join(struct.pack("<%df" % width, *row) for row in rows)
        accessor = {"bufferView": self._view(data, ARRAY_BUFFER), "componentType": FLOAT, "count": len(rows), "type": kind}
        if with_bounds:
            # min/max as the float32 values stored, as the spec requires for POSITION.
            stored = [struct.unpack("<%df" % width, struct.pack("<%df" % width, *row)) for row in rows]
            accessor["min"] = [min(r[i] for r in stored) for i in range(width)]
            accessor["max"] = [max(r[i] for r in stored) for i in range(width)]
        self.doc["accessors"].append(accessor)
        return len(self.doc["accessors"]) - 1

    def _index_accessor(self, indices):
        assert max(indices) < 65536
        data = struct.pack("<%dH" % len(indices), *indices)
        accessor = {"bufferView": self._view(data, ELEMENT_ARRAY_BUFFER), "componentType": UNSIGNED_SHORT,
                    "count": len(indices), "type": "SCALAR"}
        self.doc["accessors"].append(accessor)
        return len(self.doc["accessors"]) - 1

    def geometry(self, mesh, indexed=True):
        """Adds the mesh's accessors once; returns a primitive template (attributes + indices)."""
        attributes = {"POSITION": self._float_accessor(mesh.positions, "VEC3", with_bounds=True)}
        if mesh.normals is not None:
            attributes["NORMAL"] = self._float_accessor(mesh.normals, "VEC3")
        if mesh.uvs is not None:
            attributes["TEXCOORD_0"] = self._float_accessor(mesh.uvs, "VEC2")
        if mesh.tangents is not None:
            attributes["TANGENT"] = self._float_accessor(mesh.tangents, "VEC4")
        primitive = {"attributes": attributes}
        if indexed:
            primitive["indices"] = self._index_accessor(mesh.indices)
        return primitive

    # -- materials, meshes, nodes
    def material(self, name, base_color, metallic, roughness, emissive=None, emissive_strength=None,
                 normal_texture=None, double_sided=False):
        pbr = {"baseColorFactor": list(base_color) + ([1.0] if len(base_color) == 3 else []),
               "metallicFactor": float(metallic), "roughnessFactor": float(roughness)}
        material = {"name": name, "pbrMetallicRoughness": pbr}
        if emissive is not None:
            material["emissiveFactor"] = list(emissive)
        if emissive_strength is not None:
            material["extensions"] = {"KHR_materials_emissive_strength": {"emissiveStrength": emissive_strength}}
            self._use("KHR_materials_emissive_strength")
        if normal_texture is not None:
            material["normalTexture"] = {"index": normal_texture}
        if double_sided:
            material["doubleSided"] = True
        self.doc["materials"].append(material)
        return len(self.doc["materials"]) - 1

    def texture_from_png(self, uri):
        self.doc.setdefault("images", []).append({"uri": uri})
        self.doc.setdefault("samplers", []).append({"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497})
        self.doc.setdefault("textures", []).append({"source": len(self.doc["images"]) - 1,
                                                    "sampler": len(self.doc["samplers"]) - 1})
        return len(self.doc["textures"]) - 1

    def mesh(self, name, primitives):
        self.doc["meshes"].append({"name": name, "primitives": primitives})
        return len(self.doc["meshes"]) - 1

    def node(self, name, **fields):
        node = {"name": name}
        node.update(fields)
        self.doc["nodes"].append(node)
        return len(self.doc["nodes"]) - 1

    def mesh_node(self, name, template, material, translation=(0.0, 0.0, 0.0), mesh_name=None):
        primitive = dict(template)
        primitive["material"] = material
        mesh = self.mesh(mesh_name or name, [primitive])
        fields = {"mesh": mesh}
        if any(translation):
            fields["translation"] = list(translation)
        return self.node(name, **fields)

    # -- cameras
    def perspective_camera(self, name, eye, target, yfov_degrees, aspect=4.0 / 3.0, znear=0.05, zfar=100.0):
        self.doc.setdefault("cameras", []).append({"name": name, "type": "perspective", "perspective": {
            "aspectRatio": aspect, "yfov": math.radians(yfov_degrees), "znear": znear, "zfar": zfar}})
        return self.node(name, camera=len(self.doc["cameras"]) - 1, translation=list(eye),
                         rotation=rotation_looking_along(sub(list(target), list(eye))))

    def orthographic_camera(self, name, eye, direction, xmag, ymag, znear, zfar):
        self.doc.setdefault("cameras", []).append({"name": name, "type": "orthographic", "orthographic": {
            "xmag": xmag, "ymag": ymag, "znear": znear, "zfar": zfar}})
        fields = {"camera": len(self.doc["cameras"]) - 1, "translation": list(eye)}
        rotation = rotation_looking_along(direction)
        if rotation != [0.0, 0.0, 0.0, 1.0]:
            fields["rotation"] = rotation
        return self.node(name, **fields)

    # -- KHR_lights_punctual
    def _light(self, light):
        self._use("KHR_lights_punctual")
        self.lights.append(light)
        return len(self.lights) - 1

    def sun(self, name, direction, lux, color=(1.0, 1.0, 1.0)):
        light = self._light({"name": name, "type": "directional", "color": list(color), "intensity": lux})
        return self.node(name, rotation=rotation_looking_along(direction),
                         extensions={"KHR_lights_punctual": {"light": light}})

    def point_light(self, name, position, candela, color=(1.0, 1.0, 1.0)):
        light = self._light({"name": name, "type": "point", "color": list(color), "intensity": candela})
        return self.node(name, translation=list(position), extensions={"KHR_lights_punctual": {"light": light}})

    def spot_light(self, name, position, target, candela, inner_cone, outer_cone, color=(1.0, 1.0, 1.0)):
        light = self._light({"name": name, "type": "spot", "color": list(color), "intensity": candela,
                             "spot": {"innerConeAngle": inner_cone, "outerConeAngle": outer_cone}})
        return self.node(name, translation=list(position), rotation=rotation_looking_along(sub(list(target), list(position))),
                         extensions={"KHR_lights_punctual": {"light": light}})

    def _use(self, extension):
        if extension not in self.extensions:
            self.extensions.append(extension)

    def scene(self, name, nodes, extras=None):
        scene = {"name": name, "nodes": list(nodes)}
        if extras is not None:
            scene["extras"] = extras
        self.doc["scenes"].append(scene)

    # -- output
    def files(self, gltf_name, bin_name=None):
        """{file name: bytes}: the .gltf, plus the .bin when bin_name is given (else a data: uri)."""
        doc = dict(self.doc)
        if self.lights:
            doc["extensions"] = {"KHR_lights_punctual": {"lights": self.lights}}
        if self.extensions:
            doc["extensionsUsed"] = sorted(self.extensions)
        binary = bytes(self.binary)
        out = {}
        if bin_name is None:
            uri = "data:application/octet-stream;base64," + base64.b64encode(binary).decode("ascii")
        else:
            uri = bin_name
            out[bin_name] = binary
        doc["buffers"] = [{"byteLength": len(binary), "uri": uri}]
        doc = {k: v for k, v in doc.items() if v != []}
        out[gltf_name] = (json.dumps(tidy(doc), indent=1) + "\n").encode("utf-8")
        return out


# ---- the default showcase ---------------------------------------------------------------------

def default_scene():
    g = Gltf("Nacre's default scene: roughness sweep, dielectric and metal, sun + point + spot, one emissive cube.")
    sphere = g.geometry(uv_sphere(0.4, 48, 24))
    nodes = []
    rows = [  # (row name, base color, metallic, z)
        ("dielectric-red", (0.80, 0.12, 0.10), 0.0, 1.0),
        ("dielectric-white", (0.80, 0.80, 0.80), 0.0, 0.0),
        ("metal-gold", (1.00, 0.766, 0.336), 1.0, -1.0),
    ]
    roughnesses = [0.0, 0.25, 0.5, 0.75, 1.0]
    for row_name, color, metallic, z in rows:
        for column, roughness in enumerate(roughnesses):
            name = "%s-r%03d" % (row_name, round(roughness * 100))
            material = g.material(name, color, metallic, roughness)
            nodes.append(g.mesh_node(name, sphere, material, translation=((column - 2.0) * 1.1, 0.0, z * 1.1)))
    ground = g.material("ground", (0.5, 0.5, 0.5), 0.0, 0.8)
    # Large enough that its far edge (the horizon) stays out of the picture.
    nodes.append(g.mesh_node("ground", g.geometry(plane_y(20.0)), ground, translation=(0.0, -0.4, 0.0)))
    # Emissive radiance 1.0 * 2.0: clearly glowing after tone mapping, without being the brightest
    # thing for the exposure (it lights nothing, punctual lights do).
    lamp = g.material("emissive-orange", (0.1, 0.1, 0.1), 0.0, 0.5, emissive=(1.0, 0.45, 0.1), emissive_strength=2.0)
    nodes.append(g.mesh_node("emissive-cube", g.geometry(cube(0.2)), lamp, translation=(-3.0, -0.2, -1.9)))
    nodes.append(g.perspective_camera("camera", eye=(0.0, 3.6, 7.2), target=(0.0, -0.45, -0.3), yfov_degrees=34.0))
    # Sun 2.5 lux from the upper left: a white sphere top gets about 2.5 * 0.8 / pi = 0.64.
    nodes.append(g.sun("sun", direction=(0.45, -0.8, -0.4), lux=2.5, color=(1.0, 0.96, 0.9)))
    # Warm point light front right, 2.3 m from the nearest sphere: 6 cd / 5.3 m^2 = 1.1 lux there.
    nodes.append(g.point_light("point", position=(2.5, 2.0, 2.0), candela=6.0, color=(1.0, 0.8, 0.6)))
    # Cool spot from the left onto the back row: 20 cd at 3.7 m = 1.5 lux inside the cone.
    nodes.append(g.spot_light("spot", position=(-2.5, 3.0, 0.5), target=(-1.5, -0.4, -1.0), candela=20.0,
                              inner_cone=0.3, outer_cone=0.5, color=(0.7, 0.8, 1.0)))
    g.scene("default", nodes, extras={"exposureEV": 0, "toneMapper": "Khronos PBR Neutral"})
    return {"default/" + k: v for k, v in g.files("default.gltf").items()}


# ---- analytic single-sphere scenes ------------------------------------------------------------

ANALYTIC_CAMERA = {"type": "orthographic", "position": [0.0, 0.0, 5.0], "direction": [0.0, 0.0, -1.0],
                   "xmag": 1.05, "ymag": 1.05, "znear": 0.1, "zfar": 10.0}

ANALYTIC_MATERIALS = [  # (file prefix, name, base color, metallic, roughness)
    ("metal-r03", "metal roughness 0.3", (0.95, 0.64, 0.54), 1.0, 0.3),
    ("dielectric-r07", "dielectric roughness 0.7", (0.8, 0.3, 0.2), 0.0, 0.7),
]

ANALYTIC_LIGHTS = {
    # Light arrives from the upper right front: every lit point the camera sees has N.L in (0, 1].
    "directional": {"type": "directional", "direction": normalize([-0.5, -0.5, -0.7071068]), "intensity": 3.0,
                    "unit": "lux", "color": [1.0, 1.0, 1.0]},
    # 3.5 m from the centre, 2.5 m from the nearest surface point: E = 30 / 2.5^2 = 4.8 lux there.
    "point": {"type": "point", "position": [1.5, 2.0, 2.4494897], "intensity": 30.0, "unit": "candela",
              "color": [1.0, 1.0, 1.0]},
    # Straight down the view axis from z = 4: the cone edge (outer 0.25 rad) crosses the sphere, so
    # the smooth falloff between inner and outer cone is visible and testable.
    "spot": {"type": "spot", "position": [0.0, 0.0, 4.0], "direction": [0.0, 0.0, -1.0], "intensity": 40.0,
             "unit": "candela", "color": [1.0, 1.0, 1.0], "innerConeAngle": 0.1, "outerConeAngle": 0.25},
}


def analytic_scene(prefix, material_name, color, metallic, roughness, light_kind, light):
    g = Gltf("Analytic test scene: compare pixels against a CPU BRDF evaluation (see scene extras).")
    sphere = g.geometry(uv_sphere(1.0, 96, 48))  # same accessors in every analytic file: shared .bin
    material = g.material(material_name, color, metallic, roughness)
    nodes = [g.mesh_node("unit-sphere", sphere, material)]
    c = ANALYTIC_CAMERA
    nodes.append(g.orthographic_camera("ortho-camera", c["position"], c["direction"], c["xmag"], c["ymag"],
                                       c["znear"], c["zfar"]))
    if light_kind == "directional":
        nodes.append(g.sun("light", light["direction"], light["intensity"], light["color"]))
    elif light_kind == "point":
        nodes.append(g.point_light("light", light["position"], light["intensity"], light["color"]))
    else:
        target = add(light["position"], light["direction"])
        nodes.append(g.spot_light("light", light["position"], target, light["intensity"], light["innerConeAngle"],
                                  light["outerConeAngle"], light["color"]))
    extras = {
        "purpose": "analytic: one sphere, one light, no environment; compare against a CPU BRDF",
        "sphere": {"center": [0.0, 0.0, 0.0], "radius": 1.0, "tessellation": "UV sphere, 96 segments x 48 rings"},
        "material": {"baseColorFactor": list(color) + [1.0], "metallicFactor": metallic, "roughnessFactor": roughness},
        "light": dict(light, falloff="inverse square, no range" if light_kind != "directional" else "none"),
        "camera": dict(c, note="render square (e.g. 256x256): xmag = ymag frames the sphere with 5% margin"),
        "background": "nothing behind the sphere: uncovered pixels show the clear colour",
    }
    g.scene(prefix + "-" + light_kind, nodes, extras=extras)
    return g.files(prefix + "-" + light_kind + ".gltf", bin_name="unit-sphere.bin")


def analytic_scenes():
    files = {}
    for prefix, name, color, metallic, roughness in ANALYTIC_MATERIALS:
        for kind, light in ANALYTIC_LIGHTS.items():
            for file_name, data in analytic_scene(prefix, name, color, metallic, roughness, kind, light).items():
                path = "analytic/" + file_name
                assert files.get(path, data) == data, "shared buffer differs between scenes"
                files[path] = data
    return files


# ---- stiff cases ------------------------------------------------------------------------------

def stiff_material_extremes():
    g = Gltf("Stiff: roughness 0 and 1 with metallic 0 and 1 (roughness 0 makes GGX's D a delta).")
    sphere = g.geometry(uv_sphere(0.45, 48, 24))
    nodes = []
    for i, (roughness, metallic) in enumerate([(0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (1.0, 1.0)]):
        name = "r%d-m%d" % (roughness, metallic)
        material = g.material(name, (0.9, 0.9, 0.9), metallic, roughness)
        nodes.append(g.mesh_node(name, sphere, material, translation=(i - 1.5, 0.0, 0.0)))
    nodes.append(g.perspective_camera("camera", eye=(0.0, 0.5, 5.5), target=(0.0, 0.0, 0.0), yfov_degrees=35.0))
    nodes.append(g.sun("sun", direction=(-0.3, -0.5, -0.8), lux=3.0))
    # Right in front: its mirror reflection lands on the roughness-0 spheres where the camera sees it.
    nodes.append(g.point_light("point", position=(0.0, 0.8, 2.0), candela=10.0))
    g.scene("material-extremes", nodes)
    return g.files("material-extremes.gltf")


def stiff_grazing_plane():
    g = Gltf("Stiff: camera almost in the plane of a large floor (N.V -> 0 over most of the image).")
    floor = g.material("floor", (0.6, 0.6, 0.6), 0.0, 0.5)
    nodes = [g.mesh_node("floor", g.geometry(plane_y(200.0, uv_repeat=200.0)), floor)]
    # 1 mm above the floor, looking 1e-5 rad down: the floor fills the lower half at grazing angles.
    nodes.append(g.perspective_camera("grazing-camera", eye=(0.0, 0.001, 5.0), target=(0.0, 0.0, -95.0),
                                      yfov_degrees=40.0, znear=0.0005, zfar=500.0))
    # Exactly in the plane: N.V = 0 exactly for every floor point (camera 1).
    nodes.append(g.perspective_camera("in-plane-camera", eye=(0.0, 0.0, 5.0), target=(0.0, 0.0, -95.0),
                                      yfov_degrees=40.0, znear=0.0005, zfar=500.0))
    nodes.append(g.sun("sun", direction=(0.3, -0.34, -0.89), lux=3.0))
    g.scene("grazing-plane", nodes)
    return g.files("grazing-plane.gltf")


def stiff_light_on_surface():
    g = Gltf("Stiff: a point light exactly on the floor and on the sphere resting there (d = 0).")
    floor = g.material("floor", (0.6, 0.6, 0.6), 0.0, 0.6)
    ball = g.material("ball", (0.8, 0.8, 0.8), 0.0, 0.3)
    nodes = [g.mesh_node("floor", g.geometry(plane_y(3.0)), floor),
             g.mesh_node("ball", g.geometry(uv_sphere(0.5, 48, 24)), ball, translation=(0.0, 0.5, 0.0))]
    nodes.append(g.point_light("point-on-surface", position=(0.0, 0.0, 0.0), candela=5.0))
    # A second point light exactly on the ball's top vertex (the north pole is a mesh vertex).
    nodes.append(g.point_light("point-on-ball-top", position=(0.0, 1.0, 0.0), candela=5.0))
    nodes.append(g.sun("fill", direction=(0.2, -1.0, -0.3), lux=0.5))
    nodes.append(g.perspective_camera("camera", eye=(0.0, 2.0, 3.0), target=(0.0, 0.3, 0.0), yfov_degrees=45.0))
    g.scene("light-on-surface", nodes)
    return g.files("light-on-surface.gltf")


def stiff_huge_sun():
    g = Gltf("Stiff: a 100000 lux sun (real daylight) on smooth and rough surfaces; HDR must stay finite.")
    sphere = g.geometry(uv_sphere(0.45, 48, 24))
    nodes = []
    for i, (roughness, metallic) in enumerate([(0.0, 1.0), (0.0, 0.0), (0.5, 0.0)]):
        name = "r%02d-m%d" % (round(roughness * 10), metallic)
        nodes.append(g.mesh_node(name, sphere, g.material(name, (0.9, 0.9, 0.9), metallic, roughness),
                                 translation=(i - 1.0, 0.0, 0.0)))
    floor = g.material("floor", (0.5, 0.5, 0.5), 0.0, 0.8)
    nodes.append(g.mesh_node("floor", g.geometry(plane_y(4.0)), floor, translation=(0.0, -0.45, 0.0)))
    nodes.append(g.sun("sun-100000-lux", direction=(-0.3, -0.8, -0.5), lux=100000.0))
    nodes.append(g.perspective_camera("camera", eye=(0.0, 1.0, 3.5), target=(0.0, 0.0, 0.0), yfov_degrees=40.0))
    g.scene("sun-100000-lux", nodes)
    return g.files("sun-100000-lux.gltf")


def stiff_huge_point():
    g = Gltf("Stiff: a 1e6 cd point light 5 cm above the floor, next to a mirror-smooth sphere.")
    floor = g.material("floor", (0.5, 0.5, 0.5), 0.0, 0.7)
    ball = g.material("mirror-ball", (0.95, 0.95, 0.95), 1.0, 0.0)
    nodes = [g.mesh_node("floor", g.geometry(plane_y(4.0)), floor),
             g.mesh_node("ball", g.geometry(uv_sphere(0.4, 48, 24)), ball, translation=(0.6, 0.4, 0.0))]
    nodes.append(g.point_light("point-1e6-cd", position=(0.0, 0.05, 0.0), candela=1.0e6))
    nodes.append(g.perspective_camera("camera", eye=(0.0, 1.5, 3.0), target=(0.2, 0.2, 0.0), yfov_degrees=45.0))
    g.scene("point-1e6-cd", nodes)
    return g.files("point-1e6-cd.gltf")


def stiff_degenerate_triangles():
    g = Gltf("Stiff: zero-area triangles (repeated index, coincident and collinear vertices) among valid ones.")
    # One valid quad at the centre, then degenerate triangles around it. Every vertex has a normal in
    # the first primitive; the second has no NORMAL at all, so the loader must generate normals and
    # meet cross products of length 0.
    positions = [
        [-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.5, 0.5, 0.0], [-0.5, 0.5, 0.0],  # valid quad 0-3
        [1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0],                        # coincident 4-6
        [-1.2, -0.5, 0.0], [-1.0, 0.0, 0.0], [-0.8, 0.5, 0.0],                    # collinear 7-9
        [0.0, 1.0, 0.0], [1.0e-7, 1.0, 0.0], [0.0, 1.0 + 1.0e-7, 0.0],            # sliver (area ~5e-15) 10-12
    ]
    indices = [0, 1, 2, 0, 2, 3,  # valid
               4, 5, 6,           # three coincident vertices
               2, 2, 2,           # one index repeated
               0, 0, 1,           # two of three repeated
               7, 8, 9,           # collinear
               10, 11, 12]        # sliver
    normals = [[0.0, 0.0, 1.0]] * len(positions)
    uvs = [[p[0] * 0.5 + 0.5, 0.5 - p[1] * 0.5] for p in positions]
    with_normals = g.geometry(Mesh(positions, indices, normals, uvs))
    without_normals = g.geometry(Mesh(positions, indices, None, uvs))
    material = g.material("grey", (0.7, 0.7, 0.7), 0.0, 0.5, double_sided=True)
    nodes = [g.mesh_node("with-normals", with_normals, material, translation=(-1.3, 0.0, 0.0)),
             g.mesh_node("without-normals", without_normals, material, translation=(1.3, 0.0, 0.0))]
    # Non-indexed primitive (drawArrays path) made only of zero-area triangles.
    degenerate_only = g.geometry(Mesh([[0.0, -1.0, 0.0]] * 3 + [[-0.2, -1.0, 0.0], [0.0, -1.0, 0.0], [0.2, -1.0, 0.0]],
                                      [], None, None), indexed=False)
    nodes.append(g.mesh_node("non-indexed-degenerate", degenerate_only, material))
    nodes.append(g.sun("sun", direction=(-0.2, -0.3, -0.93), lux=3.0))
    nodes.append(g.point_light("point", position=(0.0, 0.0, 1.0), candela=3.0))
    nodes.append(g.perspective_camera("camera", eye=(0.0, 0.0, 4.5), target=(0.0, 0.0, 0.0), yfov_degrees=45.0))
    g.scene("degenerate-triangles", nodes)
    return g.files("degenerate-triangles.gltf")


def stiff_zero_normals_tangents():
    g = Gltf("Stiff: zero-length NORMAL and TANGENT vectors in the file, with a normal map so tangents are used.")
    # 6x6 vertex grid in the XY plane facing +Z. Zero normals, zero tangents and both, in a pattern,
    # so every triangle interpolates across at least one zero vector.
    positions, normals, tangents, uvs, indices = [], [], [], [], []
    n = 6
    for j in range(n):
        for i in range(n):
            positions.append([i / (n - 1) * 2.0 - 1.0, 1.0 - j / (n - 1) * 2.0, 0.0])
            uvs.append([i / (n - 1) * 2.0, j / (n - 1) * 2.0])
            kind = (i + 2 * j) % 4
            normals.append([0.0, 0.0, 0.0] if kind in (0, 2) else [0.0, 0.0, 1.0])
            tangents.append([0.0, 0.0, 0.0, 1.0] if kind in (1, 2) else [1.0, 0.0, 0.0, 1.0])
    for j in range(n - 1):
        for i in range(n - 1):
            a = j * n + i
            indices += [a, a + n, a + 1, a + 1, a + n, a + n + 1]
    grid = g.geometry(Mesh(positions, indices, normals, uvs, tangents))
    # A second quad whose vertices are all zero: nothing valid to fall back on from interpolation.
    all_zero = g.geometry(Mesh([[-0.5, -0.5, 0.0], [0.5, -0.5, 0.0], [0.5, 0.5, 0.0], [-0.5, 0.5, 0.0]],
                               [0, 1, 2, 0, 2, 3], [[0.0, 0.0, 0.0]] * 4,
                               [[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]], [[0.0, 0.0, 0.0, 1.0]] * 4))
    normal_map = g.texture_from_png("bumpy-normal-4x4.png")
    material = g.material("normal-mapped", (0.8, 0.8, 0.8), 0.0, 0.4, normal_texture=normal_map)
    nodes = [g.mesh_node("mixed-grid", grid, material, translation=(-0.6, 0.0, 0.0)),
             g.mesh_node("all-zero-quad", all_zero, material, translation=(1.2, 0.0, 0.0))]
    nodes.append(g.sun("sun", direction=(-0.3, -0.3, -0.9), lux=3.0))
    nodes.append(g.point_light("point", position=(0.5, 0.5, 1.5), candela=4.0))
    nodes.append(g.perspective_camera("camera", eye=(0.0, 0.0, 4.0), target=(0.0, 0.0, 0.0), yfov_degrees=45.0))
    g.scene("zero-normals-tangents", nodes)
    files = g.files("zero-normals-tangents.gltf")
    files["bumpy-normal-4x4.png"] = bumpy_normal_map()
    return files


def stiff_scenes():
    files = {}
    for make in (stiff_material_extremes, stiff_grazing_plane, stiff_light_on_surface, stiff_huge_sun,
                 stiff_huge_point, stiff_degenerate_triangles, stiff_zero_normals_tangents):
        for name, data in make().items():
            files["stiff/" + name] = data
    return files


# ---- displacement (NACRE_materials_displacement, NACRE_texture_procedural; docs/displacement.md) --

# The anti-aliasing reference (docs/antialiasing.md): a white emissive square on black, turned by an
# irrational angle so that its edges cross the pixel grid at every phase; the tests and nacre-bench
# compute each pixel's covered area exactly from its corners.
ANTIALIASING_SQUARE_HALF_SIZE = 0.6
ANTIALIASING_SQUARE_ANGLE = (math.sqrt(5.0) - 1.0) / 2.0  # radians: 1/golden ratio, about 35.4 degrees


def antialiasing_square():
    g = Gltf("Anti-aliasing reference: a white emissive square (no lights) turned by (sqrt 5 - 1) / 2 rad "
             "about the view axis, under an orthographic camera; render with --no-default-light.")
    c, s = math.cos(ANTIALIASING_SQUARE_ANGLE), math.sin(ANTIALIASING_SQUARE_ANGLE)
    h = ANTIALIASING_SQUARE_HALF_SIZE
    corners = [(-h, -h), (h, -h), (h, h), (-h, h)]  # counter-clockwise seen from +Z
    positions = [[tidy(c * x - s * y), tidy(s * x + c * y), 0.0] for x, y in corners]
    square = Mesh(positions, [0, 1, 2, 0, 2, 3], [[0.0, 0.0, 1.0]] * 4, None, None)
    white = g.material("white-emitter", (0.0, 0.0, 0.0), 0.0, 1.0, emissive=(1.0, 1.0, 1.0))
    nodes = [g.mesh_node("square", g.geometry(square), white)]
    nodes.append(g.orthographic_camera("camera", eye=(0.0, 0.0, 2.0), direction=(0.0, 0.0, -1.0), xmag=1.0,
                                       ymag=1.0, znear=0.5, zfar=4.0))
    g.scene("rotated-square", nodes)
    return {"antialiasing/" + k: v for k, v in g.files("rotated-square.gltf").items()}


# The specular anti-aliasing scene (docs/antialiasing.md): a polished metal plane under a sun placed
# for its mirror highlight, its normal map a field of random bumps far finer than the pixels at the
# default framing, so that each pixel's normals spread; tilted 60 degrees back from the default
# camera, which --orbit turns (no camera in the file).
SPECULAR_AA_BUMP_MAP_SIZE = 64
SPECULAR_AA_BUMP_TILT = 0.35  # the largest tangent-space slope of a bump
SPECULAR_AA_PLANE_TILT = math.radians(60.0)


def random_bump_normal_map(size, tilt, seed=12345):
    """size x size tangent-space normals, slopes uniform in [-tilt, tilt] (a fixed LCG: the file is
    reproducible), wrapping so that the map tiles."""
    state = seed
    rows = []
    for _ in range(size):
        row = []
        for _ in range(size):
            slopes = []
            for _ in range(2):
                state = (1103515245 * state + 12345) % (1 << 31)
                slopes.append((state / (1 << 31) * 2.0 - 1.0) * tilt)
            n = normalize([slopes[0], slopes[1], 1.0])
            row += [round((c * 0.5 + 0.5) * 255) for c in n]
        rows.append(row)
    return png_bytes(size, size, rows)


def specular_aa_plane():
    g = Gltf("Specular anti-aliasing: a polished metal plane with a normal map of random bumps finer than "
             "the pixels, tilted 60 degrees back, a sun at its mirror direction; the default camera.")
    c, s = math.cos(SPECULAR_AA_PLANE_TILT), math.sin(SPECULAR_AA_PLANE_TILT)
    h, repeat = 1.0, 24.0
    positions = [[-h, -h * c, h * s], [h, -h * c, h * s], [h, h * c, -h * s], [-h, h * c, -h * s]]
    normal = [0.0, tidy(s), tidy(c)]
    uvs = [[0.0, repeat], [repeat, repeat], [repeat, 0.0], [0.0, 0.0]]
    plane = Mesh([[tidy(v) for v in p] for p in positions], [0, 1, 2, 0, 2, 3], [normal] * 4, uvs,
                 [[1.0, 0.0, 0.0, 1.0]] * 4)
    bumps = g.texture_from_png("random-bumps-64.png")
    metal = g.material("polished-metal", (0.95, 0.93, 0.88), 1.0, 0.08, normal_texture=bumps)
    nodes = [g.mesh_node("plane", g.geometry(plane), metal)]
    # The mirror direction of the view (+Z) about the plane's normal, reversed: the sun shines along it.
    mirror = [0.0, 2.0 * c * s, 2.0 * c * c - 1.0]
    nodes.append(g.sun("sun", direction=(0.0, -mirror[1], -mirror[2]), lux=3.0))
    g.scene("specular-aa-plane", nodes)
    files = {"antialiasing/" + k: v for k, v in g.files("bumpy-metal-plane.gltf").items()}
    files["antialiasing/random-bumps-64.png"] = random_bump_normal_map(SPECULAR_AA_BUMP_MAP_SIZE,
                                                                        SPECULAR_AA_BUMP_TILT)
    return files


def grid_y(half_size, quads):
    """Square in the XZ plane facing +Y, quads x quads cells; uv (0, 0) at (-s, -s), (1, 1) at (s, s)."""
    positions, normals, uvs, indices = [], [], [], []
    for j in range(quads + 1):
        for i in range(quads + 1):
            u, v = i / quads, j / quads
            positions.append([(2 * u - 1) * half_size, 0.0, (2 * v - 1) * half_size])
            normals.append([0.0, 1.0, 0.0])
            uvs.append([u, v])
    for j in range(quads):
        for i in range(quads):
            a = j * (quads + 1) + i
            b, c, d = a + quads + 1, a + 1, a + quads + 2
            indices += [a, b, c, c, b, d]  # counter-clockwise seen from +Y
    return Mesh(positions, indices, normals, uvs)


def height_stripes_png(width, height):
    """Red channel 0.5 + 0.5 sin(12 pi u) sin(pi v): 6 ridges around a sphere, flat at both poles, periodic
    in u so that the sphere's u seam shows no step."""
    rows = []
    for y in range(height):
        row = []
        for x in range(width):
            u, v = (x + 0.5) / width, (y + 0.5) / height
            t = 0.5 + 0.5 * math.sin(12 * math.pi * u) * math.sin(math.pi * v)
            row += [round(t * 255), round(t * 255), round(t * 255)]
        rows.append(row)
    return png_bytes(width, height, rows)


def displacement_terrain():
    g = Gltf("Displacement: a Perlin terrain (procedural height, base color and roughness from the same noise) "
             "and a sphere displaced by a height texture; subdivided and displaced at load.")
    noise = {"type": "perlin", "frequency": 3, "octaves": 5, "seed": 7}
    terrain = g.material("perlin-terrain", (1.0, 1.0, 1.0), 0.0, 1.0)
    g.doc["materials"][terrain]["extensions"] = {
        # 32x32 quads = 2048 triangles, 3 Loop levels: 131072 triangles; h = 1.2 t - 0.6 metres.
        "NACRE_materials_displacement": {"procedural": noise, "factor": 1.2, "offset": -0.6, "subdivisions": 3,
                                         "scheme": "loop"},
        "NACRE_texture_procedural": {
            "baseColor": dict(noise, low=[0.05, 0.16, 0.04], high=[0.62, 0.5, 0.34], resolution=256),
            "roughness": dict(noise, low=0.45, high=0.95, resolution=256),
        },
    }
    g._use("NACRE_materials_displacement")
    g._use("NACRE_texture_procedural")
    g.doc.setdefault("images", []).append({"uri": "height-stripes.png"})
    g.doc.setdefault("samplers", []).append({"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 33071})
    g.doc.setdefault("textures", []).append({"source": 0, "sampler": 0})
    ball = g.material("striped-ball", (0.75, 0.3, 0.2), 0.0, 0.4)
    # 24x12 sphere, 2 linear levels (each triangle in 16), then h = 0.12 t metres outwards.
    g.doc["materials"][ball]["extensions"] = {
        "NACRE_materials_displacement": {"texture": {"index": 0}, "factor": 0.12, "offset": 0.0, "subdivisions": 2,
                                         "scheme": "linear", "normals": "angle"}}
    nodes = [g.mesh_node("terrain", g.geometry(grid_y(2.0, 32)), terrain),
             g.mesh_node("ball", g.geometry(uv_sphere(0.45, 24, 12)), ball, translation=(1.1, 0.75, 0.6))]
    nodes.append(g.perspective_camera("camera", eye=(0.0, 3.2, 4.6), target=(0.0, -0.1, 0.0), yfov_degrees=40.0))
    nodes.append(g.sun("sun", direction=(0.6, -0.55, -0.45), lux=3.0, color=(1.0, 0.95, 0.88)))
    g.scene("displacement", nodes)
    files = g.files("perlin-terrain.gltf")
    files["height-stripes.png"] = height_stripes_png(64, 32)
    return {"displacement/" + k: v for k, v in files.items()}


# ---- many objects (culling: docs/spatial.md) ------------------------------------------------------

def many_objects_scene():
    """A city of 100 x 100 towers, each its own mesh primitive instance (10 000 drawables), seen from
    inside it with a finite far plane: the frame's culling keeps a few percent of them."""
    g = Gltf("Many objects: 10000 towers (1000 block nodes x 10 primitives), for the object BVH's culling.")
    towers_x, towers_z, pitch = 100, 100, 1.25
    block_x, block_z = 5, 2  # towers per block node
    variants = 8  # distinct block meshes (heights and colors), reused by the 1000 blocks
    state = [12345]

    def next_unit():  # a small LCG, so that the output never depends on Python's random module
        state[0] = (state[0] * 1103515245 + 12345) % 2147483648
        return state[0] / 2147483648.0

    box = cube(1.0)
    normals = g._float_accessor(box.normals, "VEC3")
    indices = g._index_accessor(box.indices)
    palette = [("brick", (0.55, 0.22, 0.15), 0.0, 0.7), ("sand", (0.76, 0.66, 0.46), 0.0, 0.8),
               ("slate", (0.3, 0.34, 0.4), 0.0, 0.5), ("white", (0.85, 0.85, 0.82), 0.0, 0.6),
               ("copper", (0.95, 0.64, 0.54), 1.0, 0.35)]
    materials = [g.material(name, color, metallic, roughness) for name, color, metallic, roughness in palette]
    meshes = []
    for v in range(variants):
        primitives = []
        for k in range(block_x * block_z):
            i, j = k % block_x, k // block_x
            half = 0.3 + 0.12 * next_unit()
            height = 0.5 + 3.5 * next_unit() ** 2
            offset = [i * pitch, height / 2.0, j * pitch]
            positions = [[offset[0] + p[0] * half, offset[1] + p[1] * height / 2.0, offset[2] + p[2] * half]
                         for p in box.positions]
            primitives.append({"attributes": {"POSITION": g._float_accessor(positions, "VEC3", with_bounds=True),
                                              "NORMAL": normals},
                               "indices": indices, "material": materials[int(next_unit() * len(materials))]})
        meshes.append(g.mesh("block-%d" % v, primitives))
    nodes = []
    x0 = -(towers_x - 1) * pitch / 2.0
    z0 = -(towers_z - 1) * pitch / 2.0
    for bz in range(towers_z // block_z):
        for bx in range(towers_x // block_x):
            mesh = meshes[int(next_unit() * variants)]
            nodes.append(g.node("block-%d-%d" % (bx, bz), mesh=mesh,
                                translation=[x0 + bx * block_x * pitch, 0.0, z0 + bz * block_z * pitch]))
    ground = g.material("ground", (0.35, 0.36, 0.35), 0.0, 0.9)
    nodes.append(g.mesh_node("ground", g.geometry(plane_y(70.0)), ground))
    # From above a street corner near the middle, looking along the city's diagonal and down, to 40 m.
    nodes.append(g.perspective_camera("camera", eye=(-3.0, 9.0, 4.0), target=(14.0, 0.0, -14.0), yfov_degrees=50.0,
                                      znear=0.1, zfar=40.0))
    nodes.append(g.sun("sun", direction=(0.5, -0.75, -0.3), lux=3.0, color=(1.0, 0.96, 0.9)))
    g.scene("many", nodes)
    return {"many/" + k: v for k, v in g.files("city.gltf", "city.bin").items()}


# ---- light benchmark (nacre-bench: docs/lights.md) -------------------------------------------------

BENCH_LIGHT_COUNTS = (1, 8, 64, 512, 4096)


def bench_light_scene(count):
    """One object (a 40 m white-ish ground plane, one primitive) seen from above at a slant, lit by
    `count` point lights scattered by an LCG over the visible 18 m x 14 m, each with a range of 1.5
    times their mean spacing (one light: a range covering the whole view). Intensity keeps about 2 lux
    under each light. Written compact (no indentation): 4096 lights fit under the size limit."""
    g = Gltf("Light benchmark: one plane, %d point light(s) of small range (nacre-bench)." % count)
    ground = g.material("ground", (0.8, 0.8, 0.8), 0.0, 0.6)
    nodes = [g.mesh_node("ground", g.geometry(plane_y(20.0)), ground)]
    nodes.append(g.perspective_camera("camera", eye=(0.0, 8.0, 3.0), target=(0.0, 0.0, 0.0), yfov_degrees=50.0,
                                      aspect=16.0 / 9.0, znear=0.1, zfar=60.0))
    width, depth = 18.0, 14.0
    spacing = math.sqrt(width * depth / count)
    height = 3.0 if count == 1 else 0.5 * spacing
    light_range = 30.0 if count == 1 else 1.5 * spacing
    palette = [(1.0, 0.9, 0.8), (0.8, 0.9, 1.0), (1.0, 0.75, 0.6), (0.7, 1.0, 0.8)]
    for c, color in enumerate(palette):
        g._light({"type": "point", "color": list(color), "intensity": round(2.0 * height * height, 6),
                  "range": round(light_range, 4)})
    state = [2024 + count]

    def next_unit():
        state[0] = (state[0] * 1103515245 + 12345) % 2147483648
        return state[0] / 2147483648.0

    for i in range(count):
        if count == 1:
            x, z = 0.0, 0.0
        else:
            x, z = (next_unit() - 0.5) * width, (next_unit() - 0.6) * depth
        node = {"translation": [round(x, 3), round(height, 3), round(z, 3)],
                "extensions": {"KHR_lights_punctual": {"light": i % len(palette)}}}
        g.doc["nodes"].append(node)
        nodes.append(len(g.doc["nodes"]) - 1)
    g.scene("lights-%d" % count, nodes)
    name = "lights-%d.gltf" % count
    files = g.files(name)
    files[name] = (json.dumps(json.loads(files[name]), separators=(",", ":")) + "\n").encode("utf-8")
    return {"bench/" + k: v for k, v in files.items()}


def bench_scenes():
    files = {}
    for count in BENCH_LIGHT_COUNTS:
        files.update(bench_light_scene(count))
    return files


# ---- main ---------------------------------------------------------------------------------------

SIZE_LIMIT = 300 * 1024  # keep the repository small: every generated file stays under this
BENCH_SIZE_LIMIT = 512 * 1024  # except bench/lights-4096.gltf: 4096 light nodes in compact JSON


def all_files():
    files = {}
    for group in (default_scene(), analytic_scenes(), stiff_scenes(), displacement_terrain()):
        files.update(group)
    files.update(many_objects_scene())
    files.update(antialiasing_square())
    files.update(specular_aa_plane())
    files.update(bench_scenes())
    for name, data in files.items():
        limit = BENCH_SIZE_LIMIT if name.startswith("bench/") else SIZE_LIMIT
        assert len(data) < limit, "%s is %d bytes, over the %d byte limit" % (name, len(data), limit)
    return files


def main(argv):
    check_only = "--check" in argv[1:]
    unknown = [a for a in argv[1:] if a != "--check"]
    if unknown:
        print("usage: make-assets.py [--check]", file=sys.stderr)
        return 2
    files = all_files()
    stale = []
    for name, data in sorted(files.items()):
        path = ASSETS / name
        if path.exists() and path.read_bytes() == data:
            continue
        stale.append(name)
        if not check_only:
            path.parent.mkdir(parents=True, exist_ok=True)
            temporary = path.with_name("." + path.name + ".tmp")
            temporary.write_bytes(data)
            temporary.replace(path)  # atomic: a reader never sees half a file
    if check_only:
        for name in stale:
            print("out of date: assets/%s (run scripts/make-assets.py)" % name)
        return 1 if stale else 0
    print("wrote %d file(s), %d already up to date" % (len(stale), len(files) - len(stale)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
