#!/usr/bin/env bash
# `vsss tree validate` on a file with an unknown node exits non-zero and names file:line and the
# node; on the shipped trees it exits 0.
set -u
vsss=$1
out=$("$vsss" tree validate tests/data/unknown_node.xml 2>&1)
rc=$?
[ "$rc" -ne 0 ] || { echo "expected a non-zero exit, got $rc: $out"; exit 1; }
echo "$out" | grep -q "tests/data/unknown_node.xml:4: unknown node 'GoalCentr' (did you mean GoalCenter" ||
  { echo "unexpected message: $out"; exit 1; }
"$vsss" tree validate config/trees/goalkeeper.xml config/trees/main.xml config/trees/assistant.xml ||
  { echo "the shipped trees do not validate"; exit 1; }
"$vsss" tree show config/trees/main.xml | grep -q "^\[0\] Main (Selector)$" || { echo "tree show"; exit 1; }
"$vsss" tree show config/trees/main.xml --dot | grep -q "n0 -> n1;" || { echo "tree show --dot"; exit 1; }
"$vsss" --version | grep -qE "^vsss [0-9.]+ \(commit [0-9a-f]{12}" || { echo "version: $("$vsss" --version)"; exit 1; }
echo ok
