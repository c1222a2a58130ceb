#!/usr/bin/env bash
# `vsss replay` end to end on a short simulated match: info shows the log's contents, verify
# passes and then names the frame of a tampered referee command, diff finds nothing with the
# recorded configuration and frames with a changed tree parameter or tree file, inspect
# regenerates RRT trees of the recorded sizes.
set -u
vsss=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
log=$dir/m.vsslog
"$vsss" simulate --seed 3 --duration 20 --yellow vsss --blue chaser --json --out "$log" >/dev/null || fail "simulate"

info=$("$vsss" replay info "$log" --json) || fail "info"
for key in '"frames":1200' '"kind":"vsss"' '"kind":"chaser"' '"score":{"yellow":' '"traces":{' '"referee_commands":' '"match_seed":3'; do
  echo "$info" | grep -qF "$key" || fail "info --json lacks $key: $info"
done
"$vsss" replay info "$log" | grep -q "yellow traces: 1200" || fail "info text"

out=$("$vsss" replay verify "$log" 2>&1) || fail "verify of an untouched log: $out"
echo "$out" | grep -q "ok: 1200 frames checked" || fail "verify output: $out"
echo "$out" | grep -q "times real time" || fail "verify speed: $out"

diffout=$("$vsss" replay diff "$log" --set coach.switch_margin_s=0.25) || fail "diff, same config: $diffout"
echo "$diffout" | grep -q "no differences" || fail "diff same config: $diffout"
diffout=$("$vsss" replay diff "$log" --config config) || fail "diff --config config: $diffout"
echo "$diffout" | grep -q "no differences" || fail "diff --config config: $diffout"
"$vsss" replay diff "$log" --set nodes.BallFar.distance_m=1.5 > "$dir/d.txt"
[ $? = 1 ] || fail "diff with a changed parameter should exit 1"
grep -qE "^  frames [0-9]+\.\.[0-9]+" "$dir/d.txt" || fail "diff ranges: $(cat "$dir/d.txt")"
# A modified tree file in a config directory.
cp -r config "$dir/cfg"
sed -i 's|<BallFar/>|<BallFar distance_m="1.5"/>|' "$dir/cfg/trees/goalkeeper.xml"
grep -q 'distance_m="1.5"' "$dir/cfg/trees/goalkeeper.xml" || fail "could not modify the tree file"
"$vsss" replay diff "$log" --config "$dir/cfg" --json > "$dir/d.json"
[ $? = 1 ] || fail "diff with a modified tree file should exit 1"
grep -q '"frames_different":[1-9]' "$dir/d.json" || fail "diff tree file: $(head -c 400 "$dir/d.json")"

# The last frame where the strategy grew an RRT tree, as info reports it.
frame=$(echo "$info" | sed -E 's/.*"yellow":\{"calls":[0-9]+,"trees":[0-9]+,"last_tree_frame":(-?[0-9]+).*/\1/')
[ "$frame" -gt 0 ] 2>/dev/null || fail "info reports no RRT tree: $info"
j=$("$vsss" replay inspect "$log" --frame "$frame" --team yellow --json) || fail "inspect --json at $frame"
echo "$j" | grep -qE '"tree_vertices":[1-9][0-9]*' || fail "no grown tree at frame $frame"
echo "$j" | grep -qE '"regenerated_tree":\{"vertices":[1-9]' || fail "no regenerated tree at $frame"
echo "$j" | grep -q '"matches_recorded":false' && fail "regenerated tree differs at frame $frame"
echo "$j" | grep -q '"trees_match":true' || fail "inspect --json at $frame"
echo "$j" | grep -q '"ball":\(null\|{"position_m":\[\)' || fail "inspect --json: no ball at $frame"
echo "$j" | grep -q '"events":\[' || fail "inspect --json: no events at $frame"
txt=$("$vsss" replay inspect "$log" --frame $frame --team yellow) || fail "inspect text"
echo "$txt" | grep -q "equals the recorded size" || fail "inspect text lacks the tree check"
echo "$txt" | grep -q "not ticked" || fail "inspect text lacks the tree drawing"
echo "$txt" | grep -q "of 10 ms" || fail "inspect text lacks the budget"

# step from a pipe: the commands run in order and the answers name the frames reached.
sw=$(echo "$info" | sed -E 's/.*"role_switches":\{[^}]*"yellow":([0-9]+).*/\1/')
steps=$(printf 'n\nn 9\np 4\ng 600\nt 12.5\ns\ne\ntree 0\nq\n' | "$vsss" replay step "$log") || fail "step: $steps"
for want in "frame 1 (t" "frame 10 (t" "frame 6 (t" "frame 600 (t" "frame 750 (t" "root "; do
  echo "$steps" | grep -qF "$want" || fail "step output lacks '$want': $(echo "$steps" | head -40)"
done
[ "$sw" -gt 0 ] || fail "info reports no yellow role switch: $info"
echo "$steps" | grep -q "switch: robot" || fail "step 's' shows no switch"
printf 'bogus\nq\n' | "$vsss" replay step "$log" >/dev/null && fail "step should exit 1 on a bad scripted command"

# The drawing commands, handed over to vsss-report.
"$vsss" report "$log" --out "$dir/report" > "$dir/report.txt" || fail "report: $(cat "$dir/report.txt")"
[ "$(tail -1 "$dir/report.txt")" = "$dir/report/index.html" ] || fail "report's last line: $(cat "$dir/report.txt")"
grep -q 'role_timeline.png' "$dir/report/index.html" || fail "index.html lacks the role timeline"
"$vsss" replay render "$log" --frame "$frame" --out "$dir/f.png" >/dev/null || fail "replay render"
[ "$(head -c 8 "$dir/f.png" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] || fail "render wrote no PNG"
"$vsss" replay render --help | grep -q -- "--frame" || fail "replay render --help"
"$vsss" replay render "$log" --frame 99999999 --out "$dir/g.png" 2>/dev/null && fail "render of a missing frame"

if command -v sqlite3 >/dev/null; then
  bad=$dir/bad.vsslog
  cp "$log" "$bad"
  gf=$(sqlite3 "$bad" "select frame from referee where foul='GAME_ON' and frame > 0 order by frame limit 1")
  sqlite3 "$bad" "update referee set foul='HALT' where frame=$gf"
  out=$("$vsss" replay verify "$bad" 2>&1)
  [ $? = 1 ] || fail "verify of a tampered log should exit 1: $out"
  echo "$out" | grep -q "DIVERGES at frame $gf: team yellow" || fail "verify should name frame $gf: $out"
fi
"$vsss" replay verify "$dir/none.vsslog" 2>/dev/null && fail "verify of a missing file"
echo ok
