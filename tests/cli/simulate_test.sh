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
           '"jams":{"count":' '"per_robot":[{"robot":0,"seen_s":' '"stuck_pct":null,"wall_pct":' \
           '"tick_ms":{"yellow":{"median":' '"roles":{"yellow":{"switches":'; do
  echo "$a" | grep -qF "$key" || { echo "missing $key in $a"; exit 1; }
done
# Each robot's figures, three a team, and the team's mean is theirs.
python3 - "$a" <<'PY' || exit 1
import json, sys
q = json.loads(sys.argv[1])["quality"]
for team in ("yellow", "blue"):
    robots = q[team]["per_robot"]
    assert [r["robot"] for r in robots] == [0, 1, 2], robots
    mean = sum(r["reversals_per_min"] for r in robots) / 3
    assert abs(mean - q[team]["reversals_per_min"]["mean"]) < 1e-9, (team, mean)
stuck = [r["stuck_pct"] for r in q["yellow"]["per_robot"]]
assert abs(max(stuck) - q["yellow"]["stuck_pct"]["max"]) < 1e-9, stuck
PY
hash_of() { echo "$1" | sed -E 's/.*"final_state_hash":([0-9]+).*/\1/'; }
[ "$(hash_of "$a")" = "$(hash_of "$b")" ] || { echo "same seed, different matches"; exit 1; }
[ -s "$dir/a.vsslog" ] || { echo "no log written"; exit 1; }
# The text summary: a quality line per team.
text=$("$vsss" simulate --seed 5 --duration 20 --out "$dir/t.vsslog") || exit 1
for line in 'quality yellow: reversals' 'quality blue: reversals' 'stuck n/a (no traces)' \
            'role switches yellow: ' 'tick yellow: median '; do
  echo "$text" | grep -qF "$line" || { echo "missing '$line' in: $text"; exit 1; }
done
if command -v sqlite3 >/dev/null; then
  frames=$(sqlite3 "$dir/a.vsslog" "select count(*) from frames")
  [ "$frames" = 1200 ] || { echo "log holds $frames frames, not 1200"; exit 1; }
fi
# The change of ends at half time: on by default (the rules), recorded in the teams rows; with
# --no-side-swap both halves are played on the first half's ends, another match.
n=$("$vsss" simulate --seed 5 --duration 20 --yellow vsss --blue chaser --no-side-swap --json --out "$dir/n.vsslog") || { echo "--no-side-swap failed"; exit 1; }
[ "$(hash_of "$n")" != "$(hash_of "$a")" ] || { echo "--no-side-swap gave the same match"; exit 1; }
if command -v sqlite3 >/dev/null; then
  swaps=$(sqlite3 "$dir/a.vsslog" "select group_concat(swaps_sides_at_half) from teams")
  [ "$swaps" = "1,1" ] || { echo "the swap is not recorded: teams.swaps_sides_at_half $swaps"; exit 1; }
  swaps=$(sqlite3 "$dir/n.vsslog" "select group_concat(swaps_sides_at_half) from teams")
  [ "$swaps" = "0,0" ] || { echo "--no-side-swap recorded as teams.swaps_sides_at_half $swaps"; exit 1; }
fi
"$vsss" simulate --yellow nobody --duration 1 --out "$dir/c.vsslog" 2>/dev/null && { echo "unknown team accepted"; exit 1; }
# The physics: a profile and a jitter, both in the log's metadata with the drawn values; another
# profile or jitter gives another match; an unknown profile or a bad latency is an error that says
# what is wrong.
l=$("$vsss" simulate --seed 5 --duration 20 --physics legacy --json --out "$dir/l.vsslog") || { echo "legacy failed"; exit 1; }
j=$("$vsss" simulate --seed 5 --duration 20 --physics-jitter 1 --noise latency=4 --json --out "$dir/j.vsslog") || { echo "jitter failed"; exit 1; }
[ "$(hash_of "$l")" != "$(hash_of "$a")" ] || { echo "the legacy physics gave the same match"; exit 1; }
[ "$(hash_of "$j")" != "$(hash_of "$a")" ] || { echo "the jittered physics gave the same match"; exit 1; }
if command -v sqlite3 >/dev/null; then
  meta=$(sqlite3 "$dir/j.vsslog" "select * from meta" 2>/dev/null)
  for key in physics_profile physics_jitter physics_jitter_draw motor= braking= robot_mass= ball_rolling= ball_restitution=; do
    echo "$meta" | grep -qF "$key" || { echo "no $key in the log's metadata: $meta"; exit 1; }
  done
fi
err=$("$vsss" simulate --physics ode --duration 1 --out "$dir/d.vsslog" 2>&1) && { echo "unknown physics accepted"; exit 1; }
echo "$err" | grep -qF "unknown physics profile 'ode' (known: firasim, legacy)" || { echo "unclear error: $err"; exit 1; }
err=$("$vsss" simulate --noise latency=11 --duration 1 --out "$dir/e.vsslog" 2>&1) && { echo "latency 11 accepted"; exit 1; }
echo "$err" | grep -qF "latency=11 is not a whole number of frames in 0..10" || { echo "unclear error: $err"; exit 1; }
"$vsss" simulate --physics-jitter 5 --duration 1 --out "$dir/f.vsslog" 2>/dev/null && { echo "jitter 5 accepted"; exit 1; }
echo ok
