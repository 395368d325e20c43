#!/usr/bin/env python3
"""Browser test of the orientation viewer page (imuq-sim --html / imuq-replay --html).

    python3 test/tools/viewer_check.py PAGE.html OUTDIR [--chromium PATH]

Loads PAGE in Debian's headless chromium and fails (exit 1, the reason printed) unless:
- the file is self-contained (no http(s):// or protocol-relative reference) and below 5 MB;
- the page logs nothing to the console (no error, no uncaught exception) and reports
  data-status="ok" after drawing;
- screenshots at two slider positions (#t=A and #t=B) differ inside the body canvas, and the
  canvas is not blank in either (so a blank or frozen canvas fails).
Writes OUTDIR/viewer_t{A,B}.png. Standard library only (PNG decoded with zlib).
"""
import argparse
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

WINDOW = "1280,640"


def chromium_cmd(exe, *args):
    return [exe, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--enable-logging=stderr", "--v=0", "--window-size=" + WINDOW,
            "--virtual-time-budget=3000"] + list(args)


def run(cmd):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=120)
    return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace")


def console_lines(stderr):
    return [ln for ln in stderr.splitlines() if ":CONSOLE" in ln]


def read_png(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit non-interlaced PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, ihdr = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        raise ValueError(f"{path}: unsupported PNG (depth {depth}, type {ctype}, interlace {interlace})")
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + ((a + b) >> 1)) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else (b if pb <= pc else c))) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


def crop(img, rect):
    w, h, bpp, rows = img
    x, y, cw, ch = rect
    if x + cw > w or y + ch > h:
        raise ValueError(f"body canvas {rect} outside the {w}x{h} screenshot")
    return [r[x * bpp:(x + cw) * bpp] for r in rows[y:y + ch]], bpp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("outdir")
    ap.add_argument("--chromium", default=shutil.which("chromium") or "chromium")
    ap.add_argument("--times", default="3,12", help="two slider positions, seconds")
    a = ap.parse_args()
    fails = []
    page = os.path.abspath(a.page)
    os.makedirs(a.outdir, exist_ok=True)
    text = open(page, encoding="utf-8").read()
    size = os.path.getsize(page)
    if size >= 5 * 1024 * 1024:
        fails.append(f"page is {size} bytes (limit 5 MB)")
    ext = re.findall(r"(?:https?:)?//[A-Za-z0-9.-]+\.[A-Za-z]{2,}", text)
    if ext:
        fails.append(f"page references outside resources: {sorted(set(ext))[:5]}")
    t = a.times.split(",")
    url = "file://" + page + "#t="
    rc, dom, err = run(chromium_cmd(a.chromium, "--dump-dom", url + t[0]))
    if rc != 0:
        fails.append(f"chromium --dump-dom exited {rc}: {err[-400:]}")
    m = re.search(r'<body[^>]*data-status="([a-z]+)"', dom)
    if not m or m.group(1) != "ok":
        fails.append(f"page did not finish drawing (data-status {m.group(1) if m else 'missing'})")
    if "data-errors" in dom:
        fails.append("page recorded an uncaught error (data-errors)")
    rect = re.search(r'data-body-rect="(\d+),(\d+),(\d+),(\d+)"', dom)
    shots = []
    for tk in t:
        png = os.path.join(a.outdir, f"viewer_t{tk}.png")
        if os.path.exists(png):
            os.remove(png)
        rc2, _, err2 = run(chromium_cmd(a.chromium, "--screenshot=" + png, url + tk))
        err += err2
        if rc2 != 0 or not os.path.exists(png):
            fails.append(f"chromium --screenshot exited {rc2}, no {png}")
        shots.append(png)
    cons = console_lines(err)
    if cons:
        fails.append("console output: " + " | ".join(cons[:5]))
    if rect and all(os.path.exists(p) for p in shots):
        r = tuple(int(v) for v in rect.groups())
        crops = [crop(read_png(p), r) for p in shots]
        for (rows, bpp), p in zip(crops, shots):
            pixels = set()
            for row in rows[::4]:
                for i in range(0, len(row), bpp * 4):
                    pixels.add(row[i:i + 3])
            if len(pixels) < 8:
                fails.append(f"{p}: the body canvas is blank ({len(pixels)} colours)")
        diff = sum(1 for ra, rb in zip(crops[0][0], crops[1][0]) for i in range(0, len(ra), crops[0][1])
                   if ra[i:i + 3] != rb[i:i + 3])
        if diff < 500:
            fails.append(f"the body canvas is the same at t={t[0]} and t={t[1]} s ({diff} pixels differ)")
        else:
            print(f"viewer: body canvas {r[2]}x{r[3]} differs in {diff} pixels between t={t[0]} and t={t[1]} s")
    elif not rect:
        fails.append("page did not report its body canvas (data-body-rect)")
    if fails:
        print("viewer: FAIL\n  " + "\n  ".join(fails))
        return 1
    print(f"viewer: OK ({size} bytes, no console output, screenshots in {a.outdir})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
