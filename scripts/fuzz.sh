#!/usr/bin/env bash
# make fuzz (docs/fuzzing.md): runs each libFuzzer target of the fuzz build long, one after the
# other, over its committed seed corpus and regression inputs. New corpus entries go to a scratch
# folder (libFuzzer writes into its first corpus folder), never into fuzz/corpus; a crash, leak,
# timeout or out-of-memory input goes to the artifacts folder. Exit status 1 if any target found
# something.
#
#   scripts/fuzz.sh BUILD_DIR [TARGET...]     (every target when none is named)
#
# FUZZ_RUNS (executions per target, default 10000000), FUZZ_SECONDS (a time limit per target,
# default none), FUZZ_WORK_DIR (default BUILD_DIR/fuzz-work: corpus/, artifacts/, one log per
# target).
set -euo pipefail

build=${1:?usage: scripts/fuzz.sh BUILD_DIR [TARGET...]}
shift
source_dir=$(cd "$(dirname "$0")/.." && pwd)
runs=${FUZZ_RUNS:-10000000}
seconds=${FUZZ_SECONDS:-0}
work=${FUZZ_WORK_DIR:-$build/fuzz-work}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$source_dir"/fuzz/*_fuzzer.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi

found=0
for t in "${targets[@]}"; do
  mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
  # -timeout: an input slower than 10 s is a finding (bounded work per input is a requirement);
  # -rss_limit_mb: so is one that needs more than 2 GiB.
  args=(-runs="$runs" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
        -artifact_prefix="$work/artifacts/$t/")
  [ "$seconds" -gt 0 ] && args+=(-max_total_time="$seconds")
  [ -f "$source_dir/fuzz/$t.dict" ] && args+=(-dict="$source_dir/fuzz/$t.dict")
  # A target's own flags (fuzz/NAME.options: one a line, # comments), e.g. the input size that
  # covers its format, so that time is not spent on ever longer inputs.
  if [ -f "$source_dir/fuzz/$t.options" ]; then
    while read -r flag; do args+=("$flag"); done < <(grep -v '^[[:space:]]*\(#\|$\)' "$source_dir/fuzz/$t.options")
  fi
  echo "fuzz: $t (log: $work/$t.log)"
  if ! nice -n 10 "$build/fuzz/$t" "${args[@]}" "$work/corpus/$t" "$source_dir/fuzz/corpus/$t" \
      "$source_dir/fuzz/regressions/$t" >"$work/$t.log" 2>&1; then
    echo "fuzz: $t found something: see $work/$t.log and $work/artifacts/$t/"
    found=1
  fi
  grep -E '^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units' "$work/$t.log" || true
done
exit $found
