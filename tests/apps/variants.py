"""KHR_materials_variants (scene/MaterialVariants.h): --variant NAME|N draws that variant's materials,
--json lists the file's variants and names the one drawn, and a variant the file lacks is exit 2
naming the variants. The quad's materials are unlit (KHR_materials_unlit), so the radiance EXR holds
each material's base color exactly (half floats: 2^-11)."""

import re
import sys

from shotlib import EXIT_BAD_INPUT, check, main, quad_gltf, write_json

COLORS = {"default": (0.5, 0.5, 0.5), "red": (0.8, 0.1, 0.1), "green": (0.1, 0.7, 0.2)}


def variant_quad(env):
    document, _ = quad_gltf()
    document["materials"] = [{"name": name, "pbrMetallicRoughness": {"baseColorFactor": [*rgb, 1]},
                              "extensions": {"KHR_materials_unlit": {}}} for name, rgb in COLORS.items()]
    document["extensionsUsed"] = ["KHR_materials_variants", "KHR_materials_unlit"]
    document["extensions"] = {"KHR_materials_variants": {"variants": [{"name": "ruby"}, {"name": "emerald"}]}}
    document["meshes"][0]["primitives"][0]["extensions"] = {"KHR_materials_variants": {"mappings": [
        {"material": 1, "variants": [0]}, {"material": 2, "variants": [1]}]}}
    return write_json(env.work / "variants.gltf", document)


def center(env, scene, name, *arguments):
    output = env.work / name
    result = env.shot_ok(scene, "-o", output, "--size", "16x16", "--no-default-light", *arguments)
    _, _, _, rows = env.pixels(output)
    return rows[8][8][:3], result


def close(a, b):
    return all(abs(x - y) <= 1e-3 * max(y, 1e-3) for x, y in zip(a, b))


def selects(env):
    scene = variant_quad(env)
    for arguments, expected in ((), "default"), (("--variant", "ruby"), "red"), (("--variant", "emerald"), "green"), \
                               (("--variant", "1"), "green"):
        color, _ = center(env, scene, "v.exr", *arguments)
        check(close(color, COLORS[expected]),
              f"{' '.join(arguments) or 'no --variant'}: radiance {color}, expected {COLORS[expected]}")


def json_report(env):
    import json
    scene = variant_quad(env)
    _, result = center(env, scene, "v.exr", "--variant", "emerald", "--json")
    report = json.loads(result.stdout)
    check(report["material_variants"] == ["ruby", "emerald"], f"material_variants: {report['material_variants']}")
    check(report["material_variant"] == "emerald", f"material_variant: {report['material_variant']}")
    _, result = center(env, scene, "v.exr", "--json")
    check(json.loads(result.stdout)["material_variant"] is None, "without --variant the variant is not null")


def unknown(env):
    scene = variant_quad(env)
    result = env.shot(scene, "-o", env.work / "out.png", "--size", "16x16", "--variant", "sapphire")
    check(result.returncode == EXIT_BAD_INPUT, f"expected exit {EXIT_BAD_INPUT}" + result.describe())
    check(re.search(r"variants\.gltf: no material variant 'sapphire' \(variants: ruby, emerald\)", result.stderr),
          "the message does not name the variants" + result.describe())
    check(not (env.work / "out.png").exists(), "an image was written although nacre-shot refused")


def bad_mapping(env):
    scene = variant_quad(env)
    import json
    document = json.loads(scene.read_text())
    document["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"][0]["variants"] = [5]
    write_json(scene, document)
    result = env.shot(scene, "-o", env.work / "out.png", "--size", "16x16")
    check(result.returncode == EXIT_BAD_INPUT, f"expected exit {EXIT_BAD_INPUT}" + result.describe())
    check("variant index 5 out of range (2 variants)" in result.stderr, "no message on the index" + result.describe())


CASES = {"selects": selects, "json": json_report, "unknown": unknown, "bad-mapping": bad_mapping}

if __name__ == "__main__":
    sys.exit(main(CASES))
