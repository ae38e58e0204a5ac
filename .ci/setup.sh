# Shared by .ci/demo and .ci/test (sourced): install what is missing, then configure and build.
set -euo pipefail

AEROFORM_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
AEROFORM_PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev libsundials-dev libpng-dev libdeflate-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfreetype-dev libboost-dev
  python3-glad                               # generates the GL loader at build time
  libegl-dev libegl-mesa0 libgl1-mesa-dri    # the EGL back end and Mesa's llvmpipe behind it
  libosmesa6-dev                             # the OSMesa back end (Mesa before 25.1)
  libgtest-dev libbenchmark-dev
  ffmpeg                                     # --video, and its test
  dpkg-dev debootstrap                       # the Debian package's Depends, and its fresh-system test
  python3-dev pybind11-dev python3-numpy     # the Python module
  python3-pytest python3-pil                 # its tests (PIL reads the PNG frames they compare)
  python3-matplotlib                         # and its examples' plots
  chromium                                   # the review pages' browser tests (tests/review/)
  clang libclang-rt-14-dev                   # the sanitized tree (.ci/test): clang and its sanitizers' runtime
  universal-ctags                            # function extents for the function-length check (tests/docs/)
)
# node and npm for those tests (puppeteer-core from npm): Debian's, unless the machine has its own
command -v node >/dev/null || AEROFORM_PACKAGES+=(nodejs)
command -v npm >/dev/null || AEROFORM_PACKAGES+=(npm)

# Installs the Debian packages that are not installed yet (as root, or with sudo).
aeroform_install_missing() {
  local missing=()
  for p in "${AEROFORM_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "aeroform: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo="sudo"
  fi
  echo "aeroform: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Configures and builds into $1 with the remaining arguments passed to cmake.
# The Python module is built and tested with Debian's interpreter: python3 on the PATH may be
# another one (pyenv) without numpy.
AEROFORM_PYTHON3=/usr/bin/python3
aeroform_build() {
  local dir="$1"; shift
  echo "aeroform: configuring $dir; the Python module, where it is on, for $AEROFORM_PYTHON3 ($("$AEROFORM_PYTHON3" --version 2>&1))"
  cmake -S "$AEROFORM_ROOT" -B "$AEROFORM_ROOT/$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DPython3_EXECUTABLE="$AEROFORM_PYTHON3" "$@" >/dev/null
  cmake --build "$AEROFORM_ROOT/$dir" -j "$(nproc)"
}
