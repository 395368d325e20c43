"""The .pyi stubs name exactly the public functions and classes of each module."""
import ast
import os

import pytest

import imuq
from imuq import can, quat


def stub_names(mod):
    path = os.path.splitext(mod.__file__)[0] + ".pyi"
    if not os.path.exists(path):  # __init__.py -> __init__.pyi
        path = os.path.join(os.path.dirname(mod.__file__), "__init__.pyi")
    tree = ast.parse(open(path, encoding="utf-8").read())
    return {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}


@pytest.mark.parametrize("mod", [quat, can])
def test_stubs_MatchTheModule(mod):
    public = {k for k, v in vars(mod).items() if not k.startswith("_") and callable(v)
              and getattr(v, "__module__", "") == mod.__name__}
    assert stub_names(mod) == public


def test_package_stub_NamesEveryClass():
    names = stub_names(imuq)
    for cls in ("ImuqError", "MadgwickFilter", "MadgwickFilterFixed", "RobustFilter", "RobustFilterFixed"):
        assert cls in names
    assert "flag_names" in names
