# Sourced by the command tests (tests/cli, tests/export): a scratch folder and a tally of checks.
#   check NAME EXPECTED_RC CMD...   runs CMD with its stdout in $tmp/out and stderr in $tmp/err and
#                                   passes when it exits EXPECTED_RC (else shows both)
#   expect NAME CONDITION-CMD...    passes when CONDITION-CMD succeeds (its stdout is dropped)
#   finish LABEL                    prints the tally; its status is the script's verdict
# $tmp is removed on exit, read-only folders in it included.
failures=0
passes=0
tmp=$(mktemp -d)
trap 'chmod -R u+w "$tmp" 2>/dev/null; rm -rf "$tmp"' EXIT

check() {
  local name=$1 expected=$2
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  if [ "$rc" -ne "$expected" ]; then
    echo "FAIL $name: exit $rc, expected $expected"; sed 's/^/  | /' "$tmp/out" "$tmp/err" | head -20
    failures=$((failures + 1))
  else
    passes=$((passes + 1))
  fi
}

expect() {
  local name=$1
  shift
  if "$@" >/dev/null; then passes=$((passes + 1)); else echo "FAIL $name"; failures=$((failures + 1)); fi
}

finish() {
  echo "$1: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
