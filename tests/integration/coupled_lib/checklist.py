"""The checklist of the integration tests' Python checks: check(good, text) prints an ok or FAIL
line, finish(name) prints the verdict and exits 0 if every check passed, else 1."""
import sys

passed = True


def check(good, text):
    global passed
    passed &= bool(good)
    print("%-4s %s" % ("ok" if good else "FAIL", text))


def finish(name):
    print("%s: %s" % (name, "passed" if passed else "FAILED"))
    sys.exit(0 if passed else 1)
