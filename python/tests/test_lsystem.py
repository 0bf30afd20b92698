"""L-system grammars grown into scenes, as `sylva lsystem` grows them."""

import re

import pytest

import sylva
from conftest import run_cli


def test_grow_equals_the_command_line(cli, source_dir):
    path = source_dir / "data" / "grammars" / "tuft.lsys"
    out = run_cli(cli, "lsystem", path, "--seed", 4).stdout
    g = sylva.lsystem.load_grammar(path)
    scene, report = sylva.lsystem.grow(g, seed=4)
    assert report["steps"] == g.derivation_length == int(re.search(r"steps: (\d+)", out).group(1))
    assert report["patches"] == scene.patch_count == int(re.search(r"patches: (\d+)", out).group(1))
    assert report["modules"] == int(re.search(r"modules: (\d+)", out).group(1))
    assert f"{report['leaf_area']:.6g}" == re.search(r"leaf area ([0-9.e+-]+) m\^2", out).group(1)


def test_grow_into_a_scene_with_defines_and_origin():
    text = "define n = 3\naxiom: A(n)\nderivation length: 3\nA(k) : k > 0 -> F(0.1) A(k - 1)\n"
    g = sylva.lsystem.parse_grammar(text, defines={"n": 2})
    assert g.constants["n"] == 2
    scene = sylva.Scene()
    _, first = sylva.lsystem.grow(g, scene, origin=(0.2, 0.0, 0.0), derived_string=True)
    assert first["segments"] == 2 and "F" in first["string"]
    lo, hi = first["bounds"]
    assert (lo[0] + hi[0]) / 2 == pytest.approx(0.2) and hi[2] >= 0.2 - 1e-9  # two internodes of 0.1 m up
    count = scene.patch_count
    sylva.lsystem.grow(g, scene, plant=1)
    assert scene.patch_count == 2 * count


def test_grammar_errors_name_the_line():
    with pytest.raises(sylva.InputError, match=r"^g\.lsys:2"):
        sylva.lsystem.parse_grammar("axiom: A\nA -> B(\n", name="g.lsys")
    with pytest.raises(sylva.InputError):
        sylva.lsystem.parse_grammar("axiom: A\n", defines={"missing": 1.0})
