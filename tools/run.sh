#!/usr/bin/env bash
# Set-up command 1: installs everything Sylva needs (Debian 12, as root), builds it, and runs the main
# job: sylva on the default forest (scenes/forest.json).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install_deps.sh
tools/build.sh release
exec build/release/tools/sylva "$@"
