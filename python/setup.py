"""Build of the imuq extension: the C library's sources, compiled into imuq._imuq.

The list of library sources is read from the repository's sources.mk (every IMUQ_SRCS_*
variable), never copied here. Building from the repository (``pip install ./python``) first
copies sources.mk, src/ and include/ into python/_csrc/, the tree an sdist carries; building
from an sdist uses that bundled copy.
"""
import os
import shutil
import sys

from setuptools import Extension, setup

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
BUNDLE = os.path.join(HERE, "_csrc")
sys.path.insert(0, HERE)
from imuq_build import library_sources  # noqa: E402


def sync_bundle():
    """From a repository checkout, refresh _csrc/ (sources.mk, src/, include/)."""
    if not os.path.isfile(os.path.join(REPO, "sources.mk")):
        return  # an unpacked sdist: the bundle is all there is
    if os.path.isdir(BUNDLE):
        shutil.rmtree(BUNDLE)
    os.makedirs(BUNDLE)
    shutil.copy2(os.path.join(REPO, "sources.mk"), BUNDLE)
    for d in ("src", "include"):
        shutil.copytree(os.path.join(REPO, d), os.path.join(BUNDLE, d))
    shutil.copy2(os.path.join(REPO, "LICENSE"), os.path.join(BUNDLE, "LICENSE"))


sync_bundle()
srcs = [os.path.join("_csrc", s) for s in library_sources(os.path.join(BUNDLE, "sources.mk"))]

ext = Extension(
    "imuq._imuq",
    sources=["imuq/_imuq.c"] + srcs,
    include_dirs=[os.path.join("_csrc", "include")],
    # ISO C semantics for the library (no fused multiply-add contraction, as -std=c99 gives
    # the Makefile build), so results are bit-identical to imuq-replay on every architecture.
    extra_compile_args=["-ffp-contract=off"],
)

setup(ext_modules=[ext])
