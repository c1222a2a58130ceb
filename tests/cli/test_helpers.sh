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
