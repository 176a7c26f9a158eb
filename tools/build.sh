#!/usr/bin/env bash
# Configures and builds one of Sylva's build folders: `tools/build.sh release` (build/release) or
# `tools/build.sh asan` (build/asan, AddressSanitizer + UndefinedBehaviorSanitizer) or `tools/build.sh fuzz`
# (build/fuzz: clang-14, only the growth and scene libraries and the libFuzzer targets of tests/fuzz,
# docs/fuzzing.md). Extra arguments go to
# `cmake --build` (e.g. --target growth_tests). Warnings are errors under CI (CI=true).
set -euo pipefail
cd "$(dirname "$0")/.."

kind=${1:-release}
shift || true
case "$kind" in
  release) flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSYLVA_SANITIZE=ON) ;;
  fuzz) flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSYLVA_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14) ;;
  *) echo "build.sh: unknown build '$kind' (release, asan or fuzz)" >&2; exit 2 ;;
esac
if [ "${CI:-}" = "true" ]; then
  flags+=(-DSYLVA_WERROR=ON)
fi
cmake -S . -B "build/$kind" -G Ninja "${flags[@]}" >/dev/null
cmake --build "build/$kind" -j"$(nproc)" "$@"
