#!/usr/bin/env bash
# `vsss physics compare` end to end on FIRASim's recordings: every trial passes with the default
# profile, the legacy profile fails some, the markdown has a table per group, and a wrong profile
# or a directory without trials is an error that says so.
set -u
vsss=$1
data=tests/data/firasim-calibration
out=$("$vsss" physics compare "$data") || { echo "compare failed"; exit 1; }
echo "$out" | grep -qF "38 of 38 trials pass" || { echo "not every trial passes: $(echo "$out" | tail -5)"; exit 1; }
legacy=$("$vsss" physics compare "$data" --profile legacy) || { echo "compare --profile legacy failed"; exit 1; }
echo "$legacy" | grep -q " FAIL" || { echo "the legacy profile passes everything"; exit 1; }
md=$("$vsss" physics compare "$data" --markdown) || exit 1
[ "$(echo "$md" | grep -c '^### ')" = 5 ] || { echo "not one markdown table per group"; exit 1; }
err=$("$vsss" physics compare "$data" --profile ode 2>&1) && { echo "unknown profile accepted"; exit 1; }
echo "$err" | grep -qF "unknown physics profile 'ode'" || { echo "unclear error: $err"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
err=$("$vsss" physics compare "$dir" 2>&1) && { echo "an empty directory was accepted"; exit 1; }
echo "$err" | grep -qF "no trial CSV" || { echo "unclear error: $err"; exit 1; }
echo ok
