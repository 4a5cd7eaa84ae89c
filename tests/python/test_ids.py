"""instance and material: the glTF node and material of each pixel, -1 on the background; against
what the file says (each node of default.gltf draws one mesh with one material)."""

import json

import numpy as np

from conftest import DEFAULT_SCENE


def test_ids_are_the_files_nodes_and_materials(renderer, default_scene):
    document = json.loads(DEFAULT_SCENE.read_text())
    mesh_material = {m: document["meshes"][m]["primitives"][0].get("material", -1)
                     for m in range(len(document["meshes"]))}
    node_material = {n: mesh_material[node["mesh"]] for n, node in enumerate(document["nodes"]) if "mesh" in node}
    out = renderer.render(default_scene, outputs=["instance", "material", "depth"])
    instance, material = out["instance"], out["material"]
    seen = set(np.unique(instance)) - {-1}
    assert seen == set(node_material), "every mesh node is in view, and nothing else"
    for node in seen:
        assert set(np.unique(material[instance == node])) == {node_material[node]}
    # Background: -1 in both, and where depth is +inf.
    assert np.array_equal(instance == -1, material == -1)
    assert np.array_equal(instance == -1, np.isinf(out["depth"]))


def test_background_is_minus_one(renderer, default_scene):
    # Looking up into the sky: no surface.
    pose = np.eye(4)
    pose[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]  # camera -Z = world +Y
    pose[:3, 3] = [0, 50, 0]
    out = renderer.render(default_scene, pose=pose, outputs=["instance", "material", "depth"])
    assert np.all(out["instance"] == -1) and np.all(out["material"] == -1)
    assert np.all(np.isposinf(out["depth"]))
