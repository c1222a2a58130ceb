#!/usr/bin/env bash
# `make demo`: the main job. Until the simulator lands it prints the shipped behaviour trees as
# the engine loads them (text with node ids) and writes their Graphviz DOT files under out/.
set -euo pipefail
build_dir=${1:-build}
vsss="$build_dir/cli/vsss"
out=out/trees
mkdir -p "$out"
"$vsss" --version
"$vsss" tree validate config/trees/*.xml
for tree in config/trees/*.xml; do
  name=$(basename "$tree" .xml)
  echo
  echo "== $name ($tree)"
  "$vsss" tree show "$tree"
  "$vsss" tree show "$tree" --dot > "$out/$name.dot"
done
echo
echo "Tree figures (Graphviz DOT): $(ls "$out"/*.dot | tr '\n' ' ')"
