# Sourced by the shell tests: fail with a message, and run a command expecting an exit code.
fail() { echo "FAIL: $*"; exit 1; }
# Runs the rest of the line, expecting exit code $1; its stderr is in $err.
expect_exit() {
  local want=$1
  shift
  err=$("$@" 2>&1 >/dev/null)
  local rc=$?
  [ "$rc" -eq "$want" ] || fail "exit $rc, not $want: $* ($err)"
}
# The recorded facts of `replay inspect`'s text in file $1: without what re-execution
# regenerates, and each tree node's line cut to its id, name and recorded status (the parameters
# shown are today's leaves', which may have gained some since a fixture was made).
recorded() { grep -v "regenerated" "$1" | sed -E 's/^( *\[[0-9]+\] [^ ]+).* (-> .*)$/\1 \2/'; }
# Every CSV table in the folder $1 is byte for byte the same file in the folder $2, and there are
# $3 of them.
same_tables() {
  local expected n=0
  for expected in "$1"/*.csv; do
    cmp -s "$expected" "$2/$(basename "$expected")" ||
      fail "report table $(basename "$expected") differs from the release's"
    n=$((n + 1))
  done
  [ "$n" -eq "$3" ] || fail "expected $3 tables, compared $n"
}
