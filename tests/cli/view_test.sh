#!/usr/bin/env bash
# `vsss view` end to end, as a user runs it: it prints the URL on 127.0.0.1 with the port the
# kernel picked, serves the page and the API there, and SIGTERM and Ctrl-C (SIGINT) stop it
# (exit 128 + the signal) without touching the log; a log that is not one and a port in use are
# errors (exit 2) before anything is served. The API itself is tested in tests/view.
set -u
vsss=$1
dir=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$dir"' EXIT
. "$(dirname "$0")/test_helpers.sh"

"$vsss" simulate --seed 3 --duration 3 --out "$dir/m.vsslog" >/dev/null || fail "simulate"
cp "$dir/m.vsslog" "$dir/before.vsslog"

# Starts `vsss view` in the background and waits for the URL it prints: sets $pid and $url.
start_view() {
  # The last viewer's output goes first: the background job truncates the files only once it
  # runs, and a URL read before that would be the last viewer's.
  rm -f "$dir/out" "$dir/err"
  # A background job of a script starts with SIGINT ignored; the test sends it, so restore it.
  env --default-signal=INT "$vsss" view "$@" >"$dir/out" 2>"$dir/err" &
  pid=$!
  for _ in $(seq 100); do
    url=$(grep -m1 '^http://' "$dir/out" 2>/dev/null)
    [ -n "$url" ] && return 0
    kill -0 "$pid" 2>/dev/null || fail "view exited: $(cat "$dir/err")"
    sleep 0.05
  done
  fail "no URL printed: $(cat "$dir/out" "$dir/err")"
}
# GET over bash's /dev/tcp (no curl needed): prints the whole answer, headers first.
get() {
  local hostport=${url#http://}
  hostport=${hostport%/}
  exec 3<>"/dev/tcp/${hostport%:*}/${hostport#*:}" || fail "connect to $url"
  printf 'GET %s HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n' "$1" >&3
  cat <&3
  exec 3<&-
}

for signal in TERM INT; do
  start_view "$dir/m.vsslog"
  [[ "$url" =~ ^http://127\.0\.0\.1:[0-9]+/$ ]] || fail "URL: $url"
  grep -q "^view: $dir/m.vsslog (180 frames, 3.0 s)" "$dir/out" || fail "summary: $(cat "$dir/out")"
  page=$(get /)
  grep -q "^HTTP/1.1 200" <<<"$page" && grep -q '<script src="viewer.js">' <<<"$page" ||
    fail "page: $page"
  answer=$(get "/api/frame?frame=179")
  grep -q '"frame":179' <<<"$answer" || fail "frame: $answer"
  answer=$(get "/api/frame?frame=180")
  grep -q "^HTTP/1.1 404" <<<"$answer" && grep -q "outside the log" <<<"$answer" ||
    fail "frame out of range: $answer"
  kill -s "$signal" "$pid"
  wait "$pid"
  rc=$?
  pid=
  want=$((128 + $(kill -l "$signal")))
  [ "$rc" -eq "$want" ] || fail "SIG$signal: exit $rc, not $want"
  grep -q "view: stopped" "$dir/err" || fail "SIG$signal: no stop message: $(cat "$dir/err")"
done
cmp -s "$dir/m.vsslog" "$dir/before.vsslog" || fail "the log was changed"
ls "$dir" | grep -q -- '-wal\|-shm' && fail "SQLite files beside the log: $(ls "$dir")"

# The port of a running viewer is refused to a second one.
start_view "$dir/m.vsslog"
port=${url##*:}
port=${port%/}
expect_exit 2 "$vsss" view "$dir/m.vsslog" --port "$port"
grep -q "cannot listen on 127.0.0.1 port $port" <<<"$err" || fail "port in use: $err"
kill "$pid"
wait "$pid"
pid=

# --open: the desktop's browser is started on the URL (xdg-open, here a stand-in on PATH that
# notes the URL it was given); without a desktop the viewer says to open the URL by hand.
mkdir "$dir/bin"
printf '#!/bin/sh\necho "$1" > "%s/opened"\n' "$dir" >"$dir/bin/xdg-open"
chmod +x "$dir/bin/xdg-open"
PATH="$dir/bin:$PATH" DISPLAY=:0 start_view "$dir/m.vsslog" --open
for _ in $(seq 100); do [ -s "$dir/opened" ] && break; sleep 0.05; done
[ "$(cat "$dir/opened" 2>/dev/null)" = "$url" ] || fail "--open gave xdg-open '$(cat "$dir/opened" 2>/dev/null)', not $url"
grep -q "^HTTP/1.1 200" <<<"$(get /)" || fail "--open: the page is not served"
kill "$pid"
wait "$pid"
pid=
(
  unset DISPLAY WAYLAND_DISPLAY
  rm -f "$dir/opened"
  PATH="$dir/bin:$PATH" start_view "$dir/m.vsslog" --open
  kill "$pid"
  wait "$pid"
)
[ -e "$dir/opened" ] && fail "--open without a desktop ran xdg-open"
grep -q "no desktop here (DISPLAY is not set): open http://127.0.0.1:[0-9]*/ yourself" "$dir/err" ||
  fail "--open without a desktop: $(cat "$dir/err")"

echo "not a log" >"$dir/bad.vsslog"
expect_exit 2 "$vsss" view "$dir/bad.vsslog"
grep -q "bad.vsslog" <<<"$err" || fail "bad log: $err"
echo "view test passed"
