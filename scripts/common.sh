# Sourced by scripts/main-job and scripts/test: install what is missing,
# configure once, build incrementally.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# Everything litbench builds and runs with, as Debian 12 packages.
PACKAGES="cmake g++ make pkg-config libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libepoxy-dev \
libglfw3-dev libglm-dev libopenimageio-dev openimageio-tools libbenchmark-dev libbenchmark-tools \
libgtest-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libfmt-dev libtinyobjloader-dev \
glslang-tools python3 python3-matplotlib python3-scipy xvfb xauth chromium"

install_missing_packages() {
    local missing=()
    for p in $PACKAGES; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "litbench needs these Debian packages: ${missing[*]}" >&2
        echo "run as root, or install them with:" >&2
        echo "  apt-get install -y $PACKAGES" >&2
        exit 2
    fi
    echo "installing: ${missing[*]}"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q $PACKAGES
}

build() {
    [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
    cmake --build build -j"$(nproc)"
}
