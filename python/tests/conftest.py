"""Shared fixtures: the repository around python/ (for imuq-replay and test/data) and the
team's BROAD copy next to it (../shared/data/broad, optional: those tests skip without it)."""
import os
import shutil
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
EXCERPT = os.path.join(REPO, "test", "data", "broad_07_excerpt.csv")
BROAD_DIR = os.path.abspath(os.path.join(REPO, "..", "shared", "data", "broad"))


def in_repo():
    return os.path.isfile(os.path.join(REPO, "sources.mk")) and os.path.isfile(EXCERPT)


@pytest.fixture(scope="session")
def replay_bin():
    """build/bin/imuq-replay, built with make when missing (the C tool the package must match)."""
    if not in_repo():
        pytest.skip("not inside the imuq repository (no imuq-replay to compare with)")
    if shutil.which("make") is None:
        pytest.skip("make not found")
    exe = os.path.join(REPO, "build", "bin", "imuq-replay")
    subprocess.run(["make", "-s", "-C", REPO, "-j2", "build/bin/imuq-replay"], check=True,
                   stdout=subprocess.DEVNULL)
    assert os.access(exe, os.X_OK)
    return exe
