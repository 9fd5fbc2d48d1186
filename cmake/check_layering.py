#!/usr/bin/env python3
"""Holds renderer/'s #include lines to the module graph of cmake/versor_modules.cmake.

Usage: check_layering.py RENDERER_DIR MODULE=USED,USED ...  (one argument per module, in the
graph's order; CMake passes them from the one declaration). Fails, naming file:line and the
arrow, for an #include "renderer/<other>/..." in a module that does not use <other>, for an
include of tools/ from the library, and for a folder of renderer/ that is no module. Also fails
for a module declared to use another whose headers it never includes, so the declaration stays
what the code does, and for a declaration in which a module uses one that is not before it.
Exit 0 when all is well, 1 otherwise, 2 for a bad command line.
"""
import re
import sys
from pathlib import Path

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](renderer|tools)/([^">]+)[">]')
SOURCE_SUFFIXES = {".h", ".cpp", ".in"}
DECLARATION = "cmake/versor_modules.cmake"


def parse_graph(arguments):
    graph = {}
    for argument in arguments:
        name, _, used = argument.partition("=")
        graph[name] = [u for u in used.split(",") if u]
    return graph


def check(root, graph):
    problems = []
    below = set()
    for module, allowed in graph.items():
        for used in allowed:
            if used not in below:
                problems.append(f"{DECLARATION}: {module} uses {used}, which is not below it")
        below.add(module)
    used_in_code = {module: set() for module in graph}
    for folder in sorted(p for p in root.iterdir() if p.is_dir()):
        if folder.name not in graph:
            problems.append(f"{folder}: a folder of renderer/ that is no module of {DECLARATION}")
    for module, allowed in graph.items():
        folder = root / module
        if not folder.is_dir():
            problems.append(f"{folder}: the module {module} of {DECLARATION} has no folder")
            continue
        for path in sorted(p for p in folder.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file()):
            text = path.read_text(encoding="utf-8", errors="replace")
            for number, line in enumerate(text.splitlines(), start=1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                top, rest = match.groups()
                other = rest.split("/")[0]
                where = f"{path}:{number}"
                if top == "tools":
                    problems.append(f"{where}: {module} -> tools/{rest}: the library may not include the tools")
                elif other == module:
                    continue
                elif other not in graph:
                    problems.append(f"{where}: {module} -> {other}: renderer/{other} is no module of {DECLARATION}")
                elif other not in allowed:
                    problems.append(f"{where}: {module} -> {other}: {module} may include only "
                                    f"{', '.join(allowed) or 'nothing'} ({DECLARATION}); move the piece it needs "
                                    f"down, or declare the arrow if {other} is below {module}")
                else:
                    used_in_code[module].add(other)
    for module, allowed in graph.items():
        for used in allowed:
            if (root / module).is_dir() and used not in used_in_code[module]:
                problems.append(f"{root / module}: {module} is declared to use {used} in {DECLARATION} but includes "
                                f"none of its headers; remove {used} from its list")
    return problems


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = Path(argv[1])
    graph = parse_graph(argv[2:])
    problems = check(root, graph)
    for problem in problems:
        print(f"layering: {problem}", file=sys.stderr)
    if problems:
        print(f"layering: {len(problems)} problem{'s' if len(problems) != 1 else ''}", file=sys.stderr)
        return 1
    print(f"layering: {len(graph)} modules, every include follows {DECLARATION}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
