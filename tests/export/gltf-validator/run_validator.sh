#!/usr/bin/env bash
# Usage: run_validator.sh [--expect-invalid] DIR — runs validate.mjs (the Khronos glTF validator) on every
# .glb and .gltf file in DIR. Exit 77 (CTest's skip code) only when node is not installed at all; a
# missing npm install is a failure with the command that fixes it.
set -uo pipefail
here=$(cd "${BASH_SOURCE[0]%/*}" && pwd)
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: node is not installed (tools/install_deps.sh installs it)"
  exit 77
fi
if [ ! -f "$here/node_modules/gltf-validator/package.json" ]; then
  echo "FAIL: gltf-validator is not installed; run: npm ci --prefix tests/export/gltf-validator --no-audit --no-fund"
  exit 1
fi
exec node "$here/validate.mjs" "$@"
