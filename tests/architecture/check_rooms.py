#!/usr/bin/env python3
"""The core's rooms depend one way: each includes only its own headers and those of the rooms
below it, and none includes Qt (nor VTK, except the renderer). Prints every include that breaks
this, with its file and line, and exits 1 if there is one."""

import pathlib
import re
import sys

BELOW = {
    "animation": set(),
    "mesh": set(),
    "character": {"mesh", "animation"},
    "highlights": {"mesh", "animation"},
    "shot": {"highlights", "character", "mesh", "animation"},
    "io": {"shot", "highlights", "character", "mesh", "animation"},
    "render": {"io", "shot", "highlights", "character", "mesh", "animation"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def problems(core: pathlib.Path):
    rooms = sorted(p.name for p in core.iterdir() if p.is_dir())
    for room in rooms:
        if room not in BELOW:
            yield f"{core / room}: a room the check does not know; add it to BELOW"
            continue
        allowed = BELOW[room] | {room}
        for path in sorted((core / room).rglob("*")):
            if path.suffix not in {".hpp", ".cpp", ".h"}:
                continue
            for number, line in enumerate(path.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                header = m.group(1)
                where = f"{path}:{number}"
                if header.startswith("glint/"):
                    target = header.split("/")[1]
                    if target not in allowed:
                        yield f"{where}: {room} includes {header} from {target}, a room above it"
                elif header.startswith("Q") or header.startswith("qt"):
                    yield f"{where}: the core includes Qt ({header})"
                elif header.startswith("vtk") and room != "render":
                    yield f"{where}: {room} includes VTK ({header})"


def self_test():
    """The check finds what it is for: an upward include, Qt and VTK in a made-up core."""
    import tempfile

    with tempfile.TemporaryDirectory() as d:
        core = pathlib.Path(d)
        for room, text in {
            "mesh": '#include "glint/io/sidecar.hpp"\n',
            "shot": "#include <QString>\n",
            "highlights": "#include <vtkActor.h>\n",
            "io": '#include "glint/mesh/surface.hpp"\n',
        }.items():
            (core / room / "src").mkdir(parents=True)
            (core / room / "src" / "a.cpp").write_text(text)
        found = list(problems(core))
    expected = ["mesh includes glint/io", "the core includes Qt", "highlights includes VTK"]
    missing = [e for e in expected if not any(e in f for f in found)]
    if missing or len(found) != len(expected):
        print("self-test failed: found", found, "missing", missing)
        return 1
    print("self-test: the three made-up breaks were found, the downward include was not")
    return 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    core = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2] / "core"
    found = list(problems(core))
    for p in found:
        print(p)
    if not found:
        print(f"rooms of {core}: every include points down")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
