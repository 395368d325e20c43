"""The package gives bit-identical estimates to the C tool imuq-replay (same library code):
on the committed BROAD excerpt always, and on the five BROAD development trials when the team's
copy (../shared/data/broad) is next to the repository (skipped otherwise)."""
import functools
import glob
import os
import subprocess

import numpy as np
import pytest

import imuq
from conftest import BROAD_DIR, EXCERPT

FILTERS = {
    "madgwick": imuq.MadgwickFilter,
    "madgwick-fixed": imuq.MadgwickFilterFixed,
    "robust": imuq.RobustFilter,
    "robust-fixed": imuq.RobustFilterFixed,
}


@functools.lru_cache(maxsize=None)
def load(path):
    """t, gyr, acc, mag (float64) of an imuq-replay input CSV."""
    with open(path, encoding="ascii") as f:
        cols = f.readline().strip().split(",")
    d = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    c = {name: d[:, i] for i, name in enumerate(cols)}
    stack = lambda *k: np.stack([c[x] for x in k], axis=1)
    return c["t"], stack("gx", "gy", "gz"), stack("ax", "ay", "az"), stack("mx", "my", "mz")


def dt_like_replay(t):
    """imuq-replay's dt: differences of t in double, the first row repeats the second's."""
    d = np.diff(t)
    return np.concatenate([d[:1], d]).astype(np.float32)


def python_rows(name, path, six_d):
    t, g, a, m = load(path)
    f = FILTERS[name]()
    q, _ = f.update_batch(g, a, None if six_d else m, dt=dt_like_replay(t), errors="flag")
    if name == "madgwick-fixed":  # that adapter renormalises its Q1.30 estimate (float32, in C)
        q = imuq.quat.normalize(q)
    return ["%.6f,%.9f,%.9f,%.9f,%.9f" % (tk, *map(float, qk)) for tk, qk in zip(t, q)]


def replay_rows(exe, name, path, six_d, tmp_path):
    out = tmp_path / f"{name}.csv"
    cmd = [exe, "--in", path, "--out", str(out), "--filter", name] + (["--6d"] if six_d else [])
    subprocess.run(cmd, check=True, stderr=subprocess.DEVNULL)
    return out.read_text().splitlines()[1:]


def check_identical(exe, name, path, six_d, tmp_path):
    ours = python_rows(name, path, six_d)
    theirs = replay_rows(exe, name, path, six_d, tmp_path)
    assert len(ours) == len(theirs)
    bad = [i for i, (x, y) in enumerate(zip(ours, theirs)) if x != y]
    assert not bad, f"{len(bad)} rows differ, first row {bad[0]}: {ours[bad[0]]} vs {theirs[bad[0]]}"


@pytest.mark.parametrize("six_d", [False, True], ids=["9d", "6d"])
@pytest.mark.parametrize("name", sorted(FILTERS))
def test_excerpt_IsIdenticalToReplay(replay_bin, name, six_d, tmp_path):
    check_identical(replay_bin, name, EXCERPT, six_d, tmp_path)


BROAD = sorted(glob.glob(os.path.join(BROAD_DIR, "[0-9]*.csv")))


@pytest.mark.skipif(not BROAD, reason=f"BROAD development trials not found in {BROAD_DIR}")
@pytest.mark.parametrize("name", sorted(FILTERS))
@pytest.mark.parametrize("trial", [os.path.basename(p) for p in BROAD] or ["none"])
def test_broad_trial_IsIdenticalToReplay(replay_bin, name, trial, tmp_path):
    check_identical(replay_bin, name, os.path.join(BROAD_DIR, trial), False, tmp_path)
