#!/usr/bin/env bash
# `vsss replay upgrade OLD NEW` rewrites a format 1 log as format 2 and loses nothing: on the
# fixtures of the format 1.0 and 1.2 releases (tests/data/logs/), the upgraded log gives the same
# `replay info` (but for its format), the same `replay inspect` (regenerated trees included), the
# same `replay verify` verdict and the same `vsss report` tables, byte for byte, as the old log
# read by the same binary; verify passes on the upgraded 1.2 log. A damaged log and an existing
# NEW without --force are refused.
set -u
vsss=$1
data=tests/data/logs
source "$(dirname "$0")/test_helpers.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# Everything but the format, and with the wall-clock timings cut out.
info_facts() { sed -E 's/"format":"[0-9.]*",//' "$1"; }
inspect_facts() { sed -E 's/ in [0-9.]+ s,/ in T s,/' "$1"; }

# Each log is match.vsslog in a folder of its own, so that what names the log reads the same.
check_upgrade() {
  local name=$1 frame=$2 team=$3
  rm -rf "$dir/old" "$dir/new"
  mkdir "$dir/old" "$dir/new"
  cp "$data/$name.vsslog" "$dir/old/match.vsslog"
  out=$("$vsss" replay upgrade "$dir/old/match.vsslog" "$dir/new/match.vsslog") ||
    fail "upgrade $name: $out"
  echo "$out" | grep -q "(format 1\.[0-9]) -> .* (format 2\.0)" || fail "upgrade said: $out"
  for log in old new; do
    (
      cd "$dir/$log" || exit 1
      "$vsss" replay info match.vsslog --json > info.json || fail "info $log"
      info_facts info.json > info
      "$vsss" replay inspect match.vsslog --frame "$frame" --team "$team" > inspect.txt
      inspect_facts inspect.txt > inspect
      "$vsss" replay inspect match.vsslog --frame "$frame" --team "$team" --json |
        sed -E 's/"wall_s":[0-9.e+-]+//' > inspect.json
      "$vsss" replay verify match.vsslog 2>/dev/null | head -1 > verify
      "$vsss" report match.vsslog --out report >/dev/null || fail "report $log"
    ) || exit 1
  done
  grep -q '"format":"2.0"' "$dir/new/info.json" || fail "$name: not format 2.0"
  for f in info inspect inspect.json verify; do
    cmp -s "$dir/old/$f" "$dir/new/$f" ||
      fail "$name: $f differs: $(diff "$dir/old/$f" "$dir/new/$f" | head -5)"
  done
  n=0
  for t in "$dir/old/report/"*.csv; do
    cmp -s "$t" "$dir/new/report/$(basename "$t")" ||
      fail "$name: report table $(basename "$t") differs"
    n=$((n + 1))
  done
  [ "$n" -ge 20 ] || fail "$name: only $n report tables"
  # Refuses to replace what it wrote, unless told to.
  expect_exit 2 "$vsss" replay upgrade "$dir/old/match.vsslog" "$dir/new/match.vsslog"
  "$vsss" replay upgrade "$dir/old/match.vsslog" "$dir/new/match.vsslog" --force >/dev/null ||
    fail "--force"
}

check_upgrade format_1_2 568 blue
# The format 1.2 release's strategy is today's: its upgraded log verifies.
out=$("$vsss" replay verify "$dir/new/match.vsslog" 2>/dev/null) ||
  fail "verify of the upgraded log: $out"
echo "$out" | grep -q "^ok: 1440 frames checked" || fail "verify: $out"
check_upgrade format_1_0 900 yellow

# A damaged log is refused, not rewritten short.
cp "$data/format_1_2.vsslog" "$dir/old.vsslog"
head -c 600000 "$dir/old.vsslog" > "$dir/cut.vsslog"
expect_exit 2 "$vsss" replay upgrade "$dir/cut.vsslog" "$dir/new.vsslog"
echo "$err" | grep -q "is damaged" || fail "damaged log: $err"
[ ! -e "$dir/new.vsslog" ] || fail "a refused upgrade left a log"
echo "ok: format 1.0 and 1.2 logs upgrade to 2.0 with the same answers"
