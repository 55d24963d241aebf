#!/usr/bin/env bash
# Build an interface package (ament_cmake + rosidl) and install it into the venv
# (docs/setup.md): tools/build_msgs.sh VENV [PACKAGE_DIR]  (default fspk_msgs).
# A package the environment already provides (a system ROS install) is left alone, but
# fspk_msgs, which is always built.
set -euo pipefail
venv=$(cd "$1" && pwd)
src=$(cd "${2:-$(dirname "$0")/../fspk_msgs}" && pwd)
pkg=$(basename "$src")
if [ "$pkg" != fspk_msgs ] && "$venv/bin/python" -c "import $pkg.msg" 2>/dev/null; then
  echo "$pkg: provided by the environment, not built"
  exit 0
fi
build="$venv/.fspk/build/$pkg"
command -v cmake >/dev/null || "$venv/bin/python" -m pip install -q cmake
mkdir -p "$build"
export CMAKE_PREFIX_PATH="$venv" AMENT_PREFIX_PATH="$venv" PATH="$venv/bin:$PATH"
cmake -S "$src" -B "$build" -DCMAKE_INSTALL_PREFIX="$venv" \
  -DPython3_EXECUTABLE="$venv/bin/python" -DBUILD_TESTING=OFF \
  -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 \
  || { tail -n 40 "$build/configure.log"; exit 1; }
cmake --build "$build" -j 2 > "$build/build.log" 2>&1 || { tail -n 40 "$build/build.log"; exit 1; }
cmake --install "$build" > "$build/install.log" 2>&1 || { tail -n 40 "$build/install.log"; exit 1; }
"$venv/bin/python" -c "import $pkg.msg; print('$pkg built into', '$venv')"
