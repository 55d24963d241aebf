"""Point the ROS wheels' exported CMake targets at this interpreter.

The wheels were built on a machine whose Python lived in /opt/python/cp3XX-cp3XX; their
CMake export files name that include dir and numpy's, and CMake's generate step then fails
with "includes non-existent path" (docs/setup.md, pitfall 1). Idempotent.
"""
import pathlib
import re
import sys
import sysconfig

import numpy

prefix = pathlib.Path(sys.prefix)
py_include = sysconfig.get_paths()["include"]
np_include = numpy.get_include()
build_python = re.compile(r"/opt/python/cp3\d+-cp3\d+/include/python3\.\d+")
build_numpy = re.compile(
    r"/opt/python/cp3\d+-cp3\d+/lib/python3\.\d+/site-packages/numpy/(_core|core)/include")

changed = 0
for path in (prefix / "share").glob("*/cmake/*.cmake"):
    text = path.read_text()
    new = build_numpy.sub(np_include, build_python.sub(py_include, text))
    if new != text:
        path.write_text(new)
        changed += 1
print(f"fix_ros_cmake: {changed} CMake file(s) rewritten")
