"""Build gimbalkit's C++ library and its pybind11 extension with CMake (pybind cmake_example pattern)."""
import os
import sys
from importlib.metadata import version
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT / "cmake"))
import pip_build  # noqa: E402

# Measured (README, "Quick start"): the whole build's CPU time, and half of it (2 cores).
FULL_BUILD = "about 5 min CPU: about 2.5 min on 2 idle cores"


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


def _dependency_dirs(deps: Path) -> list:
    """CMake config dirs of pybind11 and Eigen (cmeel-eigen) copied to deps, so that the compile
    commands do not name pip's temporary build environment."""
    import pybind11

    pybind = Path(pybind11.__file__).resolve().parent
    # cmeel-eigen installs Eigen under <site-packages>/cmeel.prefix; in pip's isolated build
    # environment that site-packages is on sys.path but is not sysconfig's purelib.
    eigen = next(Path(p) / "cmeel.prefix" for p in sys.path
                 if (Path(p) / "cmeel.prefix/share/eigen3/cmake").is_dir())
    deps.mkdir(parents=True, exist_ok=True)
    pybind_copy = pip_build.stable_copy(f"pybind11-{pybind11.__version__}", pybind,
                                        ["include", "share"], deps)
    eigen_copy = pip_build.stable_copy(f"eigen-{version('cmeel-eigen')}", eigen,
                                       ["include/eigen3", "share/eigen3"], deps)
    return [f"-Dpybind11_DIR={pybind_copy / 'share/cmake/pybind11'}",
            f"-DEigen3_DIR={eigen_copy / 'share/eigen3/cmake'}"]


class CMakeBuild(build_ext):
    def build_extension(self, ext: CMakeExtension) -> None:
        out_dir = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        build_temp = Path(self.build_temp).resolve() / ext.name
        cfg = "Debug" if self.debug else "Release"
        cmake_args = [
            f"-DCMAKE_BUILD_TYPE={cfg}",
            "-DGK_BUILD_PYTHON=ON",
            f"-DGK_PYTHON_OUTPUT_DIR={out_dir}",
            f"-DPython_EXECUTABLE={sys.executable}",
            "-GNinja",
            *_dependency_dirs(Path(self.build_temp).resolve() / "deps"),
        ]
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        pip_build.progress(f"configuring the C++ build in {build_temp}")
        pip_build.configure(ROOT, build_temp, cmake_args)
        pip_build.build(build_temp, ["--target", "_core"], jobs,
                        "the C++ core and its Python bindings", FULL_BUILD)


setup(
    ext_modules=[CMakeExtension("gimbalkit._core")],
    cmdclass={"build_ext": CMakeBuild},
    packages=["gimbalkit"],
    package_dir={"": "python"},
    package_data={"gimbalkit": ["py.typed", "_core/*.pyi", "data/*.csv"]},
    zip_safe=False,
)
