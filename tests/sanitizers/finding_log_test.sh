#!/bin/bash
# The sanitizer build's guard (cmake/sanitizers.cmake) checked: a program with a signed overflow,
# a float-to-int overflow, a heap buffer overflow or a leak fails, and its report's summary reaches
# the finding log even when its stderr is discarded, as a shell test that expects a command to fail
# would discard it. Runs with the suite's sanitizer options, but its own finding log.
set -uo pipefail
canary=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for kind in signed-overflow float-cast-overflow heap-buffer-overflow leak; do
  log="$tmp/$kind.txt"
  VSSS_SANITIZER_FINDINGS="$log" "$canary" "$kind" >/dev/null 2>&1 && fail "$kind: exit 0"
  case $kind in
    heap-buffer-overflow) expected="AddressSanitizer: heap-buffer-overflow" ;;
    leak) expected="AddressSanitizer: 10 byte(s) leaked" ;;
    *) expected="UndefinedBehaviorSanitizer" ;;
  esac
  grep -q "finding_log_canary $kind" "$log" 2>/dev/null || fail "$kind: no command line logged"
  grep -q "SUMMARY: $expected" "$log" || fail "$kind: not logged: $(cat "$log" 2>/dev/null)"
done
VSSS_SANITIZER_FINDINGS="$tmp/none.txt" "$canary" nothing || fail "a clean run failed"
[ -e "$tmp/none.txt" ] && fail "a clean run logged: $(cat "$tmp/none.txt")"
echo "finding log: ok"
