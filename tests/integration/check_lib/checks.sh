# Shared by integration tests' run.sh (this folder has no run.sh: not a test itself; checks.py is the
# same for their Python checks).
#   source "$here/../check_lib/checks.sh"
#   enter_scratch_dir              # a new temporary directory, removed at exit, made current
#   check $(( cond )) "what was compared with what"
#   report NAME                    # prints the verdict; exits 1 if a check failed
fails=0
enter_scratch_dir() {
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
  cd "$work" || exit 1
}
check() { if [[ "$1" == 1 ]]; then echo "ok   $2"; else echo "FAIL $2"; fails=$((fails + 1)); fi; }
report() {
  if [[ "$fails" == 0 ]]; then echo "$1: all checks passed"; else echo "$1: $fails check(s) failed"; exit 1; fi
}
