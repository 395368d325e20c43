#!/usr/bin/env python3
"""Checks an unpacked Arduino library (the output of `make arduino`) against the Arduino
library specification (arduino.github.io/arduino-cli/latest/library-specification/, format
1.5), the rules arduino-lint applies that matter for the Library Manager, and imuq's own tree.

    check_arduino_library.py LIBDIR --repo REPO --version X.Y.Z

Prints every problem and exits 1 if there is one; prints a one-line summary otherwise."""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ecosys_util import install_block, mk_lists  # noqa: E402

REQUIRED = ("name", "version", "author", "maintainer", "sentence", "paragraph", "category",
            "url", "architectures")
KNOWN = REQUIRED + ("depends", "dot_a_linkage", "includes", "precompiled", "ldflags", "license")
CATEGORIES = ("Display", "Communication", "Signal Input/Output", "Sensors", "Device Control",
              "Timing", "Data Storage", "Data Processing", "Other")
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9 _.\-]{0,62}$")
SEMVER_RE = re.compile(r"^(0|[1-9]\d*)\.(0|[1-9]\d*)\.(0|[1-9]\d*)"
                       r"(-[0-9A-Za-z-]+(\.[0-9A-Za-z-]+)*)?(\+[0-9A-Za-z-]+(\.[0-9A-Za-z-]+)*)?$")
SKETCH_RE = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.\-]{0,62}$")
ARCH_RE = re.compile(r"^(\*|[a-z0-9_]+)$")




