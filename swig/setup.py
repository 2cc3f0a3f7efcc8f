"""Build the gimbalkit_bsk Basilisk extension with CMake and bsk-sdk (swig/CMakeLists.txt)."""
import os
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "cmake"))
import pip_build  # noqa: E402

# Measured (README, "Inside Basilisk"): the whole build's CPU time, and half of it (2 cores).
FULL_BUILD = "about 4.5 min CPU: about 2.5 min on 2 idle cores"


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """One CMake build assembles the whole gimbalkit_bsk package (SWIG modules, generated
    message modules, compatibility guard) in the build directory of the wheel."""

    def build_extension(self, ext: CMakeExtension) -> None:
        import bsk_sdk

        if not (HERE.parent / "src" / "CMakeLists.txt").is_file():
            raise RuntimeError(f"gimbalkit's C++ sources are not at {HERE.parent / 'src'}: build "
                               "gimbalkit-basilisk from a gimbalkit checkout (pip install ./swig)")
        import numpy

        package_dir = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        build_temp = Path(self.build_temp).resolve() / "gimbalkit_bsk"
        # bsk-sdk and numpy's headers copied out of pip's temporary build environment, so that a
        # later install compiles to the same commands and reuses this build (cmake/pip_build.py).
        deps = Path(self.build_temp).resolve() / "deps"
        deps.mkdir(parents=True, exist_ok=True)
        sdk_root = Path(bsk_sdk.__file__).resolve().parent
        sdk = pip_build.stable_copy(f"bsk_sdk-{bsk_sdk.__version__}", sdk_root,
                                    [p.name for p in sdk_root.iterdir() if p.name != "__pycache__"],
                                    deps)
        np_include = Path(numpy.get_include())
        np_copy = pip_build.stable_copy(f"numpy-{numpy.__version__}", np_include.parent,
                                        [np_include.name], deps)
        cmake_args = [
            f"-DCMAKE_BUILD_TYPE={'Debug' if self.debug else 'Release'}",
            f"-Dbsk-sdk_DIR={sdk / 'lib/cmake/bsk-sdk'}",
            f"-DPython3_EXECUTABLE={sys.executable}",
            f"-DPython3_NumPy_INCLUDE_DIR={np_copy / np_include.name}",
            f"-DGK_BSK_PACKAGE_DIR={package_dir}",
            "-GNinja",
        ]
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        pip_build.progress(f"configuring the Basilisk extension's build in {build_temp}")
        pip_build.configure(HERE, build_temp, cmake_args)
        pip_build.build(build_temp, [], jobs, "the Basilisk extension gimbalkit_bsk", FULL_BUILD)


setup(
    # Stands for every native module of the package: CMake builds them all at once.
    ext_modules=[CMakeExtension("gimbalkit_bsk._stepperMotor")],
    cmdclass={"build_ext": CMakeBuild},
    packages=["gimbalkit_bsk"],
    zip_safe=False,
)
