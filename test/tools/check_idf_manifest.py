#!/usr/bin/env python3
"""ESP-IDF component manifest check, offline, with Espressif's idf-component-manager (PyPI).

    check_idf_manifest.py --repo REPO --work DIR --compote COMPOTE --version X.Y.Z

`compote component pack --name imuq` on a copy of the repository: the manager loads and
validates idf_component.yml (its schema) and applies its file filters. The archive must then
hold exactly what the component build needs and documents: CMakeLists.txt, sources.mk,
cmake/, the library sources and internal headers of src/, the public headers, docs/,
idf_component.yml, LICENSE and README.md. The manifest's version must be the CMake project
version and its licence MIT (the LICENSE text). The ESP-IDF block of README.md's "Install"
section (a project's main/idf_component.yml) must pass the manager's manifest model and
name this repository and version."""
import argparse
import glob
import os
import re
import subprocess
import sys
import tarfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ecosys_util import copy_repo, install_block, library_files  # noqa: E402




def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repo", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--compote", required=True)
    ap.add_argument("--version", required=True)
    a = ap.parse_args()
    repo = os.path.abspath(a.repo)
    copy = os.path.join(os.path.abspath(a.work), "copy")
    copy_repo(repo, copy)
    env = dict(os.environ, IDF_COMPONENT_MANAGER_CACHE_PATH=os.path.join(a.work, "cache"))
    r = subprocess.run([os.path.abspath(a.compote), "component", "pack", "--name", "imuq"], cwd=copy, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        print(r.stdout)
        sys.exit("check_idf_manifest: compote component pack failed")
    archive = os.path.join(copy, "dist", f"imuq_{a.version}.tgz")
    problems = []
    if not os.path.isfile(archive):
        sys.exit(f"check_idf_manifest: no {os.path.relpath(archive, copy)} (version mismatch?): "
                 f"{os.listdir(os.path.join(copy, 'dist'))}")
    want = {"CMakeLists.txt", "sources.mk", "idf_component.yml", "LICENSE", "README.md"}
    want |= library_files(repo)
    for pattern in ("cmake/**/*", "docs/**/*"):
        for p in glob.glob(os.path.join(repo, pattern), recursive=True):
            if os.path.isfile(p):
                want.add(os.path.relpath(p, repo).replace(os.sep, "/"))
    with tarfile.open(archive) as t:
        got = {m.name[2:] if m.name.startswith("./") else m.name for m in t.getmembers() if m.isfile()}
        manifest = t.extractfile("./idf_component.yml" if "./idf_component.yml" in t.getnames()
                                 else "idf_component.yml").read().decode("utf-8")
    for f in sorted(want - got):
        problems.append(f"missing from the component: {f}")
    for f in sorted(got - want):
        problems.append(f"in the component but not needed by it: {f}")
    if not re.search(r'^version:\s*"?%s"?\s*$' % re.escape(a.version), manifest, re.M):
        problems.append(f"the packed manifest's version is not {a.version}")
    if not re.search(r'^license:\s*"?MIT"?\s*$', manifest, re.M):
        problems.append("license is not MIT")
    with open(os.path.join(repo, "LICENSE"), encoding="utf-8") as f:
        if not f.read().startswith("MIT License"):
            problems.append("LICENSE is not the MIT licence")
    # the README block, as a user's project manifest
    from idf_component_tools.manifest.models import Manifest
    block = yaml.safe_load(install_block(os.path.join(repo, "README.md"), "ESP-IDF", "yaml"))
    errors = Manifest.validate_manifest(block)
    for e in errors:
        problems.append(f"README ESP-IDF block: {e}")
    dep = (block.get("dependencies") or {}).get("imuq") or {}
    with open(os.path.join(repo, "idf_component.yml"), encoding="utf-8") as f:
        own = yaml.safe_load(f)
    if dep.get("version") != "v" + a.version or dep.get("git") != own.get("repository"):
        problems.append(f"README ESP-IDF block: {dep} is not git {own.get('repository')} version v{a.version}")

    for p in problems:
        print("check_idf_manifest: " + p)
    if problems:
        sys.exit(1)
    print(f"check_idf_manifest: compote component pack -> imuq_{a.version}.tgz, manifest valid, "
          f"{len(got)} files = CMakeLists.txt + sources.mk + cmake/ + src/ + include/ + docs/ + manifest, licence MIT; "
          "README block valid")


if __name__ == "__main__":
    main()
