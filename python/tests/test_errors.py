"""Library errors arrive as sylva.Error subclasses carrying the library's message and place."""

import os

import pytest

import sylva


def test_error_hierarchy():
    for e in (sylva.InputError, sylva.IoError, sylva.LimitError, sylva.InternalError):
        assert issubclass(e, sylva.Error)
    assert issubclass(sylva.Error, Exception)
    # Code that catches Python's own kinds catches sylva's too.
    assert issubclass(sylva.InputError, ValueError)
    assert issubclass(sylva.IoError, OSError)
    assert not issubclass(sylva.LimitError, ValueError)
    with pytest.raises(ValueError, match="bands is missing"):
        sylva.parse_experiment("seed: 1\n")
    with pytest.raises(OSError):
        sylva.load_experiment("/nonexistent/experiment.yaml")


def test_unknown_key_in_a_file_names_file_line_and_key(source_dir):
    bad = source_dir / "tests" / "cli" / "bad_key.yaml"
    with pytest.raises(sylva.InputError) as e:
        sylva.load_scene_file(bad)
    assert "bad_key.yaml:6:3: unknown key 'scene.grund' in scene" in str(e.value)
    assert e.value.file.endswith("bad_key.yaml")
    assert (e.value.line, e.value.column) == (6, 3)


def test_a_bad_value_in_a_dict_names_the_key_and_the_line_of_its_yaml(small):
    small["sun"]["zenith"] = 95
    with pytest.raises(sylva.InputError) as e:
        sylva.parse_experiment(small)
    message = str(e.value)
    assert message.startswith("<dict>:") and "sun.zenith" in message and "95" in message
    # The line refers to the dict's YAML text.
    line = sylva.to_yaml(small).splitlines()[e.value.line - 1]
    assert "zenith: 95" in line


def test_unknown_key_in_a_dict(small):
    small["sensr"] = {}
    with pytest.raises(sylva.InputError, match="unknown key 'sensr'"):
        sylva.parse_experiment(small)


def test_a_yaml_syntax_error():
    with pytest.raises(sylva.InputError, match=r"^text\.yaml:2:.*YAML syntax"):
        sylva.parse_experiment("bands: [\n  {name: red", name="text.yaml")


def test_a_missing_file_is_an_io_error(tmp_path):
    with pytest.raises(sylva.IoError, match="cannot open"):
        sylva.load_experiment(tmp_path / "none.yaml")
    with pytest.raises(sylva.IoError):
        sylva.run_experiment(str(tmp_path / "none.yaml"))


def test_a_limit():
    g = sylva.lsystem.parse_grammar("axiom: A\nderivation length: 30\nA -> A A\n", name="g.lsys")
    with pytest.raises(sylva.LimitError):
        sylva.lsystem.grow(g, max_modules=1000)


def test_an_interpreter_without_numpy_is_told_which_one_the_module_is_for(tmp_path):
    # A numpy that cannot be imported, ahead of the real one: as an interpreter without numpy sees it.
    fake = tmp_path / "numpy"
    fake.mkdir()
    (fake / "__init__.py").write_text("raise ModuleNotFoundError(\"No module named 'numpy'\")\n")
    import subprocess
    import sys
    import sylva
    env = dict(os.environ, PYTHONPATH=f"{tmp_path}{os.pathsep}{os.path.dirname(os.path.dirname(sylva.__file__))}")
    r = subprocess.run([sys.executable, "-c", "import sylva"], env=env, capture_output=True, text=True)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith(f"ImportError: sylva: {sys.executable} (Python "), last
    assert "cannot import numpy (No module named 'numpy'). This build of sylva is for " in last, last
    assert sylva._BUILT_FOR in last and "PYTHONPATH=build/python" in last, last
