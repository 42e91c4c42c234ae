"""Minimal reader of OpenFOAM ASCII field files (for the idemfoam_* integration tests).

internal(path)       -> numpy array of the internalField (N,) or (N, 3)
patch(path, name)    -> numpy array of a patch's 'value' entry (uniform values broadcast to
                        n_faces if given)
numbers(path)        -> every number after the FoamFile header, in file order (for
                        whole-file comparisons of two runs of the same case)
Only ASCII format, scalar and vector fields (what the tests write).
"""
import re
import numpy as np

_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def _body(path):
    with open(path) as f:
        text = f.read()
    # drop comments and the FoamFile header
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    i = text.find("FoamFile")
    if i >= 0:
        j = text.find("}", i)
        text = text[j + 1:]
    return text


def _parse_value(s):
    """s starts right after the keyword (internalField / value)."""
    s = s.lstrip()
    if s.startswith("uniform"):
        s = s[len("uniform"):].lstrip()
        if s.startswith("("):
            vals = s[1:s.index(")")].split()
            return np.array([float(v) for v in vals]), True
        m = re.match(_NUM, s)
        return np.array(float(m.group(0))), True
    m = re.match(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", s)
    if not m:
        raise ValueError("cannot parse field value: " + s[:80])
    kind, n = m.group(1), int(m.group(2))
    rest = s[m.end():]
    if kind == "scalar":
        vals = re.findall(_NUM, rest[:rest.index(")")] if n else "")
        a = np.array([float(v) for v in vals[:n]])
    else:
        tuples = re.findall(r"\(([^()]*)\)", rest)[:n]
        a = np.array([[float(v) for v in t.split()] for t in tuples])
    if len(a) != n:
        raise ValueError("expected %d values, got %d" % (n, len(a)))
    return a, False


def internal(path):
    t = _body(path)
    i = t.index("internalField")
    a, _ = _parse_value(t[i + len("internalField"):])
    return a


def patch(path, name, n_faces=None):
    t = _body(path)
    m = re.search(r"\b" + re.escape(name) + r"\s*\{", t[t.index("boundaryField"):])
    if not m:
        raise KeyError("patch %s not in %s" % (name, path))
    start = t.index("boundaryField") + m.end()
    block = t[start:]
    depth, k = 1, 0
    while depth:
        if block[k] == "{":
            depth += 1
        elif block[k] == "}":
            depth -= 1
        k += 1
    block = block[:k]
    mv = re.search(r"\bvalue\b", block)
    if not mv:
        raise KeyError("patch %s of %s has no value entry" % (name, path))
    a, uniform = _parse_value(block[mv.end():])
    if uniform and n_faces is not None:
        a = np.broadcast_to(a, (n_faces,) + a.shape).copy()
    return a


def numbers(path):
    return np.array([float(v) for v in re.findall(_NUM, _body(path))])
