#!/usr/bin/env python3
"""Zephyr module check, offline (run with the venv's python: pyyaml, kconfiglib, west).

    check_zephyr_module.py --repo REPO --work DIR --west WEST

1. zephyr/module.yml against the Zephyr module schema (the keys and types of
   zephyr/scripts/zephyr_module.py's schema, written here): name, build.cmake a folder with a
   CMakeLists.txt, build.kconfig a file, nothing unknown.
2. zephyr/Kconfig through kconfiglib (the parser Zephyr uses): no warning, the documented
   symbols exist as bools, every CONFIG_ that zephyr/CMakeLists.txt reads is defined.
3. For four configurations evaluated by kconfiglib (IMUQ off; IMUQ on; IMUQ_FIXED_ONLY;
   IMUQ_CAN off), zephyr/CMakeLists.txt through test/cmake/zephyr_check.cmake (emulated
   zephyr_library_* calls, host build, a program linked and run): the library's sources must
   be the lists of sources.mk that the configuration selects, parsed here independently.
4. The west.yml block of README.md's "Install" section, in a workspace made by
   `west init -l`, passes `west manifest --validate` and lists imuq at its path."""
import argparse
import os
import re
import subprocess
import sys

import kconfiglib
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ecosys_util import install_block, mk_lists  # noqa: E402

BUILD_KEYS = {"cmake": str, "kconfig": str, "cmake-ext": bool, "kconfig-ext": bool,
              "sysbuild-cmake": str, "sysbuild-kconfig": str, "sysbuild-cmake-ext": bool,
              "sysbuild-kconfig-ext": bool, "depends": list, "settings": dict}
SETTINGS_KEYS = ("board_root", "dts_root", "snippet_root", "soc_root", "arch_root",
                 "module_ext_root", "sca_root")
TOP_KEYS = {"name": str, "build": dict, "samples": list, "tests": list, "boards": list,
            "blobs": list, "security": dict, "package-managers": dict}
SYMBOLS = ("IMUQ", "IMUQ_FIXED_ONLY", "IMUQ_DUALQUAT", "IMUQ_CAN")




