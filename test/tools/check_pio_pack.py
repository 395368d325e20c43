#!/usr/bin/env python3
"""PlatformIO check of library.json, offline (run with the venv's python, PlatformIO installed).

    check_pio_pack.py --repo REPO --work DIR --pio PIO --version X.Y.Z

1. `pio pkg pack` on a copy of the repository whose library.json lacks the "license" field
   (pack validates the manifest; its licence check needs the online SPDX list).
2. The tarball holds exactly: library.json, library.properties, LICENSE, README.md, the library sources of
   sources.mk (the src/ tree as PlatformIO builds it, recursively) with their internal headers,
   the public headers of sources.mk, and the Arduino-style example sketches.
3. The licence on its own: library.json declares "MIT", LICENSE is the MIT text, and the real
   library.json (licence included) passes PlatformIO's own ManifestSchema with only the SPDX
   download replaced by the identifier LICENSE matches.
4. What PlatformIO reads: version = the CMake project version, frameworks and platforms "*",
   -fno-math-errno in build.flags, srcDir src, includeDir include, every example listed.
5. README.md's PlatformIO block: lib_deps names library.json's repository at v<version>."""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tarfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ecosys_util import copy_repo, install_block, library_files  # noqa: E402

MIT_LINES = ("MIT License", "Permission is hereby granted, free of charge, to any person obtaining a copy")




def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repo", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--pio", required=True)
    ap.add_argument("--version", required=True)
    a = ap.parse_args()
    repo = os.path.abspath(a.repo)
    problems = []
    with open(os.path.join(repo, "library.json"), encoding="utf-8") as f:
        manifest = json.load(f)

    # 1. pack a copy without the licence field
    copy = os.path.join(a.work, "copy")
    copy_repo(repo, copy)
    stripped = dict(manifest)
    stripped.pop("license", None)
    with open(os.path.join(copy, "library.json"), "w", encoding="utf-8") as f:
        json.dump(stripped, f, indent=2)
    env = dict(os.environ, PLATFORMIO_CORE_DIR=os.path.join(a.work, "core"),
               PLATFORMIO_NO_ANSI="true", PLATFORMIO_SETTING_ENABLE_TELEMETRY="No",
               PLATFORMIO_SETTING_CHECK_PLATFORMIO_INTERVAL="3650")
    r = subprocess.run([os.path.abspath(a.pio), "pkg", "pack", "-o", a.work, copy], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        print(r.stdout)
        sys.exit("check_pio_pack: pio pkg pack failed")
    tarballs = glob.glob(os.path.join(a.work, "*.tar.gz"))
    if len(tarballs) != 1:
        sys.exit(f"check_pio_pack: expected one tarball, found {tarballs}")
    tarball = tarballs[0]
    want_name = f"{manifest['name']}-{a.version}.tar.gz"
    if os.path.basename(tarball) != want_name:
        problems.append(f"tarball {os.path.basename(tarball)}, expected {want_name}")

    # 2. exact contents
    want = {"library.json", "library.properties", "LICENSE", "README.md"}  # pio adds every manifest
    want |= library_files(repo)
    for ex in manifest.get("examples", []):
        for fn in ex.get("files", []):
            want.add(f"{ex['base']}/{fn}")
    with tarfile.open(tarball) as t:
        got = {m.name for m in t.getmembers() if m.isfile()}
        packed_manifest = json.load(t.extractfile("library.json")) if "library.json" in got else {}
    for f in sorted(want - got):
        problems.append(f"missing from the package: {f}")
    for f in sorted(got - want):
        problems.append(f"in the package but not part of the library: {f}")
    sketches = {os.path.relpath(p, repo) for p in glob.glob(os.path.join(repo, "examples", "*", "*.ino"))}
    for s in sorted(sketches - got):
        problems.append(f"example {s} is not listed in library.json")

    # 3. the licence, separately
    if manifest.get("license") != "MIT":
        problems.append(f"library.json license is {manifest.get('license')!r}, LICENSE is MIT")
    with open(os.path.join(repo, "LICENSE"), encoding="utf-8") as f:
        text = f.read()
    if not text.startswith(MIT_LINES[0]) or MIT_LINES[1] not in text:
        problems.append("LICENSE is not the MIT licence text")
    from platformio.package.manifest import schema as pio_schema
    pio_schema.ManifestSchema.load_spdx_licenses = staticmethod(lambda: {"licenses": [{"licenseId": "MIT"}]})
    from platformio.package.manifest.parser import ManifestParserFactory
    parsed = ManifestParserFactory.new_from_file(os.path.join(repo, "library.json")).as_dict()
    try:
        errors = pio_schema.ManifestSchema().validate(parsed)
    except Exception as exc:  # ManifestValidationError: the schema raises instead of returning
        errors = str(exc).splitlines()[0]
    if errors:
        problems.append(f"ManifestSchema (with the licence): {errors}")
    if packed_manifest.get("license"):
        problems.append("the packed copy still has a license field")

    # 4. what PlatformIO will read
    if parsed.get("version") != a.version:
        problems.append(f"version {parsed.get('version')} differs from CMakeLists.txt's {a.version}")
    if parsed.get("frameworks") != ["*"] or parsed.get("platforms") != ["*"]:
        problems.append(f"frameworks/platforms are {parsed.get('frameworks')}/{parsed.get('platforms')}, want *")
    build = parsed.get("build", {})
    if "-fno-math-errno" not in build.get("flags", []):
        problems.append("build.flags lacks -fno-math-errno")
    if build.get("srcDir") != "src" or build.get("includeDir") != "include":
        problems.append("build.srcDir/includeDir must be src/include")
    # 5. the README block
    block = install_block(os.path.join(repo, "README.md"), "PlatformIO", "ini")
    deps = re.findall(r"^lib_deps\s*=\s*(\S+)", block, re.M)
    want_dep = f"{manifest.get('repository', {}).get('url')}#v{a.version}"
    if deps != [want_dep]:
        problems.append(f"README PlatformIO block: lib_deps {deps}, expected [{want_dep}]")

    for p in problems:
        print("check_pio_pack: " + p)
    if problems:
        sys.exit(1)
    print(f"check_pio_pack: pio pkg pack -> {os.path.basename(tarball)}: {len(got)} files = the library "
          f"({len([g for g in got if g.endswith('.c')])} sources of sources.mk, headers, "
          f"{len(manifest.get('examples', []))} examples, LICENSE); licence MIT checked against LICENSE "
          "and PlatformIO's ManifestSchema; README block OK")


if __name__ == "__main__":
    main()
