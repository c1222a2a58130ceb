#!/usr/bin/env bash
# `vsss figure` end to end, checked with Poppler's tools (Debian poppler-utils): a PDF is one
# page of exactly the width (and height) asked, every font in it is embedded, and its text is
# searchable (the tree's node names, the timeline's axis label); a PNG has the pixels --dpi
# gives; an SVG keeps its text as <text>; a tree figure's node statuses are those of
# `replay inspect --json` at that frame; `replay render` writes SVG and PDF too. Bad input is
# refused with a message and exit 2, and leaves no file behind; an existing figure is replaced
# only with --force.
set -u
vsss=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
. "$(dirname "$0")/test_helpers.sh"

log=$dir/m.vsslog
"$vsss" simulate --seed 1 --duration 10 --yellow vsss --blue chaser --out "$log" >/dev/null ||
  fail "simulate"
# A frame where yellow's robot 1 plays assistant, after the kick-off (the log's plain columns).
frame=$(sqlite3 "$log" "SELECT t.frame FROM ticks t JOIN team_colors c ON c.team = t.team
  JOIN roles r ON r.name = 'assistant' WHERE c.color = 'yellow' AND t.frame > 300 AND
  ((t.robot0 = 1 AND t.role0 = r.role) OR (t.robot1 = 1 AND t.role1 = r.role) OR
   (t.robot2 = 1 AND t.role2 = r.role)) ORDER BY t.frame LIMIT 1")
[ -n "$frame" ] || fail "no frame with yellow's robot 1 as assistant"

# PDF: 8.5 cm = 240.945 pt wide by default; 6 cm = 170.079 pt when asked.
"$vsss" figure "$log" --frame $frame --out "$dir/field.pdf" >/dev/null || fail "field pdf"
pdfinfo "$dir/field.pdf" | grep -qE '^Pages: +1$' || fail "not one page: $(pdfinfo "$dir/field.pdf")"
pdfinfo "$dir/field.pdf" | grep -qE '^Page size: +240\.945 x [0-9.]+ pts' ||
  fail "width: $(pdfinfo "$dir/field.pdf" | grep 'Page size')"
"$vsss" figure "$log" --frame $frame --width-cm 12 --height-cm 6 --out "$dir/sized.pdf" >/dev/null ||
  fail "sized pdf"
pdfinfo "$dir/sized.pdf" | grep -qE '^Page size: +340\.157 x 170\.079 pts' ||
  fail "size: $(pdfinfo "$dir/sized.pdf" | grep 'Page size')"
# Every font embedded: pdffonts' "emb" column (after name, type and encoding) says yes.
fonts() {
  pdffonts "$1" | tail -n +3 >"$dir/fonts"
  [ -s "$dir/fonts" ] || fail "$1 has no font"
  ! grep -vqE ' yes +(yes|no) +(yes|no) +[0-9]+ +[0-9]+$' "$dir/fonts" ||
    fail "a font of $1 is not embedded: $(cat "$dir/fonts")"
}
fonts "$dir/field.pdf"
pdftotext "$dir/field.pdf" - | grep -qF "yellow robot (id, heading)" || fail "field legend text"

"$vsss" figure "$log" --frame $frame --tree 1 --team yellow --out "$dir/tree.pdf" >/dev/null 2>&1 ||
  fail "tree pdf"
fonts "$dir/tree.pdf"
pdftotext "$dir/tree.pdf" "$dir/tree.txt"
for name in Assistant Recover Stuck "Position at the optimal place"; do
  grep -qF "$name" "$dir/tree.txt" || fail "tree text lacks '$name': $(cat "$dir/tree.txt")"
done
"$vsss" figure "$log" --timeline --team yellow --from 0 --to 10 --out "$dir/timeline.pdf" \
  >/dev/null || fail "timeline pdf"
fonts "$dir/timeline.pdf"
"$vsss" figure "$log" --timeline --width-cm 17.8 --height-cm 5 --out "$dir/wide.pdf" >/dev/null ||
  fail "timeline sized"
pdfinfo "$dir/wide.pdf" | grep -qE '^Page size: +504\.567 x 141\.732 pts' ||
  fail "timeline size: $(pdfinfo "$dir/wide.pdf" | grep 'Page size')"
pdftotext "$dir/timeline.pdf" - | grep -qF "match time (s)" || fail "timeline axis label"

# PNG at --dpi: 240.945 pt at 150 dpi is 502 pixels (the IHDR's big-endian width at byte 16).
"$vsss" figure "$log" --frame $frame --dpi 150 --out "$dir/field.png" >/dev/null || fail "png"
width=$(od -An -tu1 -j16 -N4 "$dir/field.png" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
[ "$width" = 502 ] || fail "png width $width, not 502"
"$vsss" figure "$log" --frame $frame --dpi 600 --out "$dir/fine.png" >/dev/null || fail "png 600"
width=$(od -An -tu1 -j16 -N4 "$dir/fine.png" | awk '{print $1*16777216+$2*65536+$3*256+$4}')
[ "$width" = 2008 ] || fail "png width $width at 600 dpi, not 2008"

# SVG: text is text.
"$vsss" figure "$log" --frame $frame --tree 1 --team yellow --layout horizontal \
  --palette greyscale --out "$dir/tree.svg" >/dev/null 2>&1 || fail "tree svg"
grep -qF '>Position at the optimal place</text>' "$dir/tree.svg" || fail "svg node name not <text>"
grep -q '<use' "$dir/tree.svg" && fail "svg draws glyphs with <use>"

# The tree's statuses are inspect's: "id status" from the JSON, and from the SVG the fill of
# each node's box mapped back through the default palette.
"$vsss" figure "$log" --frame $frame --tree 1 --team yellow --out "$dir/t.svg" >/dev/null 2>&1 ||
  fail "tree svg default"
"$vsss" replay inspect "$log" --frame $frame --team yellow --robot 1 --json >"$dir/i.json" ||
  fail "inspect"
{
  grep -o '"nodes":\[[^]]*\]' "$dir/i.json" | grep -oE '"id":[0-9]+,"status":"[A-Z]+"' |
    sed -E 's/"id":([0-9]+),"status":"([A-Z]+)"/\1 \2/'
  grep -o '"not_ticked":\[[^]]*\]' "$dir/i.json" | grep -oE '[0-9]+' | sed 's/$/ NOT_TICKED/'
} | sort -n >"$dir/want"
awk '/^<g id="node-[0-9]+">$/ {
  id = $0; gsub(/[^0-9]/, "", id); getline
  match($0, /fill="#[0-9a-f]+"/); f = substr($0, RSTART + 6, 7); s = "?" f
  if (f == "#8fd18f") s = "SUCCESS"; else if (f == "#f08c8c") s = "FAILURE"
  else if (f == "#f5d76e") s = "RUNNING"; else if (f == "#eeeeee") s = "NOT_TICKED"
  print id, s
}' "$dir/t.svg" | sort -n >"$dir/got"
[ -s "$dir/want" ] || fail "inspect gave no nodes"
grep -q NOT_TICKED "$dir/want" || fail "the frame was meant to have a node not ticked"
cmp -s "$dir/want" "$dir/got" || fail "statuses differ: want $(cat "$dir/want") got $(cat "$dir/got")"

# The RRT tree drawn (regenerated by re-execution: the command reads only its frame) has the
# vertices and edges the log records: a dot for each vertex and a line for each edge in the
# call's group, at the first of the match's frames where yellow's robot grew a tree.
rrt=
for f in $(seq 10 10 590) $(seq 5 10 595); do
  "$vsss" replay inspect "$log" --frame $f --team yellow --json >"$dir/r.json" || fail "inspect $f"
  rrt=$(grep -oE '"robot":[0-9]+,"role"|"tree_vertices":[0-9]+,"tree_edges":[0-9]+' "$dir/r.json" |
    awk -F'[:,]' '/robot/ {r = $2; k = -1} /tree_vertices/ {++k; if ($2 > 3) {print r, k, $2, $4; exit}}')
  [ -n "$rrt" ] && break
done
[ -n "$rrt" ] || fail "no RRT tree of more than 3 vertices in the match"
read -r robot call vertices edges <<<"$rrt"
"$vsss" figure "$log" --frame $f --team yellow --robot "$robot" --show rrt --no-legend \
  --out "$dir/rrt.svg" >/dev/null || fail "rrt svg"
awk -v g="<g id=\"rrt-yellow-$robot-$call\">" '$0 == g {on = 1; next} on && /^<\/g>/ {on = 0}
  on && /<circle/ {++c} on && /<path/ {++p} END {print c + 0, p + 0}' "$dir/rrt.svg" >"$dir/drawn"
[ "$(cat "$dir/drawn")" = "$vertices $edges" ] ||
  fail "frame $f robot $robot call $call: drawn $(cat "$dir/drawn"), recorded $vertices $edges"

# replay render draws the same figures as SVG or PDF when the name says so.
"$vsss" replay render "$log" --frame $frame --out "$dir/render.svg" >/dev/null || fail "render svg"
grep -qF '<g id="ball">' "$dir/render.svg" || fail "render svg has no ball"
"$vsss" replay render "$log" --frame $frame --tree 1 --out "$dir/render.pdf" >/dev/null ||
  fail "render tree pdf"
fonts "$dir/render.pdf"
pdftotext "$dir/render.pdf" - | grep -qF "Position at the optimal place" || fail "render tree text"

# Bad input: exit 2, a message naming the problem, no file left.
expect_exit 2 "$vsss" figure "$log" --frame $frame --out "$dir/x.jpg"
echo "$err" | grep -qF ".pdf, .svg or .png" || fail "extension message: $err"
expect_exit 2 "$vsss" figure "$log" --frame $frame --palette sepia --out "$dir/x.pdf"
echo "$err" | grep -qF "unknown palette 'sepia'" || fail "palette message: $err"
expect_exit 2 "$vsss" figure "$log" --frame 99999999 --out "$dir/x.pdf"
echo "$err" | grep -qF "no frame 99999999" || fail "frame message: $err"
expect_exit 2 "$vsss" figure "$log" --frame $frame --crop 1,2 --out "$dir/x.pdf"
echo "$err" | grep -qF -- "--crop" || fail "crop message: $err"
expect_exit 2 "$vsss" figure "$log" --frame $frame --show robots,trees --out "$dir/x.pdf"
echo "$err" | grep -qF "'trees'" || fail "show message: $err"
expect_exit 2 "$vsss" figure "$log" --frame $frame --tree 7 --out "$dir/x.pdf"
echo "$err" | grep -qF "robot 7 was not ticked" || fail "tree robot message: $err"
expect_exit 2 "$vsss" figure "$log" --out "$dir/x.pdf"
echo "$err" | grep -qF -- "--frame N or --time S" || fail "no frame message: $err"
expect_exit 2 "$vsss" figure "$dir/none.vsslog" --frame 1 --out "$dir/x.pdf"
expect_exit 2 "$vsss" figure "$log" --frame $frame --width-cm 100 --dpi 800 --out "$dir/x.png"
echo "$err" | grep -qF "too large (at most 100 million)" || fail "huge png message: $err"
# A font that is not installed would be replaced by fontconfig without a word: refused, naming
# the family it would use; a generic name and a family in other letter case are not.
expect_exit 2 "$vsss" figure "$log" --frame $frame --font "No Such Font 12" --out "$dir/x.pdf"
echo "$err" | grep -qF "'No Such Font 12' is not a font family installed here" || fail "font message: $err"
echo "$err" | grep -qF "DejaVu Sans" || fail "font message lacks the fallback: $err"
for font in sans-serif "dejavu sans"; do
  "$vsss" figure "$log" --frame $frame --font "$font" --out "$dir/font.svg" --force >/dev/null ||
    fail "--font $font"
done
ls "$dir" | grep -qE '^x\.|partial' && fail "a refused figure left a file: $(ls "$dir")"

# An existing figure survives without --force and is replaced with it.
cp "$dir/field.pdf" "$dir/keep.pdf"
expect_exit 2 "$vsss" figure "$log" --frame 100 --out "$dir/field.pdf"
echo "$err" | grep -qF -- "exists; use --force" || fail "overwrite message: $err"
cmp -s "$dir/field.pdf" "$dir/keep.pdf" || fail "a refused figure changed the file"
"$vsss" figure "$log" --frame 100 --out "$dir/field.pdf" --force >/dev/null || fail "--force"
cmp -s "$dir/field.pdf" "$dir/keep.pdf" && fail "--force did not replace the figure"

# --time picks the frame at that time; trails over --from/--to draw.
"$vsss" figure "$log" --time 7.5 --trails dots --from 5 --to 7.5 --show robots,ball,trails \
  --palette colourblind --out "$dir/trails.svg" >/dev/null || fail "trails"
grep -qF "a dot every 0.5 s" "$dir/trails.svg" || fail "trails legend"
grep -qF "RRT tree" "$dir/trails.svg" && fail "the legend lists what is not drawn"
exit 0
