"""Compares final states: prints max position and velocity differences of B against A."""
import sys
def state(path):
    lines = open(path).read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    return {int(l.split()[0]): list(map(float, l.split()[1:])) for l in lines}
a, b = state(sys.argv[1]), state(sys.argv[2])
if set(a) != set(b):
    print("atoms differ", len(a), len(b)); sys.exit(1)
dx = max(abs(a[k][d] - b[k][d]) for k in a for d in range(3))
dv = max(abs(a[k][d] - b[k][d]) for k in a for d in range(3, 6))
dw = max(abs(a[k][d] - b[k][d]) for k in a for d in range(6, 9))
print(f"{dx:.3e} {dv:.3e} {dw:.3e}")
