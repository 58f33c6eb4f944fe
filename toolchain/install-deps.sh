#!/usr/bin/env bash
# Installs the Debian 12 packages the build needs, when any is missing.
#   install-deps.sh native   host program and native tests
#   install-deps.sh all      + sanitizer/fuzz (clang) and the SH2A toolchain sources
# As root it runs apt-get (non-interactive, one update); otherwise it prints the command.
set -euo pipefail

native=(build-essential cmake ninja-build pkg-config clang-format libcpputest-dev libbenchmark-dev libcli11-dev libfmt-dev
        libeigen3-dev nlohmann-json3-dev libusb-1.0-0-dev libprotobuf-dev protobuf-compiler zlib1g-dev libtomlplusplus-dev python3
        libcpp-httplib-dev chromium chromium-driver python3-selenium python3-pil libbullet-dev)
extra=(clang libclang-rt-14-dev binutils-sh-elf gcc-12-source newlib-source gdb-source
       libgmp-dev libmpfr-dev libmpc-dev flex bison texinfo xz-utils patch)

case "${1:-all}" in
    native) wanted=("${native[@]}") ;;
    all) wanted=("${native[@]}" "${extra[@]}") ;;
    *) echo "usage: $0 [native|all]" >&2; exit 2 ;;
esac

missing=()
for pkg in "${wanted[@]}"; do
    status=$(dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null || true)
    [[ "$status" == "installed" ]] || missing+=("$pkg")
done
(( ${#missing[@]} == 0 )) && exit 0

if [[ $(id -u) -ne 0 ]]; then
    echo "missing Debian packages: ${missing[*]}" >&2
    echo "install them with: sudo apt-get install -y ${missing[*]}" >&2
    exit 1
fi
echo "[deps] installing: ${missing[*]}" >&2
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
