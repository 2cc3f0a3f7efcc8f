"""Build the gimbalkit_bsk Basilisk extension with CMake and bsk-sdk (swig/CMakeLists.txt)."""
import os
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent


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
        package_dir = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        build_temp = Path(self.build_temp) / "gimbalkit_bsk"
        build_temp.mkdir(parents=True, exist_ok=True)
        cache = build_temp / "CMakeCache.txt"
        if cache.exists():  # it may name a deleted isolated build environment
            cache.unlink()
        cmake_args = [
            f"-DCMAKE_BUILD_TYPE={'Debug' if self.debug else 'Release'}",
            f"-Dbsk-sdk_DIR={bsk_sdk.cmake_config_dir()}",
            f"-DPython3_EXECUTABLE={sys.executable}",
            f"-DGK_BSK_PACKAGE_DIR={package_dir}",
        ]
        try:
            import ninja  # noqa: F401

            cmake_args.append("-GNinja")
        except ImportError:
            pass
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.run(["cmake", "-S", str(HERE), "-B", str(build_temp), *cmake_args], check=True)
        subprocess.run(["cmake", "--build", str(build_temp), "--parallel", jobs], check=True)


setup(
    # Stands for every native module of the package: CMake builds them all at once.
    ext_modules=[CMakeExtension("gimbalkit_bsk._stepperMotor")],
    cmdclass={"build_ext": CMakeBuild},
    packages=["gimbalkit_bsk"],
    zip_safe=False,
)
