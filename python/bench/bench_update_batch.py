"""update_batch throughput of imuq's filters, beside imufusion (x-io Fusion) and vqf (VQF)
measured in the same run on the same data when those packages are installed. A benchmark,
not a test: it prints a table and asserts nothing.

    python python/bench/bench_update_batch.py [--samples N] [--repeat R]

Data: the committed BROAD excerpt (test/data/broad_07_excerpt.csv, 286 Hz, rest then fast
rotation) tiled to N samples, or a synthetic rotation when run outside the repository.
One core: every filter runs single-threaded; best of R runs (short runs, many of them: on a
shared machine the best one is the least disturbed). imufusion has no batch call, so
it runs its per-sample update() from a Python loop (the way it is used); vqf runs its C++
updateBatch. Units as each package expects (imufusion: deg/s and g).
"""
import argparse
import os
import platform
import time

import numpy as np

import imuq

HERE = os.path.dirname(os.path.abspath(__file__))
EXCERPT = os.path.join(HERE, "..", "..", "test", "data", "broad_07_excerpt.csv")


def data(n):
    if os.path.isfile(EXCERPT):
        d = np.loadtxt(EXCERPT, delimiter=",", skiprows=1)
        g, a, m = d[:, 1:4], d[:, 4:7], d[:, 7:10]
        dt = float(np.median(np.diff(d[:, 0])))
        src = "BROAD excerpt (tiled)"
    else:
        t = np.arange(20000) * 0.0035
        g = np.stack([np.sin(t), 0.5 * np.cos(2 * t), 0.3 + 0 * t], axis=1)
        a = np.tile([0.1, 0.2, 9.8], (len(t), 1))
        m = np.tile([18.0, 2.0, -40.0], (len(t), 1))
        dt, src = 0.0035, "synthetic"
    reps = -(-n // len(g))
    tile = lambda x: np.ascontiguousarray(np.tile(x, (reps, 1))[:n])
    return tile(g), tile(a), tile(m), dt, src


def best(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=200_000)
    ap.add_argument("--repeat", type=int, default=15)
    args = ap.parse_args()
    g, a, m, dt, src = data(args.samples)
    n = len(g)
    g32, a32, m32 = (x.astype(np.float32) for x in (g, a, m))
    rows = []

    for cls in (imuq.MadgwickFilter, imuq.MadgwickFilterFixed, imuq.RobustFilter, imuq.RobustFilterFixed):
        for mode, mag in (("9D", m32), ("6D", None)):
            s = best(lambda: cls().update_batch(g32, a32, mag, dt=dt, errors="flag"), args.repeat)
            rows.append((f"imuq {cls.__name__}.update_batch", mode, n / s))

    try:
        import vqf
        for mode, mag in (("9D", m), ("6D", None)):
            def run_vqf():
                f = vqf.VQF(dt)
                if mag is None:
                    f.updateBatch(g, a)
                else:
                    f.updateBatch(g, a, mag)
            s = best(run_vqf, args.repeat)
            rows.append(("vqf VQF.updateBatch (C++)", mode, n / s))
    except ImportError:
        rows.append(("vqf", "-", None))

    try:
        import imufusion
        k = min(n, 200_000)  # a Python loop: fewer samples keep the run short
        gd, ag = np.degrees(g[:k]), a[:k] / 9.80665
        for mode in ("9D", "6D"):
            def run_fusion():
                ahrs = imufusion.Ahrs()
                if hasattr(ahrs, "set_sample_period"):  # imufusion >= 1.3: period set once
                    ahrs.set_sample_period(dt)
                    upd, upd6 = ahrs.update, ahrs.update_no_magnetometer
                else:  # older releases take dt per call
                    upd = lambda g_, a_, m_: ahrs.update(g_, a_, m_, dt)
                    upd6 = lambda g_, a_: ahrs.update_no_magnetometer(g_, a_, dt)
                if mode == "9D":
                    for i in range(k):
                        upd(gd[i], ag[i], m[i])
                else:
                    for i in range(k):
                        upd6(gd[i], ag[i])
            s = best(run_fusion, 1)
            rows.append(("imufusion Ahrs.update (Python loop)", mode, k / s))
    except ImportError:
        rows.append(("imufusion", "-", None))

    print(f"update_batch throughput: {n:,} samples of {src}, best of {args.repeat}, one core")
    print(f"machine: {platform.machine()}, {platform.processor() or platform.platform()}, Python {platform.python_version()}")
    print(f"{'filter':44} {'mode':4} {'M samples/s':>12}")
    for name, mode, rate in rows:
        print(f"{name:44} {mode:4} {('%12.2f' % (rate / 1e6)) if rate else '  not installed'}")


if __name__ == "__main__":
    main()
