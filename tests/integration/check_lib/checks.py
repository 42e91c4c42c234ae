"""Shared by the Python checks of integration tests (the twin of checks.sh):
    from checks import check, report     # run.sh: PYTHONPATH="$here/../check_lib" python3 - <<'PY'
    check(ok, "what was compared with what")
    report(NAME)                           # prints the counts; exits 1 if a check failed
"""
import sys

passes = fails = 0


def check(ok, what):
    global passes, fails
    print(("ok   " if ok else "FAIL ") + what)
    passes += bool(ok)
    fails += not ok


def report(name):
    print(f"{name}: {passes} passed, {fails} failed")
    sys.exit(1 if fails else 0)
