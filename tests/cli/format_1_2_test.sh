#!/usr/bin/env bash
# A match log of format 1.2, written by the last release of format 1 (commit 229854d, 12 s of vsss
# against vsss, seed 8, both teams traced, ends changed at half time), reads exactly as that
# release read it: the same `replay info --json`, the same recorded part of `replay inspect`, the
# same `replay verify` verdict, and `vsss report` writes the same 23 CSV tables byte for byte
# (tests/data/logs/). Regenerated RRT trees and verify re-execute today's strategy, which may
# since have changed: verify must then name the first divergence, not fail otherwise.
set -u
vsss=$1
data=tests/data/logs
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
source "$(dirname "$0")/test_helpers.sh"
cp "$data/format_1_2.vsslog" "$dir/"
cd "$dir"

"$vsss" replay info format_1_2.vsslog --json > info.json || fail "info"
diff "$OLDPWD/$data/format_1_2_info.json" info.json || fail "info --json differs from the release's"

"$vsss" replay inspect format_1_2.vsslog --frame 568 --team blue > inspect.txt ||
  fail "inspect --frame 568"
recorded inspect.txt > got.txt
recorded "$OLDPWD/$data/format_1_2_inspect_568.txt" > expected.txt
diff expected.txt got.txt || fail "inspect --frame 568: the recorded facts differ from the release's"

out=$("$vsss" replay verify format_1_2.vsslog 2>/dev/null)
rc=$?
case $rc in
  0) echo "$out" | head -1 | cmp -s - "$OLDPWD/$data/format_1_2_verify.txt" ||
       fail "verify output: $out" ;;
  1) echo "$out" | grep -q "^DIVERGES at frame [0-9]*: team " || fail "verify output: $out" ;;
  *) fail "verify exited $rc: $out" ;;
esac

"$vsss" report format_1_2.vsslog --out report >/dev/null || fail "report"
same_tables "$OLDPWD/$data/format_1_2_report" report 23
echo "ok: format 1.2 log reads as the release read it (23 tables)"
