#!/usr/bin/env bash
# Create the project venv from python3.11 or python3.12 (the ROS wheels exist for both).
set -euo pipefail
venv=$1
for py in "${PYTHON:-}" python3.11 python3.12 python3; do
  [ -n "$py" ] || continue
  command -v "$py" >/dev/null 2>&1 || continue
  if "$py" -c 'import sys; sys.exit(0 if sys.version_info[:2] in ((3, 11), (3, 12)) else 1)'; then
    "$py" -m venv "$venv"
    "$venv/bin/python" -m pip install -q --upgrade pip
    exit 0
  fi
done
echo "fspk needs Python 3.11 or 3.12 (python3.11 / python3.12 on PATH)" >&2
exit 1
