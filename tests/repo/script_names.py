"""No Python file or package in the project takes a standard-library module's name.

`python3 tests/apps/x.py` puts tests/apps/ first on sys.path, so a tests/apps/warnings.py is what
`import warnings` finds, from inside `subprocess`, `shutil` or any other module that imports it. It
breaks only where the interpreter has not already imported that module at start-up (Debian's own
/usr/bin/python3 had not imported `warnings`; a pyenv build had), so it passes on one machine and
fails on a fresh one. This check names every such file, whatever the interpreter imports early.

    script_names.py ROOT...     exit 1 naming each offender, 0 if there is none
    script_names.py --self-test the check itself finds a planted offender (so it can fail)
"""

import os
import sys
import tempfile
from pathlib import Path

SKIPPED_FOLDERS = {".git", "__pycache__", "node_modules"}


def is_skipped(folder):
    return folder in SKIPPED_FOLDERS or folder.startswith("build")


def module_names(root):
    """(path, module name) for each .py file and each package folder (one with __init__.py)."""
    for folder, subfolders, files in os.walk(root):
        subfolders[:] = [s for s in subfolders if not is_skipped(s)]
        for name in files:
            if name.endswith(".py") and name != "__init__.py":
                yield Path(folder) / name, name[:-3]
        if "__init__.py" in files:
            yield Path(folder), Path(folder).name


def shadowing(roots):
    standard = set(sys.stdlib_module_names)
    return sorted(str(path) for root in roots for path, name in module_names(root) if name in standard)


def self_test():
    with tempfile.TemporaryDirectory() as folder:
        root = Path(folder)
        (root / "apps").mkdir()
        (root / "apps" / "warnings.py").write_text("")
        (root / "apps" / "shotlib.py").write_text("")
        (root / "json").mkdir()
        (root / "json" / "__init__.py").write_text("")
        (root / "build-x").mkdir()
        (root / "build-x" / "os.py").write_text("")
        found = shadowing([root])
        expected = sorted([str(root / "apps" / "warnings.py"), str(root / "json")])
        if found != expected:
            print(f"FAIL: the check found {found}, expected {expected}")
            return 1
    print("ok: a planted warnings.py and json/ package are found; shotlib.py and build folders are not")
    return 0


def main(arguments):
    if arguments == ["--self-test"]:
        return self_test()
    if not arguments:
        print(__doc__)
        return 2
    offenders = shadowing(arguments)
    for path in offenders:
        print(f"FAIL: {path} takes the name of a Python standard-library module; rename it")
    if offenders:
        return 1
    print(f"ok: no Python file under {', '.join(arguments)} takes a standard-library module's name "
          f"(Python {sys.version.split()[0]}, {len(sys.stdlib_module_names)} names)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
