#!/bin/bash
# What is not a match log is refused at once with its reason: a FIFO (SQLite would block for
# ever opening it), a directory, a missing path; by every command that reads logs.
set -uo pipefail
VSSS=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkfifo "$tmp/fifo.vsslog"
mkdir "$tmp/dir.vsslog"
fail() { echo "FAIL: $*"; exit 1; }
for c in "replay info LOG" "replay inspect LOG --frame 0" "replay verify LOG" \
         "replay render LOG --frame 0 --out $tmp/x.png" "report LOG --out $tmp/r"; do
  for bad in "fifo.vsslog:is not a regular file" "dir.vsslog:is a directory" \
             "missing.vsslog:no such file"; do
    log=$tmp/${bad%%:*}
    # shellcheck disable=SC2086 # the words of the command
    out=$(timeout 20 "$VSSS" ${c//LOG/$log} 2>&1 </dev/null)
    rc=$?
    [ $rc -eq 124 ] && fail "vsss $c on ${bad%%:*} hangs"
    [ $rc -ne 0 ] || fail "vsss $c on ${bad%%:*} exited 0: $out"
    grep -q "${bad#*:}" <<<"$out" || fail "vsss $c on ${bad%%:*} (exit $rc): $out"
  done
done
echo "bad logs: ok"
