"""nacre-shot without a GL context (exit 3, a message naming every attempt and its error, no output
file), and its two headless backends agreeing: EGL and OSMesa both run llvmpipe, which renders the
same pixels whichever way it is reached."""

import json
import re
import sys

from shotlib import EXIT_NO_CONTEXT, TestSkipped, check, main, quad_gltf, write_json

# Mesa's EGL loads its swrast DRI driver from LIBGL_DRIVERS_PATH; OSMesa has llvmpipe built in.
NO_DRI = {"LIBGL_DRIVERS_PATH": "/nonexistent"}
# libglvnd finds no EGL vendor at all; OSMesa then cannot give 4.5 core when Mesa is told to offer 3.3.
NO_EGL_VENDOR = {"__EGL_VENDOR_LIBRARY_FILENAMES": "/nonexistent.json"}
NO_GL_45 = {**NO_EGL_VENDOR, "MESA_GL_VERSION_OVERRIDE": "3.3"}


def expect_no_context(env, variables, patterns, *arguments):
    document, _ = quad_gltf()
    scene = write_json(env.work / "quad.gltf", document)
    output = env.work / "out.png"
    result = env.shot(scene, "-o", output, "--size", "32x32", *arguments, env=variables)
    check(result.returncode == EXIT_NO_CONTEXT, f"expected exit {EXIT_NO_CONTEXT} (no GL context)" + result.describe())
    check("no OpenGL 4.5 core context could be made" in result.stderr, "no message about the context" + result.describe())
    for pattern in patterns:
        check(re.search(pattern, result.stderr), f"the message does not say /{pattern}/" + result.describe())
    check(not output.exists(), f"{output} was written without a GL context")


def renderer(env, backend):
    """(backend, GL_RENDERER) that `--backend BACKEND` runs on here, from --json."""
    document, _ = quad_gltf()
    scene = write_json(env.work / "probe.gltf", document)
    result = env.shot_ok(scene, "-o", env.work / f"probe-{backend}.png", "--size", "8x8", "--backend", backend, "--json")
    report = json.loads(result.stdout)
    return report["backend"], report["renderer"]


def egl_without_driver(env):
    # Only Mesa's EGL loads a DRI driver; a GPU vendor's EGL (device platform) does not care.
    backend, name = renderer(env, "egl")
    if "Mesa" not in backend and "llvmpipe" not in name:
        raise TestSkipped(f"EGL runs on {name} ({backend}), not Mesa: LIBGL_DRIVERS_PATH cannot break it")
    expect_no_context(env, NO_DRI, [r"\(backend egl\)", r"EGL surfaceless.*eglInitialize failed \(EGL_NOT_INITIALIZED\)"],
                      "--backend", "egl")


def egl_without_vendor(env):
    expect_no_context(env, NO_EGL_VENDOR, [r"\(backend egl\)", r"EGL.*is not offered"], "--backend", "egl")


def no_backend_works(env):
    # The default tries EGL, then OSMesa: the message lists both.
    expect_no_context(env, NO_GL_45, [r"\(backend auto\)", r"- EGL", r"- OSMesa: .*failed"])


def osmesa_without_dri(env):
    """OSMesa needs no DRI driver: where EGL fails (egl-without-driver), --backend osmesa renders."""
    document, _ = quad_gltf()
    scene = write_json(env.work / "quad.gltf", document)
    output = env.work / "out.png"
    env.shot_ok(scene, "-o", output, "--size", "32x32", "--backend", "osmesa", env=NO_DRI)
    check(output.exists(), f"nacre-shot exited 0 but wrote no {output}")


def backends_agree(env):
    scene = env.asset("default/default.gltf")
    images, renderers = {}, {}
    for backend, expected in (("egl", "EGL"), ("osmesa", "OSMesa")):
        output = env.work / f"{backend}.png"
        result = env.shot_ok(scene, "-o", output, "--size", "400x300", "--backend", backend, "--json")
        report = json.loads(result.stdout)
        check(report["backend"].startswith(expected), f"--backend {backend} ran on '{report['backend']}'")
        renderers[backend] = report["renderer"]
        images[backend] = env.pixels(output)
    if renderers["egl"] != renderers["osmesa"]:
        raise TestSkipped(f"EGL runs on {renderers['egl']}, OSMesa on {renderers['osmesa']}: "
                          "only the same renderer must give the same pixels")
    egl, osmesa = images["egl"], images["osmesa"]
    check(egl[:3] == (400, 300, 4) and osmesa[:3] == (400, 300, 4),
          f"sizes: egl {egl[:3]}, osmesa {osmesa[:3]}, expected 400x300 RGBA")
    differing = [(x, y) for y in range(300) for x in range(400) if egl[3][y][x] != osmesa[3][y][x]]
    check(not differing, f"{len(differing)} pixels differ between EGL and OSMesa, the first at {differing[:1]}")


CASES = {
    "egl-without-driver": egl_without_driver,
    "egl-without-vendor": egl_without_vendor,
    "no-backend-works": no_backend_works,
    "osmesa-without-dri": osmesa_without_dri,
    "backends-agree": backends_agree,
}

if __name__ == "__main__":
    sys.exit(main(CASES))
