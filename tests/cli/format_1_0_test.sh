#!/usr/bin/env bash
# A match log of format 1.0, written by the release before format 1.1 (commit d932346, 30 s of
# vsss against chaser, seed 8, with a goal and two fouls), still reads exactly as it did: the
# same `replay info --json`, the same recorded part of `replay inspect`, and `vsss report`
# writes the same 20 CSV tables byte for byte (tests/data/logs/). What re-executes today's
# strategy on it (`verify`, the regenerated RRT trees of inspect) may differ from the release,
# whose strategy was another: verify must then name the first divergence, not fail otherwise.
set -u
vsss=$1
data=tests/data/logs
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
source "$(dirname "$0")/test_helpers.sh"
cp "$data/format_1_0.vsslog" "$dir/"
cd "$dir"

"$vsss" replay info format_1_0.vsslog --json > info.json || fail "info"
diff "$OLDPWD/$data/format_1_0_info.json" info.json || fail "info --json differs from the release's"

"$vsss" replay inspect format_1_0.vsslog --frame 900 > inspect.txt
recorded inspect.txt > got.txt
recorded "$OLDPWD/$data/format_1_0_inspect_900.txt" > expected.txt
diff expected.txt got.txt || fail "inspect --frame 900: the recorded facts differ from the release's"

out=$("$vsss" replay verify format_1_0.vsslog 2>/dev/null)
rc=$?
case $rc in
  0) echo "$out" | grep -q "ok: 1800 frames checked" || fail "verify output: $out" ;;
  1) echo "$out" | grep -q "^DIVERGES at frame [0-9]*: team yellow" || fail "verify output: $out" ;;
  *) fail "verify exited $rc: $out" ;;
esac

"$vsss" report format_1_0.vsslog --out report >/dev/null || fail "report"
same_tables "$OLDPWD/$data/format_1_0_report" report 20
echo "ok: format 1.0 log reads as the release read it (20 tables)"
