#!/usr/bin/env bash
# A match log of format 1.0, written by the release before format 1.1 (commit d932346, 30 s of
# vsss against chaser, seed 8, with a goal and two fouls), still reads exactly as it did: the
# same `replay info --json`, the same `replay inspect` text, `replay verify` passes, and
# `vsss report` writes the same 20 CSV tables byte for byte (tests/data/logs/).
set -u
vsss=$1
data=tests/data/logs
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cp "$data/format_1_0.vsslog" "$dir/"
cd "$dir"

"$vsss" replay info format_1_0.vsslog --json > info.json || fail "info"
diff "$OLDPWD/$data/format_1_0_info.json" info.json || fail "info --json differs from the release's"

"$vsss" replay inspect format_1_0.vsslog --frame 900 | sed 's/ in [0-9.]* s/ in X s/' > inspect.txt
sed 's/ in [0-9.]* s/ in X s/' "$OLDPWD/$data/format_1_0_inspect_900.txt" > expected.txt
diff expected.txt inspect.txt || fail "inspect --frame 900 differs from the release's"

out=$("$vsss" replay verify format_1_0.vsslog 2>/dev/null) || fail "verify: $out"
echo "$out" | grep -q "ok: 1800 frames checked" || fail "verify output: $out"

"$vsss" report format_1_0.vsslog --out report >/dev/null || fail "report"
n=0
for expected in "$OLDPWD/$data/format_1_0_report/"*.csv; do
  cmp -s "$expected" "report/$(basename "$expected")" ||
    fail "report table $(basename "$expected") differs from the release's"
  n=$((n + 1))
done
[ "$n" -eq 20 ] || fail "expected 20 tables, compared $n"
echo "ok: format 1.0 log reads as the release read it ($n tables)"
