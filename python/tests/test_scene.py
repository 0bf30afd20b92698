"""Scenes from dicts and files, their arrays, and mesh export and import."""

import numpy as np
import pytest

import sylva


def test_build_scene_from_a_dict(source_dir):
    d = {"scene": {"tile": [4.0, 4.0],
                   "random_leaves": {"lai": 1.26, "shape": "disc", "size": 0.03, "layer": [1.0, 3.0], "seed": 1},
                   "ground": {"facet": 0.1}}}
    scene, report = sylva.build_scene(d)
    from_file, _ = sylva.load_scene_file(source_dir / "examples" / "random_canopy.yaml")
    assert scene.patch_count == from_file.patch_count
    assert scene.components == from_file.components
    assert report["ground_component"] == "soil" and "leaf" in report["leaf_components"]
    assert scene.area_index("leaf") == pytest.approx(1.26, rel=0.02)
    assert scene.area_index("soil") == pytest.approx(1.0, rel=1e-9)
    assert (scene.tile.x0, scene.tile.x1, scene.tile.size_y) == (-2, 2, 4)
    lo, hi = scene.bounds()
    assert lo.shape == (3,) and hi[2] <= 3.1


def test_geometry_arrays():
    s = sylva.Scene(sylva.Tile.centred(2, 2))
    s.add_quad((-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0), "soil")
    s.add_triangle((0, 0, 1), (0.1, 0, 1), (0, 0.1, 1), "leaf")
    s.add_disc((0.5, 0.5, 0.5), (0, 0, 2), 0.1, "leaf")
    s.add_polygon(np.array([[0, 0, 2], [0.2, 0, 2], [0.2, 0.2, 2], [0, 0.2, 2]]), 1)
    assert s.components == ["soil", "leaf"] and len(s) == 4
    assert s.area("soil") == pytest.approx(4)
    assert s.area("leaf") == pytest.approx(0.005 + np.pi * 0.01 + 0.04, rel=1e-6)
    p = s.patches()
    assert p["area_m2"].dtype == np.float64 and p["normal"].shape == (4, 3)
    np.testing.assert_array_equal(p["shape"], [0, 0, 1, 0])
    np.testing.assert_allclose(p["normal"][2], [0, 0, 1])
    np.testing.assert_array_equal(p["plant"], -1)
    assert s.vertices().dtype == np.float32 and s.vertices().shape[1] == 3
    t = s.triangles()
    assert t.dtype == np.uint32 and t.shape[1] == 3 and len(s.triangle_patches()) == len(t)
    assert s.discs()["radius"][0] == pytest.approx(0.1)
    with pytest.raises(sylva.InputError):
        s.add_triangle((0, 0, 0), (1, 0, 0), (2, 0, 0), "leaf")  # zero area
    with pytest.raises(KeyError):
        s.area("bark")


def test_copies_of_a_plant_are_patches_of_their_own():
    s = sylva.Scene(sylva.Tile.centred(4, 4))
    s.add_quad((-2, -2, 0), (2, -2, 0), (2, 2, 0), (-2, 2, 0), "soil")
    first = len(s)
    s.add_triangle((0, 0, 1), (0.1, 0, 1), (0, 0.1, 1.05), "leaf")
    s.add_polygon(np.array([[0, 0, 1.5], [0.2, 0, 1.5], [0.2, 0.1, 1.6]]), "leaf")
    turn = np.radians(90.0)
    rz = np.array([[np.cos(turn), -np.sin(turn), 0], [np.sin(turn), np.cos(turn), 0], [0, 0, 1]])
    s.add_copies(first, 2, np.stack([rz, np.eye(3)]), np.array([[1.0, 0, 0], [-1.0, 0.5, 0]]))
    assert len(s) == 7 and s.copy_count == 2
    assert len(s.triangles()) == 4  # the soil's two and the plant's, stored once
    p = s.patches()
    np.testing.assert_allclose(p["area_m2"][3:5], p["area_m2"][1:3], rtol=1e-12)
    np.testing.assert_allclose(p["centroid"][3], rz @ p["centroid"][1] + [1.0, 0, 0], atol=1e-6)
    np.testing.assert_allclose(p["normal"][3], rz @ p["normal"][1], atol=1e-12)
    np.testing.assert_allclose(p["centroid"][6], p["centroid"][2] + [-1.0, 0.5, 0], atol=1e-6)
    assert s.area("leaf") == pytest.approx(3 * p["area_m2"][1:3].sum(), rel=1e-12)
    with pytest.raises(sylva.InputError, match="placement 1: its matrix is no rotation"):
        s.add_copies(0, 1, np.array([2 * np.eye(3)]), np.zeros((1, 3)))
    with pytest.raises(ValueError, match="rotations must have shape"):
        s.add_copies(0, 1, np.eye(3), np.zeros((1, 3)))


def test_obj_round_trip(tmp_path):
    scene, _ = sylva.build_scene({"scene": {"tile": [1.0, 1.0], "random_leaves": {"count": 20, "size": 0.05,
                                                                                 "layer": [0.2, 0.8]},
                                            "ground": {"facet": 0.5}}})
    sylva.write_obj(scene, tmp_path / "s.obj")
    back, report = sylva.read_obj(tmp_path / "s.obj")
    assert report["patches"] == scene.patch_count and back.patch_count == scene.patch_count
    assert back.components == scene.components
    for c in scene.components:
        assert back.area(c) == pytest.approx(scene.area(c), rel=1e-5)
    n = scene.patch_count
    sylva.write_ply(scene, tmp_path / "s.ply", binary=False, attributes={"height": scene.patches()["centroid"][:, 2]})
    text = (tmp_path / "s.ply").read_text()
    assert "property float height" in text
    with pytest.raises(ValueError, match="values for"):
        sylva.write_ply(scene, tmp_path / "t.ply", attributes={"x": np.zeros(n + 1)})


def test_bad_obj_names_the_line(tmp_path):
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    with pytest.raises(sylva.InputError, match=r"bad\.obj:4"):
        sylva.read_obj(tmp_path / "bad.obj")


def test_scene_picture(tmp_path):
    scene, _ = sylva.build_scene({"scene": {"tile": [1.0, 1.0], "random_leaves": {"count": 5, "size": 0.1,
                                                                                 "layer": [0.2, 0.8]}}})
    sylva.write_scene_picture(scene, tmp_path / "top.png", view="top")
    assert (tmp_path / "top.png").read_bytes()[:4] == b"\x89PNG"