def parse_properties(path, problems):
    props = {}
    with open(path, "rb") as f:
        raw = f.read()
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        problems.append("library.properties is not UTF-8")
        return props
    if text.startswith("\ufeff"):
        problems.append("library.properties starts with a byte-order mark")
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if "=" not in line:
            problems.append(f"library.properties:{n}: not key=value: {line!r}")
            continue
        k, v = line.split("=", 1)
        if k != k.strip():
            problems.append(f"library.properties:{n}: spaces around the key {k.strip()!r}")
        k = k.strip()
        if k in props:
            problems.append(f"library.properties:{n}: {k} given twice")
        props[k] = v.strip()
    return props


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("libdir")
    ap.add_argument("--repo", required=True)
    ap.add_argument("--version", required=True)
    a = ap.parse_args()
    lib, problems = a.libdir, []
    prop_path = os.path.join(lib, "library.properties")
    if not os.path.isfile(prop_path):
        sys.exit("check_arduino_library: no library.properties at the library root")
    props = parse_properties(prop_path, problems)

    # -- fields
    for k in REQUIRED:
        if not props.get(k):
            problems.append(f"required field {k} missing or empty")
    for k in props:
        if k not in KNOWN:
            problems.append(f"unknown field {k}")
    name = props.get("name", "")
    if name and not NAME_RE.match(name):
        problems.append(f"name {name!r}: letters, digits, space, _ . - only, first a letter or digit, 63 at most")
    if name.lower().startswith("arduino"):
        problems.append("name: the 'Arduino' prefix is reserved for official libraries")
    ver = props.get("version", "")
    if ver and not SEMVER_RE.match(ver):
        problems.append(f"version {ver!r} is not semver (X.Y.Z)")
    if ver != a.version:
        problems.append(f"version {ver!r} differs from the project version {a.version!r} (CMakeLists.txt)")
    if props.get("category") and props["category"] not in CATEGORIES:
        problems.append(f"category {props['category']!r} is not one of {', '.join(CATEGORIES)}")
    if props.get("url") and not re.match(r"^https?://", props["url"]):
        problems.append("url must be http(s)://")
    for arch in [x.strip() for x in props.get("architectures", "").split(",")]:
        if not ARCH_RE.match(arch):
            problems.append(f"architectures: bad entry {arch!r}")
    if props.get("sentence", "") == props.get("paragraph", "x"):
        problems.append("paragraph repeats the sentence")
    if props.get("dot_a_linkage", "false") not in ("true", "false"):
        problems.append("dot_a_linkage must be true or false")
    if props.get("precompiled", "false") not in ("true", "false", "full"):
        problems.append("precompiled must be true, false or full")

    # -- layout (1.5 format: sources in src/, compiled recursively; nothing compiled at the root)
    src = os.path.join(lib, "src")
    if not os.path.isdir(src):
        problems.append("no src/ folder")
    for entry in os.listdir(lib):
        if os.path.splitext(entry)[1] in (".c", ".cpp", ".h", ".S", ".ino"):
            problems.append(f"{entry} at the library root is ignored by the 1.5 format")
    if os.path.isdir(os.path.join(lib, "utility")):
        problems.append("utility/ is only for the 1.0 format (no src/)")
    for inc in [x.strip() for x in props.get("includes", "").split(",") if x.strip()]:
        if not os.path.isfile(os.path.join(src, inc)):
            problems.append(f"includes: src/{inc} does not exist")

    # -- the sources are exactly imuq's: sources.mk's library lists, its headers, nothing else
    lists = mk_lists(os.path.join(a.repo, "sources.mk"))
    want_c = set()
    for k, v in lists.items():
        if k.startswith("IMUQ_SRCS_"):
            want_c.update(v)
    got_c, got_h = set(), set()
    for root, _dirs, files in os.walk(src):
        for fn in files:
            rel = os.path.relpath(os.path.join(root, fn), lib).replace(os.sep, "/")
            ext = os.path.splitext(fn)[1]
            if ext in (".c", ".cpp", ".S", ".s"):
                got_c.add(rel)
            elif ext == ".h":
                got_h.add(rel)
            else:
                problems.append(f"{rel}: not a source or header")
    for f in sorted(want_c - got_c):
        problems.append(f"{f} (sources.mk) is missing from src/")
    for f in sorted(got_c - want_c):
        problems.append(f"{f} is compiled by Arduino but is not a library source of sources.mk")
    want_pub = {"src/imuq/" + os.path.basename(h) for h in lists.get("IMUQ_HDRS", [])}
    for f in sorted(want_pub - got_h):
        problems.append(f"public header {f} missing")
    for f in sorted(got_h):
        if f.startswith("src/imuq/") and f not in want_pub:
            problems.append(f"{f} is not a public header of sources.mk")
    if not lists.get("IMUQ_HDRS"):
        problems.append("sources.mk has no IMUQ_HDRS list")
    for h in sorted(got_h | got_c):
        with open(os.path.join(lib, h), encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if m:
                    here = os.path.normpath(os.path.join(os.path.dirname(os.path.join(lib, h)), m.group(1)))
                    top = os.path.normpath(os.path.join(src, m.group(1)))
                    if not (os.path.isfile(here) or os.path.isfile(top)):
                        problems.append(f"{h}:{n}: #include \"{m.group(1)}\" resolves neither next to it nor in src/")

    # -- examples: examples/<Name>/<Name>.ino
    ex = os.path.join(lib, "examples")
    sketches = []
    if not os.path.isdir(ex):
        problems.append("no examples/ folder")
    else:
        for d in sorted(os.listdir(ex)):
            p = os.path.join(ex, d)
            if not os.path.isdir(p):
                problems.append(f"examples/{d}: not a sketch folder")
                continue
            if not SKETCH_RE.match(d):
                problems.append(f"examples/{d}: invalid sketch name")
            inos = [f for f in os.listdir(p) if f.endswith(".ino") or f.endswith(".pde")]
            if inos != [d + ".ino"]:
                problems.append(f"examples/{d}: must hold exactly {d}.ino (has {inos})")
            sketches.append(d)
    if len(sketches) < 1:
        problems.append("no example sketch")

    # README.md's Arduino block names the zip `make arduino` writes
    block = install_block(os.path.join(a.repo, "README.md"), "Arduino", "sh")
    if f"build/arduino/imuq-{a.version}.zip" not in block or "make arduino" not in block:
        problems.append(f"README Arduino block does not name make arduino -> build/arduino/imuq-{a.version}.zip")

    for p in problems:
        print("check_arduino_library: " + p)
    if problems:
        sys.exit(1)
    print(f"check_arduino_library: {name} {ver}: fields, src/ layout ({len(got_c)} sources = "
          f"sources.mk, {len(want_pub)} public headers), includes, {len(sketches)} examples OK")


if __name__ == "__main__":
    main()
