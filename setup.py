"""pip install of the sylva Python module from the source tree (pyproject.toml): CMake configures and builds
the module (python/), then its package folder becomes the wheel. SYLVA_CMAKE_BUILD_DIR names an existing
CMake build of this tree to take the module from (it is brought up to date, not reconfigured); without it,
a build of the module alone is made in build-python/."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

ROOT = Path(__file__).resolve().parent
(ROOT / "build-python").mkdir(exist_ok=True)  # egg_info writes there, not into the source tree


def project_version():
    for line in (ROOT / "CMakeLists.txt").read_text().splitlines():
        if line.startswith("project(sylva VERSION "):
            return line.split()[2]
    raise RuntimeError("CMakeLists.txt: no project(sylva VERSION ...) line")


def cmake_build_dir():
    given = os.environ.get("SYLVA_CMAKE_BUILD_DIR")
    if given:
        return Path(given).resolve(), False
    return ROOT / "build-python", True


class BuildWithCMake(build_py):
    """Builds the module with CMake and copies the package (sylva/, with _sylva*.so) into the wheel."""

    def run(self):
        build, configure = cmake_build_dir()
        if configure:
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja",
                                   "-DCMAKE_BUILD_TYPE=Release", "-DSYLVA_BUILD_TESTS=OFF",
                                   "-DSYLVA_BUILD_BENCH=OFF", "-DSYLVA_BUILD_PYTHON=ON",
                                   f"-DPython3_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", str(build), "--target", "sylva_python"])
        package = build / "python" / "sylva"
        if not any(package.glob("_sylva*.so")):
            raise RuntimeError(f"{package}: the CMake build made no _sylva module")
        target = Path(self.build_lib) / "sylva"
        if target.exists():
            shutil.rmtree(target)
        # The module, the pure-Python files, the stubs (_sylva.pyi) and py.typed, as the build laid them out.
        shutil.copytree(package, target, ignore=shutil.ignore_patterns("__pycache__"))


class BinaryDistribution(Distribution):
    """The package holds a compiled extension: the wheel is for this platform and Python only."""

    def has_ext_modules(self):
        return True


setup(
    name="sylva",
    version=project_version(),
    description="Radiation regime of 3D vegetation canopies: radiosity, BRF, L-system plants, GOMS",
    packages=["sylva"],
    package_dir={"sylva": "python/sylva"},
    python_requires=">=3.9",
    install_requires=["numpy"],
    cmdclass={"build_py": BuildWithCMake},
    distclass=BinaryDistribution,
    options={"build": {"build_base": "build-python/setuptools"}, "egg_info": {"egg_base": "build-python"}},
    zip_safe=False,
)
