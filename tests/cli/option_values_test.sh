#!/bin/bash
# Number options are checked before anything runs: NaN, infinities and values out of range are
# refused with exit 2, the option and the allowed range named, and nothing is written.
set -uo pipefail
VSSS=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect_refused() {  # option-name, then the command line
  local option=$1; shift
  local err
  err=$("$VSSS" "$@" 2>&1 >/dev/null)
  local status=$?
  [ "$status" -eq 2 ] || fail "$* exited $status, not 2"
  grep -q -- "$option: .* is not a finite number in" <<<"$err" || fail "$*: message: $err"
}
expect_refused --duration simulate --duration nan --out "$tmp/a.vsslog"
expect_refused --duration simulate --duration inf --out "$tmp/a.vsslog"
expect_refused --duration simulate --duration 1e12 --out "$tmp/a.vsslog"
expect_refused --duration simulate --duration -5 --out "$tmp/a.vsslog"
expect_refused --duration simulate --duration 1e-9 --out "$tmp/a.vsslog"
expect_refused --physics-jitter simulate --physics-jitter nan --out "$tmp/a.vsslog"
[ -e "$tmp/a.vsslog" ] || [ -e "$tmp/a.vsslog.partial" ] && fail "a refused simulate wrote a log"
"$VSSS" simulate --duration 1 --out "$tmp/ok.vsslog" > /dev/null || fail "a valid simulate failed"
expect_refused --budget-ms report "$tmp/ok.vsslog" --out "$tmp/r" --budget-ms nan
expect_refused --budget-ms report "$tmp/ok.vsslog" --out "$tmp/r" --budget-ms 1e308
[ -e "$tmp/r" ] && fail "a refused report wrote its directory"
expect_refused --fps replay video "$tmp/ok.vsslog" --out "$tmp/v.avi" --fps 1e9
expect_refused --to replay video "$tmp/ok.vsslog" --out "$tmp/v.avi" --to nan
expect_refused --duration live --team yellow --output firasim --duration nan
err=$("$VSSS" simulate --seed -1 --out "$tmp/s.vsslog" 2>&1 >/dev/null); status=$?
[ $status -eq 2 ] && grep -q -- "--seed: '-1' is not a whole number" <<<"$err" || fail "--seed -1: $status $err"
[ -e "$tmp/s.vsslog" ] && fail "a refused seed wrote a log"
"$VSSS" simulate --seed 18446744073709551615 --duration 0.1 --out "$tmp/s.vsslog" > /dev/null || fail "the largest seed was refused"
# Whole-number options beyond their type are refused in the project's words, not CLI11's.
err=$("$VSSS" replay inspect "$tmp/ok.vsslog" --frame 1 --robot 99999999999 2>&1 >/dev/null); status=$?
[ $status -eq 2 ] && grep -q -- "--robot: '99999999999' is not a whole number from 0 to 2147483647" <<<"$err" ||
  fail "inspect --robot 99999999999: $status $err"
err=$("$VSSS" replay inspect "$tmp/ok.vsslog" --frame -1 2>&1 >/dev/null); status=$?
[ $status -eq 2 ] && grep -q -- "--frame: '-1' is not a whole number from 0 to 9223372036854775807" <<<"$err" ||
  fail "inspect --frame -1: $status $err"
"$VSSS" replay inspect "$tmp/ok.vsslog" --frame 1 --robot 0 > /dev/null || fail "inspect --robot 0 failed"
err=$("$VSSS" replay render "$tmp/ok.vsslog" --frame 1 --tree 4294967296 --out "$tmp/t.png" 2>&1 >/dev/null); status=$?
[ $status -eq 2 ] && grep -q -- "--tree: '4294967296' is not a whole number from 0 to 2147483647" <<<"$err" ||
  fail "render --tree 4294967296: $status $err"
[ -e "$tmp/t.png" ] && fail "a refused render wrote its image"
"$VSSS" simulate --bogus > /dev/null 2>&1
[ $? -eq 2 ] || fail "an unknown option did not exit 2"
"$VSSS" --help > /dev/null || fail "--help did not exit 0"
# A whole-number range says its bounds as numbers a reader can read.
err=$("$VSSS" live --team yellow --output firasim --no-record --frames -3 2>&1 >/dev/null)
[ $? -eq 2 ] || fail "live --frames -3 did not exit 2"
grep -q -- "--frames: Value -3 not in range 0 to 600000000" <<<"$err" || fail "--frames message: $err"
echo "option values: ok"
