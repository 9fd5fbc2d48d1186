"""Fails if code compiled with and without AVX could be linked to each other's functions.

The translation units that compute eight lanes are compiled with -mavx2 as a whole
(renderer/math/lanes.h). Any function they define with external linkage that is not an
eight-lane one (an inline function of a header they include, say) could be the copy the linker
keeps for every caller, and would then run AVX2 instructions on processors without them. So
each global or weak function such an object defines must be an eight-lane entry point or take
a lane vector type (its name shows `__vector(`). The other way round, a one-lane object must
not define a function of lane vectors: eight-lane code linked to it would pass its vectors
where it does not look for them.

usage: check_symbols.py NM OBJECT...
"""
import os
import re
import subprocess
import sys

EIGHT_LANE_SOURCES = ("wide_diffuse_shading.cpp.o", "lane_pieces_eight.cpp.o")
ENTRY_POINTS = re.compile(r"^versor::(shadeDiffuseEightLanes|test::eight_\w+)\(")


def main():
    nm, objects = sys.argv[1], sys.argv[2:]
    checked, bad = 0, []
    for path in objects:
        eight_lanes = os.path.basename(path).endswith(EIGHT_LANE_SOURCES)
        checked += eight_lanes
        out = subprocess.run([nm, "-C", "--defined-only", path], check=True, capture_output=True, text=True).stdout
        for line in out.splitlines():
            parts = line.split(" ", 2)
            if len(parts) < 3 or parts[1] not in ("T", "W"):
                continue
            name = parts[2]
            of_lanes = "__vector(" in name
            if eight_lanes and not (of_lanes or ENTRY_POINTS.match(name)):
                bad.append(f"{path}: defines {name} ({parts[1]}), which one-lane code could link to")
            elif not eight_lanes and of_lanes:
                bad.append(f"{path}: defines {name} ({parts[1]}) without AVX, which eight-lane code could link to")
    if checked == 0:
        print("check_symbols.py: no eight-lane object among the arguments", file=sys.stderr)
        return 1
    for message in bad:
        print(message, file=sys.stderr)
    if not bad:
        print(f"{checked} eight-lane objects define only eight-lane code, {len(objects) - checked} others none")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
