#!/usr/bin/env bash
# Install the Debian packages the tests and benchmarks need: host C/C++
# compilers, the Cortex-M (bare metal) and ARM Linux cross toolchains,
# qemu-user, valgrind and Eigen. (cmake, ninja and the ziglang clang come from
# the Python test extra; see the README's "What the tests need".) Idempotent: installs only what is missing and
# runs `apt-get update` only then. No-op without apt-get (non-Debian hosts).
set -euo pipefail

packages=(
  gcc g++ clang make
  gcc-arm-none-eabi libnewlib-arm-none-eabi
  gcc-arm-linux-gnueabihf libc6-dev-armhf-cross qemu-user
  valgrind libeigen3-dev
)

if ! command -v apt-get >/dev/null 2>&1; then
  echo "install-debian-packages: no apt-get, skipping" >&2
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

apt=(env DEBIAN_FRONTEND=noninteractive apt-get)
[ "$(id -u)" -eq 0 ] || apt=(sudo "${apt[@]}")
echo "install-debian-packages: installing ${missing[*]}" >&2
"${apt[@]}" update -qq
"${apt[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
