#!/usr/bin/env bash
# `vsss simulate` end to end: a short match writes a log that sqlite can read, and --json gives
# the documented keys (the quality figures of each team among them); the same seed gives the same
# match.
set -u
vsss=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
a=$("$vsss" simulate --seed 5 --duration 20 --yellow vsss --blue chaser --json --out "$dir/a.vsslog") || { echo "simulate failed"; exit 1; }
b=$("$vsss" simulate --seed 5 --duration 20 --yellow vsss --blue chaser --json --out "$dir/b.vsslog") || exit 1
for key in '"score":{"yellow":' '"fouls":' '"frames":1200' '"wall_s":' '"real_time_factor":' \
           '"game_on_s":' '"quality":{"yellow":{"robots":3,"reversals_per_min":{"mean":' \
           '"stuck_pct":{"mean":' '"blue":{"robots":3,' '"commanded_reversals_per_min":null' \
           '"jams":{"count":'; do
  echo "$a" | grep -qF "$key" || { echo "missing $key in $a"; exit 1; }
done
hash_of() { echo "$1" | sed -E 's/.*"final_state_hash":([0-9]+).*/\1/'; }
[ "$(hash_of "$a")" = "$(hash_of "$b")" ] || { echo "same seed, different matches"; exit 1; }
[ -s "$dir/a.vsslog" ] || { echo "no log written"; exit 1; }
# The text summary: a quality line per team.
text=$("$vsss" simulate --seed 5 --duration 20 --out "$dir/t.vsslog") || exit 1
for line in 'quality yellow: reversals' 'quality blue: reversals' 'stuck n/a (no traces)'; do
  echo "$text" | grep -qF "$line" || { echo "missing '$line' in: $text"; exit 1; }
done
if command -v sqlite3 >/dev/null; then
  frames=$(sqlite3 "$dir/a.vsslog" "select count(*) from frames")
  [ "$frames" = 1200 ] || { echo "log holds $frames frames, not 1200"; exit 1; }
fi
"$vsss" simulate --yellow nobody --duration 1 --out "$dir/c.vsslog" 2>/dev/null && { echo "unknown team accepted"; exit 1; }
echo ok
