#!/usr/bin/env bash
# `vsss export --mcap` end to end, as a user runs it: the file is written (magic at both ends) and
# the summary printed with the channels; an existing file is refused without --force (exit 2, the
# option named) and survives byte for byte, then replaced with --force; a window exports only its
# frames; --to before --from and a window past the match are errors (exit 2), leaving no file and
# no OUT.partial. The file's content is checked by tests/mcap (an independent reader).
set -u
vsss=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
. "$(dirname "$0")/test_helpers.sh"

"$vsss" simulate --seed 3 --duration 5 --out "$dir/m.vsslog" >/dev/null || fail "simulate"
out=$("$vsss" export "$dir/m.vsslog" --mcap "$dir/m.mcap") || fail "export: $out"
grep -q "^export: 300 frames" <<<"$out" || fail "summary: $out"
grep -q "/robots *foxglove.SceneUpdate *300" <<<"$out" || fail "channel list: $out"
[ "$(head -c 8 "$dir/m.mcap" | od -An -tx1 | tr -d ' \n')" = "894d434150300d0a" ] || fail "magic"
[ "$(tail -c 8 "$dir/m.mcap" | od -An -tx1 | tr -d ' \n')" = "894d434150300d0a" ] || fail "end magic"

cp "$dir/m.mcap" "$dir/before.mcap"
expect_exit 2 "$vsss" export "$dir/m.vsslog" --mcap "$dir/m.mcap" --from 1 --to 2
grep -q -- "--mcap" <<<"$err" && grep -q -- "--force" <<<"$err" || fail "refusal message: $err"
cmp -s "$dir/m.mcap" "$dir/before.mcap" || fail "the existing file was changed"
out=$("$vsss" export "$dir/m.vsslog" --mcap "$dir/m.mcap" --from 1 --to 2 --force) ||
  fail "--force: $out"
grep -q "^export: 61 frames (1.00 s to 2.00 s)" <<<"$out" || fail "window: $out"
cmp -s "$dir/m.mcap" "$dir/before.mcap" && fail "--force did not replace the file"

expect_exit 2 "$vsss" export "$dir/m.vsslog" --mcap "$dir/w.mcap" --from 3 --to 2
grep -q "before --from" <<<"$err" || fail "--to before --from: $err"
expect_exit 2 "$vsss" export "$dir/m.vsslog" --mcap "$dir/w.mcap" --from 100
grep -q "no frame" <<<"$err" || fail "empty window: $err"
[ ! -e "$dir/w.mcap" ] && [ ! -e "$dir/w.mcap.partial" ] || fail "a failed export left a file"
expect_exit 2 "$vsss" export "$dir/nothing.vsslog" --mcap "$dir/w.mcap"
echo ok
