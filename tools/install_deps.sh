#!/usr/bin/env bash
# Installs the Debian 12 packages Sylva builds and tests with. Idempotent and non-interactive:
# packages already installed are skipped, and apt is only touched when something is missing.
# Run as root (CI and a fresh machine are root); otherwise it prints what is missing and fails.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libglm-dev libtbb-dev nlohmann-json3-dev libstb-dev libmeshoptimizer-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libglfw3-dev glslang-tools glslang-dev libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  libtinygltf-dev libimgui-dev
  xvfb xauth xdotool x11-apps x11-utils imagemagick jq
  # The fuzz build (docs/fuzzing.md): clang with libFuzzer and the sanitizer runtimes (libclang-rt-14-dev,
  # only recommended by clang-14, so named here), and llvm-symbolizer (llvm-14) for readable reports.
  clang-14 libclang-rt-14-dev llvm-14
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -ne 0 ]; then
  echo "install_deps: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: missing packages and not root; run as root or install: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The Khronos glTF validator for the export tests, pinned by its committed lock file. This image ships
# NodeSource's node with npm (Debian's nodejs/npm packages conflict with it); only a machine without
# node gets Debian's.
cd "$(dirname "$0")/.."
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: node and npm are missing and not root; install nodejs and npm" >&2
    exit 1
  fi
  echo "install_deps: installing nodejs npm" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
fi
if [ ! -f tests/export/gltf-validator/node_modules/gltf-validator/package.json ]; then
  echo "install_deps: installing gltf-validator (npm ci)" >&2
  npm ci --prefix tests/export/gltf-validator --no-audit --no-fund --loglevel=error >/dev/null
fi
