#!/usr/bin/env bash
# `vsss live` as a user runs it: a short match against the loopback feeder, recorded by default
# settings (but into a temporary file), then `vsss replay info/verify` and sqlite3 on the log.
# Loopback only: multicast joined and sent on 127.0.0.1, commands to 127.0.0.1.
set -u
vsss=$1
feeder=$2
dir=$(mktemp -d)
pid=
cleanup() { [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$dir"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; echo "--- vsss stderr:"; cat "$dir/err.txt" 2>/dev/null; exit 1; }

# Bad input gives a clear error and exit code, never a crash.
out=$("$vsss" live --team yellow --output serial:/dev/null@12345 --no-record 2>&1)
[ $? != 0 ] && echo "$out" | grep -q "baud rate 12345" || fail "bad baud: $out"
# A serial path that cannot be a radio is refused before the match, not played into silence.
touch "$dir/plain"
for bad in "/dev/null:not a terminal" "$dir/missing:No such file" "$dir:is a directory" \
           "$dir/plain:is a regular file"; do
  out=$("$vsss" live --team yellow --output "serial:${bad%%:*}" --no-record 2>&1)
  rc=$?
  [ $rc = 2 ] && echo "$out" | grep -q "${bad#*:}" || fail "serial:${bad%%:*} (exit $rc): $out"
done
out=$("$vsss" live --team yellow --output pigeon --no-record 2>&1)
[ $? != 0 ] && echo "$out" | grep -q "expected firasim" || fail "bad output: $out"
out=$("$vsss" live --team yellow --vision 224.0.0.1 --output firasim --no-record 2>&1)
[ $? != 0 ] && echo "$out" | grep -q "expected ADDR:PORT" || fail "bad vision: $out"

vport=$("$feeder" --free-port) || fail "no free port"
cport=$("$feeder" --free-port) || fail "no free port"
log=$dir/m.vsslog
# Vision by unicast this time (a FIRASim that sends to one address).
"$vsss" live --team blue --vision 127.0.0.1:$vport --interface 127.0.0.1 --referee none \
  --output firasim:127.0.0.1:$cport --record "$log" --frames 300 --duration 60 --no-status \
  > "$dir/out.txt" 2> "$dir/err.txt" &
pid=$!
"$feeder" 127.0.0.1:$vport $cport 360 60 > "$dir/feeder.txt" || fail "feeder: $(cat "$dir/feeder.txt")"
wait $pid
rc=$?
pid=
[ $rc = 0 ] || fail "vsss live exited $rc: $(cat "$dir/out.txt")"
grep -q "stopped (frames): 300 frames ticked" "$dir/out.txt" || fail "summary: $(cat "$dir/out.txt")"
grep -q "p99" "$dir/out.txt" || fail "no latency summary"

out=$("$vsss" replay verify "$log" 2>&1) || fail "verify: $out"
echo "$out" | grep -q "ok: 300 frames checked" || fail "verify output: $out"
info=$("$vsss" replay info "$log" --json) || fail "info"
echo "$info" | grep -q '"kind":"vsss"' || fail "info: $info"

if command -v sqlite3 > /dev/null; then
  [ "$(sqlite3 "$log" "select value from meta where key='source'")" = live ] || fail "source"
  [ "$(sqlite3 "$log" "select count(*) from latency")" = 300 ] || fail "latency rows"
  [ "$(sqlite3 "$log" "select count(*) from frames")" = 300 ] || fail "frames rows"
  p99=$(sqlite3 "$log" "select arrival_to_command_ns from latency order by arrival_to_command_ns
                         limit 1 offset (select count(*) * 99 / 100 from latency)")
  echo "latency p99 from the log: $p99 ns"
  [ "$p99" -gt 0 ] && [ "$p99" -lt 100000000 ] || fail "latency p99 $p99 ns"
fi
# --view: the recording served while it is played (vsss view --follow in the live process); a
# frame committed during the match is answered by the long poll, and the log closes cleanly.
vlog=$dir/viewed.vsslog
"$vsss" live --team blue --vision 127.0.0.1:$vport --interface 127.0.0.1 --referee none \
  --output firasim:127.0.0.1:$cport --record "$vlog" --frames 300 --duration 60 --no-status \
  --view 127.0.0.1:0 > "$dir/vout.txt" 2> "$dir/err.txt" &
pid=$!
"$feeder" 127.0.0.1:$vport $cport 360 60 > "$dir/feeder.txt" &
feeding=$!
url=
for _ in $(seq 100); do
  url=$(grep -o 'view http://127\.0\.0\.1:[0-9]*/' "$dir/err.txt" | head -1)
  [ -n "$url" ] && break
  sleep 0.05
done
[ -n "$url" ] || fail "no view URL"
hostport=${url#view http://}
hostport=${hostport%/}
exec 3<>"/dev/tcp/${hostport%:*}/${hostport#*:}" || fail "connect to $url"
printf 'GET /api/wait?after=60&timeout_ms=8000 HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n' >&3
answer=$(cat <&3)
exec 3<&-
grep -q '"follow":true' <<<"$answer" || fail "wait: $answer"
last=$(grep -o '"last_frame":[0-9]*' <<<"$answer" | cut -d: -f2)
[ -n "$last" ] && [ "$last" -gt 60 ] || fail "no frame after 60 while playing: $answer"
wait $feeding || fail "feeder: $(cat "$dir/feeder.txt")"
wait $pid
rc=$?
pid=
[ $rc = 0 ] || fail "vsss live --view exited $rc: $(cat "$dir/vout.txt")"
out=$("$vsss" replay verify "$vlog" 2>&1) || fail "verify the viewed log: $out"
[ -e "$vlog-wal" ] && fail "the viewed log kept its WAL"

# An existing log is never recorded over without --force (a live log is written under its name
# from the start: refused before any socket opens), nor anything but a regular file with it.
cp "$log" "$dir/m.copy"
mkfifo "$dir/fifo.vsslog"
refused() {
  out=$("$vsss" live --team blue --vision 127.0.0.1:$vport --referee none \
    --output firasim:127.0.0.1:$cport --frames 10 --no-status "$@" 2>&1)
  local rc=$?
  [ $rc = 2 ] || fail "live $* exited $rc: $out"
}
refused --record "$log"
echo "$out" | grep -qF -- "--record $log: exists; use --force to replace it" || fail "message: $out"
refused --record ""
echo "$out" | grep -qF -- "--record: the path is empty" || fail "empty --record: $out"
refused --record "$dir/fifo.vsslog" --force
echo "$out" | grep -qF -- "--record $dir/fifo.vsslog: is a FIFO" || fail "FIFO message: $out"
cmp -s "$log" "$dir/m.copy" || fail "a refused live run changed the log"
[ -p "$dir/fifo.vsslog" ] || fail "the FIFO was touched"
# Recording by default into logs/ under the working directory, the status line into a pipe, and
# SIGTERM: zero speeds, the log closed, exit 0.
config=$PWD/config
mkdir "$dir/cwd"
cd "$dir/cwd" || fail "cd"
vport=$("$feeder" --free-port) || fail "no free port"
cport=$("$feeder" --free-port) || fail "no free port"
"$vsss" live --team yellow --vision 224.0.0.1:$vport --interface 127.0.0.1 --referee none \
  --output firasim:127.0.0.1:$cport --config "$config" --duration 60 \
  > "$dir/out2.txt" 2> "$dir/err.txt" &
pid=$!
"$feeder" 224.0.0.1:$vport $cport 400 60 > "$dir/feeder2.txt" || fail "feeder: $(cat "$dir/feeder2.txt")"
kill -TERM $pid
wait $pid
rc=$?
pid=
[ $rc = 0 ] || fail "vsss live exited $rc after SIGTERM"
# Every frame sent was ticked, or skipped because a newer one was already waiting.
summary=$(grep "stopped (SIGTERM)" "$dir/out2.txt") || fail "SIGTERM summary: $(cat "$dir/out2.txt")"
ticked=$(echo "$summary" | sed -E 's/.*: ([0-9]+) frames ticked, ([0-9]+) skipped.*/\1/')
skipped=$(echo "$summary" | sed -E 's/.*: ([0-9]+) frames ticked, ([0-9]+) skipped.*/\2/')
[ $((ticked + skipped)) = 400 ] || fail "frames: $summary"
grep -qE "fps \| tick +[0-9.]+ ms \| latency +[0-9.]+ ms .*\| GAME_ON \| yellow 0 - 0 blue" "$dir/err.txt" ||
  fail "no status line"
logs=(logs/live-*-yellow.vsslog)
[ -f "${logs[0]}" ] || fail "no default log under logs/: $(ls -R)"
"$vsss" replay verify "${logs[0]}" | grep -q "ok: $ticked frames checked" || fail "verify default log"
if command -v sqlite3 > /dev/null; then
  [ "$(sqlite3 "${logs[0]}" "select value from meta where key='final.stop_reason'")" = SIGTERM ] ||
    fail "stop reason"
  [ "$(sqlite3 "${logs[0]}" "select count(*) from events where kind='safety_stop' and detail like 'shutdown%'")" = 1 ] ||
    fail "no shutdown stop event"
fi
echo "ok"
