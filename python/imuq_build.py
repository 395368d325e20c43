"""The library's source list, read from sources.mk (used by setup.py; tested by
tests/test_build.py). Understands the forms a Makefile variable list takes there: NAME := a b,
NAME += c, backslash continuations, comments, $(VAR) references and $(addprefix p,words)."""
import re


def library_sources(mk_path):
    """The IMUQ_SRCS_* lists of sources.mk, with $(VAR) and $(addprefix p,w) expanded."""
    text = open(mk_path, encoding="utf-8").read().replace("\\\n", " ")
    var = {}
    for line in text.splitlines():
        m = re.match(r"^\s*([A-Za-z0-9_]+)\s*[:+]?=\s*(.*)$", line)
        if m and not line.lstrip().startswith("#"):
            name, value = m.group(1), m.group(2).split("#")[0].strip()
            op = re.match(r"^\s*[A-Za-z0-9_]+\s*(\+?)", line).group(1)
            var[name] = (var.get(name, "") + " " + value) if op else value

    def expand(s, depth=0):
        if depth > 20:
            raise RuntimeError("sources.mk: recursive variable")
        s = re.sub(r"\$\(addprefix ([^,]+),([^)]*)\)",
                   lambda m: " ".join(m.group(1).strip() + w for w in expand(m.group(2), depth + 1).split()),
                   s)
        return re.sub(r"\$\(([A-Za-z0-9_]+)\)", lambda m: expand(var.get(m.group(1), ""), depth + 1), s)

    srcs = []
    for name in var:
        if name.startswith("IMUQ_SRCS_"):
            for w in expand(var[name]).split():
                if w.endswith(".c") and w not in srcs:
                    srcs.append(w)
    if not srcs:
        raise RuntimeError("sources.mk lists no IMUQ_SRCS_* sources")
    return srcs