def check_module_yml(repo, problems):
    with open(os.path.join(repo, "zephyr", "module.yml"), encoding="utf-8") as f:
        m = yaml.safe_load(f)
    if not isinstance(m, dict):
        problems.append("module.yml: not a mapping")
        return
    for k, v in m.items():
        if k not in TOP_KEYS:
            problems.append(f"module.yml: unknown key {k}")
        elif not isinstance(v, TOP_KEYS[k]):
            problems.append(f"module.yml: {k} must be a {TOP_KEYS[k].__name__}")
    if not re.match(r"^[A-Za-z0-9_-]+$", str(m.get("name", ""))):
        problems.append("module.yml: name missing or not [A-Za-z0-9_-]+")
    b = m.get("build", {})
    for k, v in b.items():
        if k not in BUILD_KEYS:
            problems.append(f"module.yml: unknown key build.{k}")
        elif not isinstance(v, BUILD_KEYS[k]):
            problems.append(f"module.yml: build.{k} must be a {BUILD_KEYS[k].__name__}")
    for k in b.get("settings", {}):
        if k not in SETTINGS_KEYS:
            problems.append(f"module.yml: unknown key build.settings.{k}")
    if not os.path.isfile(os.path.join(repo, b.get("cmake", "-"), "CMakeLists.txt")):
        problems.append("module.yml: build.cmake is not a folder with a CMakeLists.txt")
    if not os.path.isfile(os.path.join(repo, b.get("kconfig", "-"))):
        problems.append("module.yml: build.kconfig is not a file")
    return m


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repo", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--west")
    ap.add_argument("--module-yml-only", action="store_true",
                    help="only step 1 (for the checker's own negative tests)")
    a = ap.parse_args()
    repo = os.path.abspath(a.repo)
    if a.module_yml_only:
        problems = []
        check_module_yml(repo, problems)
        for p in problems:
            print("check_zephyr_module: " + p)
        sys.exit(1 if problems else 0)
    work = os.path.abspath(a.work)
    os.makedirs(work, exist_ok=True)
    problems = []

    # 1. module.yml
    check_module_yml(repo, problems)

    # 2. Kconfig
    kpath = os.path.join(repo, "zephyr", "Kconfig")
    kconf = kconfiglib.Kconfig(kpath, warn_to_stderr=False)
    for w in kconf.warnings:
        problems.append("Kconfig: " + w)
    for s in SYMBOLS:
        sym = kconf.syms.get(s)
        if sym is None or sym.type != kconfiglib.BOOL or not sym.nodes[0].prompt:
            problems.append(f"Kconfig: {s} is not a bool with a prompt")
    with open(os.path.join(repo, "zephyr", "CMakeLists.txt"), encoding="utf-8") as f:
        used = set(re.findall(r"CONFIG_([A-Z0-9_]+)", f.read()))
    for s in sorted(used):
        if s not in kconf.syms or not kconf.syms[s].nodes:
            problems.append(f"zephyr/CMakeLists.txt reads CONFIG_{s}, which zephyr/Kconfig does not define")

    # 3. configurations -> emulated Zephyr build
    lists = mk_lists(os.path.join(repo, "sources.mk"))
    status = [s for s in lists["IMUQ_SRCS_CORE"] if s.endswith("/status.c") or s == "status.c"]
    can_lists = ("IMUQ_SRCS_CAN", "IMUQ_SRCS_BUS_FIXED", "IMUQ_SRCS_BUS_F32")  # CONFIG_IMUQ_CAN
    full = [s for k, v in lists.items() if k.startswith("IMUQ_SRCS_")
            and k not in can_lists + ("IMUQ_SRCS_DUALQUAT",) for s in v]
    can = [s for k in can_lists for s in lists.get(k, [])]
    fixed = status + lists["IMUQ_SRCS_FIXED"] + lists["IMUQ_SRCS_FILTER_FIXED"] + lists["IMUQ_SRCS_ROBUST_FIXED"]
    cases = [
        ("off", {}, None, None),
        ("default", {"IMUQ": 2}, full + can + lists["IMUQ_SRCS_DUALQUAT"], "app_f32.c"),
        ("fixed-only", {"IMUQ": 2, "IMUQ_FIXED_ONLY": 2}, fixed, "app_q30.c"),
        ("no-can", {"IMUQ": 2, "IMUQ_CAN": 0}, full + lists["IMUQ_SRCS_DUALQUAT"], "app_f32.c"),
    ]
    for name, values, want, app in cases:
        kconf.unset_values()
        for s, v in values.items():
            kconf.syms[s].set_value(v)
        enabled = [s for s in SYMBOLS if kconf.syms[s].tri_value == 2]
        cfg = os.path.join(work, f"{name}.cmake")
        with open(cfg, "w", encoding="utf-8") as f:
            f.write("".join(f"set(CONFIG_{s} y)\n" for s in enabled))
        cwork = os.path.join(work, name)
        r = subprocess.run(["cmake", f"-DIMUQ_DIR={repo}", f"-DWORK={cwork}", f"-DCONFIG_CMAKE={cfg}",
                            f"-DAPP={app or 'app_f32.c'}", "-P",
                            os.path.join(repo, "test", "cmake", "zephyr_check.cmake")],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            problems.append(f"config {name}: emulated build failed:\n{r.stdout}")
            continue
        srcs_file = os.path.join(cwork, "sources.txt")
        if want is None:
            if os.path.exists(srcs_file):
                problems.append(f"config {name}: a library was built with CONFIG_IMUQ off")
            print(f"check_zephyr_module: config {name}: no library")
            continue
        with open(srcs_file, encoding="utf-8") as f:
            got = sorted(os.path.relpath(p, repo).replace(os.sep, "/") for p in f.read().split(";") if p)
        if got != sorted(want):
            problems.append(f"config {name} ({', '.join(enabled)}): sources {got} != sources.mk's {sorted(want)}")
        out = [ln for ln in r.stdout.splitlines() if "zephyr emulation:" in ln]
        print(f"check_zephyr_module: config {name} ({' '.join('CONFIG_' + e for e in enabled)}): "
              f"{len(got)} sources as sources.mk; {out[-1].split('zephyr emulation: ')[-1] if out else ''}")

    # 4. west
    ws = os.path.join(work, "ws")
    os.makedirs(os.path.join(ws, "app"), exist_ok=True)
    block = install_block(os.path.join(repo, "README.md"), "Zephyr", "yaml")
    manifest = yaml.safe_load(block)
    manifest["manifest"]["self"] = {"path": "app"}
    with open(os.path.join(ws, "app", "west.yml"), "w", encoding="utf-8") as f:
        yaml.safe_dump(manifest, f, sort_keys=False)
    env = dict(os.environ, WEST_CONFIG_GLOBAL=os.path.join(ws, "no-global-config"))
    if not os.path.isdir(os.path.join(ws, ".west")):
        r = subprocess.run([os.path.abspath(a.west), "init", "-l", "app"], cwd=ws, env=env,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            problems.append("west init -l: " + r.stdout)
    r = subprocess.run([os.path.abspath(a.west), "manifest", "--validate"], cwd=ws, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        problems.append("west manifest --validate: " + r.stdout)
    r2 = subprocess.run([os.path.abspath(a.west), "list", "-f", "{name} {path}"], cwd=ws, env=env,
                        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if "imuq modules/lib/imuq" not in r2.stdout.splitlines():
        problems.append("west list does not show imuq at modules/lib/imuq: " + r2.stdout)
    rev = [p.get("revision") for p in manifest["manifest"].get("projects", []) if p.get("name") == "imuq"]
    version = re.search(r"^project\(imuq VERSION ([0-9.]+)", open(os.path.join(repo, "CMakeLists.txt")).read(), re.M)
    if not rev or not version or rev[0] != "v" + version.group(1):
        problems.append(f"README west.yml revision {rev} is not v<project version>")

    for p in problems:
        print("check_zephyr_module: " + p)
    if problems:
        sys.exit(1)
    print("check_zephyr_module: module.yml schema, Kconfig (kconfiglib, no warning), 4 configurations "
          "built, README west.yml: west manifest --validate OK")


if __name__ == "__main__":
    main()
