"""Shared helpers of the ecosystem checks (test/tools/check_*.py): the source lists of
sources.mk, the files a packaged library must hold, a clean copy of the repository to pack,
and the fenced blocks of README.md's "Install" section (each check tests the block a user
copies, not a copy of it)."""
import glob
import os
import re
import shutil


def mk_lists(path):
    """The "NAME := files" lists of sources.mk, as a dict of lists."""
    out = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"^(IMUQ_[A-Z0-9_]+)\s*:=\s*(.*)$", line)
            if m:
                out[m.group(1)] = m.group(2).split()
    return out


def library_files(repo):
    """Paths (relative, '/') of the library: every IMUQ_SRCS_* source of sources.mk, the
    public headers (IMUQ_HDRS) and the internal headers under src/."""
    lists = mk_lists(os.path.join(repo, "sources.mk"))
    files = set()
    for k, v in lists.items():
        if k.startswith("IMUQ_SRCS_"):
            files.update(v)
    files.update(lists.get("IMUQ_HDRS", []))
    for h in glob.glob(os.path.join(repo, "src", "**", "*.h"), recursive=True):
        files.add(os.path.relpath(h, repo).replace(os.sep, "/"))
    return files


def copy_repo(repo, dest):
    """A copy of the working tree without .git and build folders (what a clean clone holds)."""
    if os.path.exists(dest):
        shutil.rmtree(dest)
    shutil.copytree(repo, dest, ignore=shutil.ignore_patterns(".git", "build", "build-*", "__pycache__"))


def install_block(readme_path, heading, lang):
    """The first ```lang block under "### heading" of README.md (the text between the fences)."""
    with open(readme_path, encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"^### %s\n(.*?)(?=^### |^## |\Z)" % re.escape(heading), text, re.M | re.S)
    if not m:
        raise SystemExit(f"README.md: no '### {heading}' section")
    b = re.search(r"^```%s\n(.*?)^```" % re.escape(lang), m.group(1), re.M | re.S)
    if not b:
        raise SystemExit(f"README.md: no ```{lang} block under '### {heading}'")
    return b.group(1)
