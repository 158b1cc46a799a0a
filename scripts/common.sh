# Sourced by scripts/main-job and scripts/test: install what is missing (as
# root only), then configure and build as the user who owns the clone.
set -euo pipefail
SCRIPT="$(cd "$(dirname "$0")" && pwd)/$(basename "$0")"  # the calling script, for the re-run under sudo
cd "$(dirname "${BASH_SOURCE[0]}")/.."

# What the main job builds and runs with, as Debian 12 packages (docs/setup.md
# gives Ubuntu's and Fedora's names). glslang-tools is here, not among the
# tests' packages, because glslang's CMake export imports its two programs and
# configure stops without them; scripts/fresh-debian-check proves the list on
# a brand-new root filesystem. fonts-dejavu-core labels the heatmaps' colour
# bars (compare/heatmap.cpp).
MAIN_PACKAGES="cmake g++ make pkg-config libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libepoxy-dev \
libglfw3-dev libglm-dev libopenimageio-dev libbenchmark-dev libtomlplusplus-dev nlohmann-json3-dev \
libcli11-dev libfmt-dev libtinyobjloader-dev python3 python3-matplotlib glslang-dev glslang-tools spirv-tools \
fonts-dejavu-core libsqlite3-dev"
# What the tests need besides. The one browser test (report_test.cpp) skips
# without chromium, so it is not here; CI (scripts/fresh-debian-check) installs
# it and makes it count.
TEST_PACKAGES="$MAIN_PACKAGES libgtest-dev openimageio-tools libbenchmark-tools python3-scipy xvfb xauth"

# install_missing PACKAGES...: as root, apt-get installs what is missing; as
# anyone else, prints the one line to run as root and exits 2.
install_missing() {
    local missing=()
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    if [ "$(id -u)" -ne 0 ]; then
        echo "litbench needs these Debian packages: ${missing[*]}" >&2
        echo "install them as root (e.g. with sudo), then run $0 again:" >&2
        echo "  apt-get install -y ${missing[*]}" >&2
        exit 2
    fi
    echo "installing: ${missing[*]}"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
}

# Under sudo, everything after the install runs as the invoking user, so the
# clone gets no root-owned build/ or results/ (and earlier ones are given back).
continue_as_invoking_user() {
    if [ "$(id -u)" -eq 0 ] && [ -n "${SUDO_USER:-}" ] && [ "$SUDO_USER" != root ]; then
        for owned in build results; do
            [ -e "$owned" ] && chown -R "$SUDO_UID:$SUDO_GID" "$owned"
        done
        exec runuser -u "$SUDO_USER" -- "$SCRIPT" "$@"  # util-linux: root only, no sudoers rules involved
    fi
}

# configure TESTING: ON builds the tests too. Configuring again is cheap and
# picks up packages installed since.
configure() {
    mkdir -p build
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING="$1" > build/configure.log 2>&1 \
        || { cat build/configure.log >&2; exit 1; }
}
