#!/usr/bin/env bash
# The README's pictures of the report pages: a run's and a batch's report.html rendered in
# headless Chromium (Debian's chromium package; not needed by make run or make test).
#   tools/report_screenshots.sh RUN_DIR BATCH_DIR     -> docs/img/run_report.png, batch_report.png
set -euo pipefail
run_dir=$(realpath "$1"); batch_dir=$(realpath "$2")
command -v chromium >/dev/null || { echo "needs chromium (apt-get install chromium)" >&2; exit 2; }
shot() {   # page, picture
  local profile; profile=$(mktemp -d)
  # no background networking: the machine's closed network refuses it, and the page needs none
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --hide-scrollbars --window-size=1100,2000 \
    --screenshot="$2" "file://$1" >/dev/null 2>&1
  rm -rf "$profile"
}
shot "$run_dir/report.html" docs/img/run_report.png
shot "$batch_dir/report.html" docs/img/batch_report.png
