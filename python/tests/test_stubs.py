"""The compiled module's type stubs (sylva/_sylva.pyi) are what python/tools/make_stubs.py makes of it now."""

import ast
import importlib.util
from pathlib import Path

from sylva import _sylva


def test_the_stubs_match_the_module(source_dir):
    spec = importlib.util.spec_from_file_location("make_stubs", Path(source_dir) / "python" / "tools" / "make_stubs.py")
    make_stubs = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make_stubs)
    committed = (Path(source_dir) / "python" / "sylva" / "_sylva.pyi").read_text()
    fresh = make_stubs.stubs(_sylva)
    assert fresh == committed, ("python/sylva/_sylva.pyi differs from the module's signatures: run "
                                "PYTHONPATH=build/python python3 python/tools/make_stubs.py python/sylva/_sylva.pyi")
    ast.parse(committed)
    # Every public name of the module has its stub.
    for name in dir(_sylva):
        if not name.startswith("__"):
            assert f"{name}" in committed, name
