#!/usr/bin/env python3
"""Every Studio test function is a CTest entry: tests/ui/CMakeLists.txt lists them one by one, and
a function left off that list never runs. Helpers that are not tests (a child process's body,
the documentation's screenshots) are named below."""

import pathlib
import re
import sys

NOT_TESTS = {"initTestCase", "cleanupTestCase", "init", "cleanup",
             "autosaveChildEditsAndWaits",  # the body of a child process another test starts
             "documentationScreenshots"}    # run by hand to refresh docs/images

ui = pathlib.Path(__file__).resolve().parent.parent / "ui"
source = (ui / "test_studio.cpp").read_text()
slots = source[source.index("private Q_SLOTS:"):]
functions = re.findall(r"^  void (\w+)\(\) \{", slots, re.M)
cmake = (ui / "CMakeLists.txt").read_text()
block = cmake[cmake.index("set(glint_ui_test_functions"):]
listed = set(re.findall(r"\w+", block[:block.index(")")])[1:])
missing = [f for f in functions if f not in listed and f not in NOT_TESTS]
unknown = sorted(listed - set(functions) - {"glint_ui_test_functions"})
for f in missing:
    print(f"tests/ui/test_studio.cpp: {f} is not in glint_ui_test_functions, so it never runs")
for f in unknown:
    print(f"tests/ui/CMakeLists.txt: {f} names no test function")
sys.exit(1 if missing or unknown else 0)
