#!/usr/bin/env bash
# Runs a command that must fail cleanly: the exit code must be EXPECTED, standard error exactly one line
# containing SUBSTRING, and no crash (a signal gives 128+N and fails the test).
# Usage: expect_failure.sh EXPECTED SUBSTRING COMMAND [ARGS...]
set -u
expected="$1" substring="$2"
shift 2
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$@" >/dev/null 2>"$err"
code=$?
lines=$(grep -c '' "$err")
if [ "$code" -ne "$expected" ]; then
  echo "FAIL: exit code $code, expected $expected: $*"; cat "$err"; exit 1
fi
if [ "$lines" -ne 1 ]; then
  echo "FAIL: expected one line on stderr, got $lines: $*"; cat "$err"; exit 1
fi
if ! grep -qF -- "$substring" "$err"; then
  echo "FAIL: stderr lacks '$substring': $*"; cat "$err"; exit 1
fi
echo "ok: exit $code: $(cat "$err")"
