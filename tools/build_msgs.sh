#!/usr/bin/env bash
# Build fspk_msgs (ament_cmake + rosidl) and install it into the venv (docs/setup.md).
set -euo pipefail
venv=$(cd "$1" && pwd)
src=$(cd "$(dirname "$0")/../fspk_msgs" && pwd)
build="$venv/.fspk/build/fspk_msgs"
command -v cmake >/dev/null || "$venv/bin/python" -m pip install -q cmake
mkdir -p "$build"
export CMAKE_PREFIX_PATH="$venv" AMENT_PREFIX_PATH="$venv" PATH="$venv/bin:$PATH"
cmake -S "$src" -B "$build" -DCMAKE_INSTALL_PREFIX="$venv" \
  -DPython3_EXECUTABLE="$venv/bin/python" -DBUILD_TESTING=OFF \
  -DCMAKE_BUILD_TYPE=Release > "$build/configure.log" 2>&1 \
  || { tail -n 40 "$build/configure.log"; exit 1; }
cmake --build "$build" -j 2 > "$build/build.log" 2>&1 || { tail -n 40 "$build/build.log"; exit 1; }
cmake --install "$build" > "$build/install.log" 2>&1 || { tail -n 40 "$build/install.log"; exit 1; }
"$venv/bin/python" -c "import fspk_msgs.msg, fspk_msgs.srv; print('fspk_msgs built into', '$venv')"
