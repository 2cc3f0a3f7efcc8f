"""Build gimbalkit's C++ library and its pybind11 extension with CMake (pybind cmake_example pattern)."""
import os
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


def _cmake_prefix_path() -> str:
    """CMake search path for the build requirements that ship CMake configs (Eigen, pybind11)."""
    import pybind11

    # cmeel-eigen installs Eigen under <site-packages>/cmeel.prefix; in pip's isolated build
    # environment that site-packages is on sys.path but is not sysconfig's purelib.
    paths = [str(Path(p) / "cmeel.prefix") for p in sys.path if (Path(p) / "cmeel.prefix").is_dir()]

    paths.append(pybind11.get_cmake_dir())
    return ";".join(dict.fromkeys(paths))


class CMakeBuild(build_ext):
    def build_extension(self, ext: CMakeExtension) -> None:
        out_dir = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        build_temp = Path(self.build_temp) / ext.name
        build_temp.mkdir(parents=True, exist_ok=True)
        # A cache from an earlier (isolated, now deleted) build environment points at tools that
        # no longer exist: configure afresh every time.
        cache = build_temp / "CMakeCache.txt"
        if cache.exists():
            cache.unlink()
        cfg = "Debug" if self.debug else "Release"
        cmake_args = [
            f"-DCMAKE_BUILD_TYPE={cfg}",
            "-DGK_BUILD_PYTHON=ON",
            f"-DGK_PYTHON_OUTPUT_DIR={out_dir}",
            f"-DPython_EXECUTABLE={sys.executable}",
            f"-DCMAKE_PREFIX_PATH={_cmake_prefix_path()}",
        ]
        try:
            import ninja  # noqa: F401

            cmake_args.append("-GNinja")
        except ImportError:
            pass
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_temp), *cmake_args], check=True)
        subprocess.run(
            ["cmake", "--build", str(build_temp), "--target", "_core", "--parallel", jobs],
            check=True,
        )


setup(
    ext_modules=[CMakeExtension("gimbalkit._core")],
    cmdclass={"build_ext": CMakeBuild},
    packages=["gimbalkit"],
    package_dir={"": "python"},
    package_data={"gimbalkit": ["py.typed", "_core/*.pyi", "data/*.csv"]},
    zip_safe=False,
)
