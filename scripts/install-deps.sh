#!/usr/bin/env bash
# Installs every Debian 12 package vksim needs to build, test and run (one apt-get install).
# Skips apt entirely when all of them are already installed, so CI and offline machines that
# were provisioned once do not need the network. Uses sudo only when not already root.
#   scripts/install-deps.sh
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config python3 git
  spirv-headers spirv-tools spirv-cross libspirv-cross-c-shared-dev glslang-tools glslang-dev
  libvulkan-dev vulkan-tools vulkan-validationlayers mesa-vulkan-drivers
  libtbb-dev libgtest-dev libgmock-dev libbenchmark-dev libstb-dev
  libcli11-dev nlohmann-json3-dev libmpfr-dev libastcenc-dev libsquish-dev
  clang clang-format
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then
  sudo=(sudo)
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# A fresh image has no package lists; update them before the single install.
"${sudo[@]}" apt-get update -q
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
  "${packages[@]}"
