#!/usr/bin/env python3
"""Tests of cmake/check_layering.py on small made-up trees: a layering that holds passes, and
each kind of bad arrow fails naming the file, the line and the arrow."""
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

CHECKER = Path(__file__).resolve().parents[2] / "cmake" / "check_layering.py"
GRAPH = ["low=", "mid=low", "side=low", "high=low,mid"]


class CheckLayering(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.root = Path(self.folder.name) / "renderer"
        self.write("low/base.h", "#pragma once\n#include <vector>\n")
        self.write("mid/middle.h", '#pragma once\n#include "renderer/low/base.h"\n')
        self.write("side/other.h", '#pragma once\n#include "renderer/low/base.h"\n')
        self.write("high/top.cpp", '#include "renderer/high/top.h"\n#include "renderer/low/base.h"\n'
                                   '#include "renderer/mid/middle.h"\n')
        self.write("high/top.h", "#pragma once\n")

    def tearDown(self):
        self.folder.cleanup()

    def write(self, name, text):
        path = self.root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)

    def run_checker(self, graph=GRAPH):
        return subprocess.run([sys.executable, str(CHECKER), str(self.root)] + graph, capture_output=True, text=True)

    def expect_failure(self, *fragments):
        result = self.run_checker()
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)

    def test_a_layering_that_holds_passes(self):
        result = self.run_checker()
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("4 modules", result.stdout)

    def test_a_sideways_include_fails_naming_file_line_and_arrow(self):
        self.write("high/top.cpp", '#include "renderer/low/base.h"\n#include "renderer/mid/middle.h"\n'
                                   '  #  include "renderer/side/other.h"\n')
        self.expect_failure(str(self.root / "high/top.cpp") + ":3: high -> side: high may include only low, mid")

    def test_an_upward_include_fails(self):
        self.write("low/base.h", '#pragma once\n#include <renderer/high/top.h>\n')
        self.expect_failure(str(self.root / "low/base.h") + ":2: low -> high: low may include only nothing")

    def test_an_include_of_a_module_below_the_used_ones_fails(self):
        # mid's headers include low's, but mid does not declare side: transitively reachable is not enough.
        self.write("mid/middle.cpp", '#include "renderer/side/other.h"\n')
        self.expect_failure("mid -> side")

    def test_the_library_may_not_include_the_tools(self):
        self.write("mid/middle.cpp", '#include "renderer/low/base.h"\n#include "tools/render_command.h"\n')
        self.expect_failure(str(self.root / "mid/middle.cpp") + ":2: mid -> tools/render_command.h")

    def test_a_declared_module_never_included_fails(self):
        self.write("high/top.cpp", '#include "renderer/low/base.h"\n')
        self.expect_failure("high is declared to use mid", "remove mid from its list")

    def test_a_folder_that_is_no_module_fails(self):
        self.write("stray/thing.h", "#pragma once\n")
        self.expect_failure(str(self.root / "stray") + ": a folder of renderer/ that is no module")

    def test_an_include_of_an_unknown_module_fails(self):
        self.write("mid/middle.cpp", '#include "renderer/low/base.h"\n#include "renderer/nowhere/x.h"\n')
        self.expect_failure("mid -> nowhere: renderer/nowhere is no module")

    def test_a_declaration_that_uses_a_module_above_fails(self):
        result = self.run_checker(["low=high", "mid=low", "side=low", "high=low,mid"])
        self.assertEqual(result.returncode, 1)
        self.assertIn("low uses high, which is not below it", result.stderr)

    def test_commented_out_includes_are_ignored(self):
        self.write("mid/middle.cpp", '// #include "renderer/side/other.h"\n')
        self.assertEqual(self.run_checker().returncode, 0)


if __name__ == "__main__":
    unittest.main()
