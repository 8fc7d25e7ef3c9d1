#!/usr/bin/env bash
# Makes the Python venv with Open3D, the TSDF benchmark's peer, in the folder given, once;
# prints the venv's python. Open3D's wheel is large (400 MB): it has a venv of its own.
set -euo pipefail
venv=${1:?usage: make_open3d_venv.sh FOLDER}
if [[ ! -x "$venv/bin/python" ]] || ! "$venv/bin/python" -c "import open3d" 2>/dev/null; then
  python3 -m venv "$venv" >&2
  "$venv/bin/pip" install --quiet --disable-pip-version-check open3d==0.20.0 >&2
fi
echo "$venv/bin/python"
