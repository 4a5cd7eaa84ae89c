"""nacre-shot --specular-aa (docs/antialiasing.md), read through the roughness AOV: off, the G-buffer holds
the material's roughness exactly; on, the roughness is widened, never narrowed — by the normal map's
spread on the bumpy metal plane (no curvature: the geometric term is 0 there) and by the normal's
screen-space variation on the analytic sphere (no normal map), more at the sphere's rim, where the
normal turns fastest. Python 3 standard library only."""

import sys

from shotlib import check, main

SIZE = "240x160"
PLANE_ROUGHNESS = 0.08  # assets/antialiasing/bumpy-metal-plane.gltf (scripts/make-assets.py)
SPHERE_ROUGHNESS = 0.3  # assets/analytic/metal-r03-*.gltf
UNORM16_STEP = 1.0 / 65535.0


def roughness(env, name, scene, state):
    output = env.work / name
    env.shot_ok(env.asset(scene), "-o", output, "--size", SIZE, "--aov", "roughness", "--specular-aa", state)
    width, height, _, rows = env.pixels(output)
    return width, height, [[(p[0] if p[3] > 0 else None) for p in row] for row in rows]


def covered(values):
    return [v for row in values for v in row if v is not None]


def plane(env):
    _, _, off = roughness(env, "plane-off.exr", "antialiasing/bumpy-metal-plane.gltf", "off")
    _, _, on = roughness(env, "plane-on.exr", "antialiasing/bumpy-metal-plane.gltf", "on")
    off_values, on_values = covered(off), covered(on)
    check(len(off_values) > 1000 and len(off_values) == len(on_values), f"{len(off_values)} covered pixels")
    check(all(abs(v - PLANE_ROUGHNESS) <= UNORM16_STEP for v in off_values),
          f"--specular-aa off: roughness {min(off_values)}..{max(off_values)}, not the material's {PLANE_ROUGHNESS}")
    check(all(v >= PLANE_ROUGHNESS - UNORM16_STEP for v in on_values), f"--specular-aa on narrowed: {min(on_values)}")
    mean = sum(on_values) / len(on_values)
    print(f"plane: roughness off {PLANE_ROUGHNESS}, on mean {mean:.4f} (max {max(on_values):.4f})")
    check(mean > 1.5 * PLANE_ROUGHNESS, f"the normal map's spread widened the roughness only to {mean:.4f}")


def sphere(env):
    width, height, off = roughness(env, "sphere-off.exr", "analytic/metal-r03-directional.gltf", "off")
    _, _, on = roughness(env, "sphere-on.exr", "analytic/metal-r03-directional.gltf", "on")
    check(all(abs(v - SPHERE_ROUGHNESS) <= UNORM16_STEP for v in covered(off)), "--specular-aa off changed the roughness")
    check(all(v >= SPHERE_ROUGHNESS - UNORM16_STEP for v in covered(on)), "--specular-aa on narrowed the roughness")
    # The sphere's image: its center and radius from the covered pixels.
    points = [(x, y) for y, row in enumerate(on) for x, v in enumerate(row) if v is not None]
    cx = sum(p[0] for p in points) / len(points)
    cy = sum(p[1] for p in points) / len(points)
    radius = max(((x - cx) ** 2 + (y - cy) ** 2) ** 0.5 for x, y in points)
    center, rim = [], []
    for x, y in points:
        d = ((x - cx) ** 2 + (y - cy) ** 2) ** 0.5 / radius
        if d < 0.4:
            center.append(on[y][x])
        elif 0.8 < d < 0.95:
            rim.append(on[y][x])
    center_mean, rim_mean = sum(center) / len(center), sum(rim) / len(rim)
    print(f"sphere: roughness {SPHERE_ROUGHNESS}; on: center {center_mean:.5f}, rim {rim_mean:.5f}")
    check(center_mean > SPHERE_ROUGHNESS, f"the curvature did not widen the center's roughness ({center_mean})")
    check(rim_mean > center_mean, f"the rim ({rim_mean}) is not widened more than the center ({center_mean})")


CASES = {"plane": plane, "sphere": sphere}

if __name__ == "__main__":
    sys.exit(main(CASES))
