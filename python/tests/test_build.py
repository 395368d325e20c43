"""The build reads the library's sources from sources.mk (never a copy), in the forms that file
may take after the tree moves (plain lists, +=, continuations, $(VAR), $(addprefix ...))."""
import importlib.util
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
PKG_ROOT = os.path.dirname(HERE)
if not os.path.isfile(os.path.join(PKG_ROOT, "imuq_build.py")):
    pytest.skip("not in a source tree (imuq_build.py is a build-time file)", allow_module_level=True)
# loaded from its file, not through sys.path: python/ on sys.path would shadow the installed
# imuq package (with its extension) by the source tree's imuq/ (without it)
_spec = importlib.util.spec_from_file_location("imuq_build", os.path.join(PKG_ROOT, "imuq_build.py"))
_mod = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_mod)
library_sources = _mod.library_sources


def test_repository_sources_mk_ListsTheLibrary(tmp_path):
    mk = os.path.join(PKG_ROOT, "..", "sources.mk")
    if not os.path.isfile(mk):
        mk = os.path.join(PKG_ROOT, "_csrc", "sources.mk")
    srcs = library_sources(mk)
    names = {os.path.basename(s) for s in srcs}
    assert {"status.c", "quat_f32.c", "madgwick_f32.c", "robust_f32.c", "robust_q30.c", "can.c"} <= names
    assert not any(s.startswith("host_sim/") or s.startswith("test/") for s in srcs)
    root = os.path.dirname(mk)
    assert all(os.path.isfile(os.path.join(root, s)) for s in srcs)


def test_forms_AfterTheMove_AreExpanded(tmp_path):
    mk = tmp_path / "sources.mk"
    mk.write_text(
        "# comment\n"
        "MATH := src/math\n"
        "IMUQ_SRCS_CORE := $(addprefix $(MATH)/,status.c vec3_f32.c) \\\n"
        "    src/math/quat_f32.c  # trailing comment\n"
        "IMUQ_SRCS_CORE += src/math/convert_f32.c\n"
        "IMUQ_SRCS_FILTER := src/filter/madgwick_f32.c\n"
        "IMUQ_SRCS_ALL := $(IMUQ_SRCS_CORE) $(IMUQ_SRCS_FILTER)\n"
        "IMUQ_HOST_SRCS_SIM := host_sim/sim/sim.c\n")
    assert library_sources(str(mk)) == [
        "src/math/status.c", "src/math/vec3_f32.c", "src/math/quat_f32.c", "src/math/convert_f32.c",
        "src/filter/madgwick_f32.c"]


def test_empty_list_IsAnError(tmp_path):
    mk = tmp_path / "sources.mk"
    mk.write_text("IMUQ_HOST_SRCS := host_sim/a.c\n")
    with pytest.raises(RuntimeError):
        library_sources(str(mk))
