#!/usr/bin/env bash
# Create the virtual environment and install what hitmem needs: system libraries first (via apt-get when root),
# then torch's CPU build, then the package with its test tools and Ray (the optional `hitmem run --executor ray`,
# installed so that its tests run). Re-running is cheap: make calls this only when pyproject.toml or this script
# changed.
set -euo pipefail
VENV=${1:-.venv}
PYTHON=${PYTHON:-python3}
TORCH_SPEC=${TORCH_SPEC:-torch==2.13.0}   # the CPU wheel; override to pin another build

need=()
have_lib() { ldconfig -p 2>/dev/null | grep -q "$1"; }
have_lib "libusb-1.0.so.0" || need+=(libusb-1.0-0)          # open3d imports it
have_lib "libOSMesa.so" || need+=(libosmesa6)               # software GL fallback
have_lib "libEGL.so.1" || need+=(libegl1)                   # EGL loader
have_lib "libEGL_mesa.so.0" || need+=(libegl-mesa0 libgl1-mesa-dri)  # Mesa's EGL on a CPU
if [ ${#need[@]} -gt 0 ]; then
  if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null; then
    echo "setup: installing system packages: ${need[*]}"
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
  else
    echo "setup: missing system packages: ${need[*]}" >&2
    echo "setup: install them (e.g. sudo apt-get install ${need[*]}) and run make setup again" >&2
    exit 1
  fi
fi

if [ ! -x "$VENV/bin/python" ]; then
  echo "setup: creating $VENV"
  "$PYTHON" -m venv "$VENV"
fi
PIP=("$VENV/bin/python" -m pip install -q --disable-pip-version-check)
echo "setup: installing $TORCH_SPEC (CPU build)"
"${PIP[@]}" "$TORCH_SPEC"
echo "setup: installing hitmem_cli and its dependencies (with the dev and ray extras)"
"${PIP[@]}" -e ".[dev,ray]"
"$VENV/bin/python" -c "import mujoco, open3d, trimesh, torch; print('setup: ok, mujoco', mujoco.__version__, '| torch', torch.__version__)"
