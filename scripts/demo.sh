#!/usr/bin/env bash
# `make demo`: simulates a full match (the strategy, yellow, against the chaser baseline) and
# writes its match log under out/, printing where; also writes the DOT figures of the shipped
# behaviour trees.
set -euo pipefail
build_dir=${1:-build}
vsss="$build_dir/cli/vsss"
mkdir -p out/trees
"$vsss" --version
"$vsss" tree validate config/trees/*.xml
for tree in config/trees/*.xml; do
  "$vsss" tree show "$tree" --dot > "out/trees/$(basename "$tree" .xml).dot"
done
echo
"$vsss" simulate --seed 1 --duration 600 --yellow vsss --blue chaser --out out/demo.vsslog
echo
echo "Behaviour trees (Graphviz DOT): $(ls out/trees/*.dot | tr '\n' ' ')"
echo "Match log (SQLite, docs/log-format.md): out/demo.vsslog"
