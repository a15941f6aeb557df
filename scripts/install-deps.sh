#!/usr/bin/env bash
# Installs every build, test and run dependency of spacewalk from Debian 12 packages.
# Idempotent: packages already present are skipped. Needs root (apt-get).
set -euo pipefail

PKGS=(
  build-essential cmake pkg-config git
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libglfw3-dev libimgui-dev libepoxy-dev libstb-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgles-dev libgbm1
  xvfb xauth
  clang-14 libclang-rt-14-dev   # libFuzzer targets (./dev fuzz)
  clang-format-14               # ./dev format (checked by .ci/run)
  pybind11-dev python3-dev python3-numpy python3-pytest   # the Python module
  libspnav-dev libsdl2-dev libx11-dev   # 3D mouse (spacenavd; libspnav.a speaks X11 too), force feedback
  libteem-dev zlib1g-dev        # NRRD volumes (scalar fields)
  libtinyxml2-dev               # VTK XML meshes (.vtu, .vtp)
  python3-meshio                # round trips of the mesh formats against meshio (ctest)
  fonts-dejavu-core             # titles and labels of rendered figures
  glslang-tools                 # the shaders checked as GLSL 3.30 and GLSL ES 3.00 (WebGL2)
  doxygen graphviz              # the API reference (./dev docs)
  emscripten chromium chromium-driver python3-selenium   # the page (./dev web) and its browser tests
)
# Optional extras (MP4 export) are requested with SPACEWALK_EXTRAS=1.
if [[ "${SPACEWALK_EXTRAS:-0}" == 1 ]]; then
  PKGS+=(ffmpeg)
fi

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PKGS[@]} packages already installed"
  exit 0
fi

if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then SUDO=sudo; else
    echo "install-deps: these Debian packages are missing: ${missing[*]}" >&2
    echo "install-deps: run this script as root (or install them with apt-get) and try again." >&2
    exit 1
  fi
else
  SUDO=
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
