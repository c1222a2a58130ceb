#!/usr/bin/env bash
# `make demo`: simulates a full match (the strategy, yellow, against the chaser baseline), writes
# its match log and its report (figures, tables, index.html) under out/, printing where; also
# writes the DOT figures of the shipped behaviour trees. Run again, it replaces its own outputs
# (--force: the log and the report's files; nothing else under out/).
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
"$vsss" simulate --seed 1 --duration 600 --yellow vsss --blue chaser --out out/demo.vsslog --force
echo
"$vsss" report out/demo.vsslog --out out/report --force
echo
echo "Behaviour trees (Graphviz DOT): $(ls out/trees/*.dot | tr '\n' ' ')"
echo "Match log (SQLite, docs/log-format.md): out/demo.vsslog"
echo "Report (open in a browser): $(pwd)/out/report/index.html"
