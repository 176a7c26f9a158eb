#!/usr/bin/env bash
# Set-up command 2: installs everything Sylva needs (Debian 12, as root), builds it, and runs every test:
# the unit and command tests (release build), the unit tests again under AddressSanitizer and
# UndefinedBehaviorSanitizer, the scene checks and the README's examples, then a short run of every fuzz
# target (docs/fuzzing.md). Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)

tools/install_deps.sh

echo "== release build"
tools/build.sh release
echo "== release tests"
ctest --test-dir build/release --output-on-failure -j"$(nproc)"

echo "== sanitizer build (ASan + UBSan)"
tools/build.sh asan
echo "== sanitizer tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j"$(nproc)" -LE no-sanitizer

echo "== fuzz build (clang-14, libFuzzer + ASan + UBSan)"
tools/build.sh fuzz
echo "== fuzz run (15 s per target)"
for target in scene_fuzz species_fuzz script_fuzz edit_fuzz; do
  tools/fuzz.sh "$target" 15
done

echo "== all tests passed in $(( $(date +%s) - start )) s"
