#!/usr/bin/env bash
# Outputs never destroy data (platform/output_path.h), end to end: `simulate --out` on an
# existing log is refused (exit 2, the option, the path and --force named) and the log survives
# byte for byte; --force replaces it; a directory or a FIFO at --out is refused and left as it
# was even with --force; an empty --out is an error; a simulation killed midway leaves the old
# log intact and its own as LOG.partial. `report --out` uses an existing directory only when
# empty, or with --force, and then keeps every file that is not the report's; `replay render`
# refuses an existing PNG. `replay verify` on a log that holds nothing to check is not "ok".
set -u
vsss=$1
dir=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill -KILL $pid 2>/dev/null; rm -rf "$dir"' EXIT
. "$(dirname "$0")/test_helpers.sh"

log=$dir/a.vsslog
"$vsss" simulate --seed 1 --duration 2 --out "$log" >/dev/null || fail "simulate"
cp "$log" "$dir/a.copy"
expect_exit 2 "$vsss" simulate --seed 2 --duration 2 --out "$log"
echo "$err" | grep -qF -- "--out $log: exists; use --force to replace it" || fail "message: $err"
cmp -s "$log" "$dir/a.copy" || fail "a refused simulate changed the log"
[ ! -e "$log.partial" ] || fail "a refused simulate left $log.partial"

"$vsss" simulate --seed 2 --duration 2 --out "$log" --force >/dev/null || fail "simulate --force"
cmp -s "$log" "$dir/a.copy" && fail "--force did not replace the log"
"$vsss" replay info "$log" --json | grep -q '"match_seed":2' || fail "the replaced log is not seed 2's"

mkdir "$dir/d.vsslog"
touch "$dir/d.vsslog/inside"
mkfifo "$dir/f.vsslog"
for target in d.vsslog f.vsslog; do
  for force in "" --force; do
    expect_exit 2 "$vsss" simulate --duration 2 --out "$dir/$target" $force
    echo "$err" | grep -qF -- "--out $dir/$target: is a" || fail "message: $err"
    echo "$err" | grep -qF "only a regular file is ever replaced, even with --force" ||
      fail "message: $err"
  done
done
[ -d "$dir/d.vsslog" ] && [ -e "$dir/d.vsslog/inside" ] || fail "the directory was touched"
[ -p "$dir/f.vsslog" ] || fail "the FIFO was touched"
ls "$dir" | grep -q '^[df]\.vsslog\.partial' && fail "a refused simulate left a partial file"

expect_exit 2 "$vsss" simulate --duration 2 --out ""
echo "$err" | grep -qF -- "--out: the path is empty" || fail "message: $err"

# Killed midway: the old log untouched, the killed one as .partial (which replay reads), and a
# next run told about the partial file rather than replacing it.
cp "$log" "$dir/b.copy"
"$vsss" simulate --seed 3 --duration 600 --out "$log" --force >/dev/null 2>&1 &
pid=$!
for _ in $(seq 100); do
  [ -s "$log.partial" ] && break
  sleep 0.1
done
sleep 0.5
kill -KILL $pid
wait $pid 2>/dev/null
pid=
cmp -s "$log" "$dir/b.copy" || fail "a killed simulation changed the old log"
[ -s "$log.partial" ] || fail "a killed simulation left no $log.partial"
"$vsss" replay info "$log.partial" --json | grep -q '"match_seed":3' || fail "the partial log"
rm "$log"
expect_exit 2 "$vsss" simulate --duration 2 --out "$log"
echo "$err" | grep -qF "$log.partial exists" || fail "message: $err"

# A log cut short: nothing to verify is not "ok". The first 20 pages of 8 KiB of a 10 s match hold
# the schema, the small tables and the configuration files, and none of its chunks (a 2 s match
# fits whole in them).
"$vsss" simulate --seed 2 --duration 10 --out "$dir/long.vsslog" >/dev/null || fail "simulate 10 s"
head -c 163840 "$dir/long.vsslog" > "$dir/cut.vsslog"
out=$("$vsss" replay verify "$dir/cut.vsslog" 2>/dev/null)
rc=$?
[ $rc = 1 ] || fail "verify of a cut log exited $rc: $out"
echo "$out" | grep -q "^NOT VERIFIED: 0 frames checked" || fail "verify output: $out"
echo "$out" | grep -q "^  yellow: " || fail "verify gives no reason: $out"
echo "$out" | grep -q "^ok" && fail "verify said ok: $out"
json=$("$vsss" replay verify "$dir/cut.vsslog" --json 2>/dev/null)
echo "$json" | grep -q '"ok":false' || fail "verify --json: $json"
echo "$json" | grep -q '"unverified":\["yellow: ' || fail "verify --json: $json"
"$vsss" replay verify "$dir/b.copy" >/dev/null 2>&1 || fail "verify of the whole log"

# The drawing commands.
"$vsss" replay render "$dir/b.copy" --frame 60 --out "$dir/f.png" >/dev/null || fail "render"
cp "$dir/f.png" "$dir/f.copy"
expect_exit 2 "$vsss" replay render "$dir/b.copy" --frame 30 --out "$dir/f.png"
echo "$err" | grep -qF -- "--out $dir/f.png: exists; use --force to replace it" || fail "$err"
cmp -s "$dir/f.png" "$dir/f.copy" || fail "a refused render changed the PNG"
"$vsss" replay render "$dir/b.copy" --frame 30 --out "$dir/f.png" --force >/dev/null ||
  fail "render --force"
cmp -s "$dir/f.png" "$dir/f.copy" && fail "render --force did not replace the PNG"
ls "$dir" | grep -q 'png.partial' && fail "render left a partial file"

mkdir "$dir/report"
echo mine > "$dir/report/notes.txt"
expect_exit 2 "$vsss" report "$dir/b.copy" --out "$dir/report"
echo "$err" | grep -qF -- "--out $dir/report: is a directory with entries in it; use --force" ||
  fail "message: $err"
[ "$(ls "$dir/report")" = notes.txt ] || fail "a refused report wrote into the directory"
"$vsss" report "$dir/b.copy" --out "$dir/report" --force >/dev/null || fail "report --force"
[ -s "$dir/report/index.html" ] || fail "report --force wrote no index.html"
[ "$(cat "$dir/report/notes.txt")" = mine ] || fail "report --force touched another file"
ls "$dir/report" | grep -q partial && fail "report left its staging directory"
expect_exit 2 "$vsss" report "$dir/b.copy" --out "$dir/b.copy" --force
echo "$err" | grep -qF "is a file, not a directory" || fail "message: $err"
expect_exit 2 "$vsss" report "$dir/b.copy" --out ""
echo ok
