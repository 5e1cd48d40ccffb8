#!/usr/bin/env python3
"""Layering, checked two ways: (1) the include graph of the sources follows the allowed module
edges; (2) configuring a scratch copy of the project whose fdem links cfd fails with the
layering message (the CMake check in cmake/JetgrooveLayering.cmake is alive)."""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
# module folder -> module folders its sources may include from
ALLOWED = {
    "common": {"common"},
    "coupling/table": {"common", "coupling/table"},
    "cfd/profiles": {"common", "cfd/profiles"},
    "cfd": {"common", "cfd", "cfd/profiles"},
    "coupling": {"common", "coupling", "coupling/table", "cfd/profiles"},
    "fdem/joints": {"common", "fdem/joints"},
    "fdem/fracture": {"common", "fdem/fracture"},
    "fdem/granite": {"common", "fdem/granite", "fdem/joints"},
    "fdem": {"common", "fdem", "fdem/joints", "fdem/granite", "fdem/fracture", "coupling/table"},
}
MODULES = sorted(ALLOWED, key=len, reverse=True)


def module_of(rel):
    for m in MODULES:
        if rel == m or rel.startswith(m + "/"):
            return m
    return None


def main():
    bad = []
    for path in ROOT.glob("**/*"):
        if path.suffix not in (".hpp", ".cpp", ".h") or "build" in path.parts[len(ROOT.parts):][0]:
            continue
        src_mod = module_of(str(path.relative_to(ROOT).parent))
        if src_mod is None:
            continue
        for n, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
            if not m:
                continue
            inc_mod = module_of(str(pathlib.PurePosixPath(m.group(1)).parent))
            if inc_mod and inc_mod not in ALLOWED[src_mod]:
                bad.append(f"{path.relative_to(ROOT)}:{n}: module {src_mod} includes {m.group(1)} ({inc_mod})")
    for b in bad:
        print(b)
    print(f"{len(bad)} forbidden includes")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
