"""Builds the `sinc` package: CMake builds the native module sinc._native (pybind11 cmake_example
pattern); the default model and the word-vector store are copied into sinc/models/.

    pip install --no-build-isolation .            # Debian 12: system setuptools, no PyPI needed
    SINC_CMAKE_BUILD_DIR=build pip install --no-build-isolation .   # reuse an existing CMake build
Environment: SINC_CMAKE_BUILD_DIR (CMake build folder, default build-pip/cmake), SINC_BUILD_JOBS
(parallel jobs, default 2), SINC_CMAKE_ARGS (extra CMake arguments).
"""
import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
# Shipped beside the package so an installed `sinc` (and the add-on zip) finds them.
# What pip and the add-on zip ship of models/ (one list: scripts/build-addon.sh reads it too).
MODEL_FILES = (ROOT / "models" / "shipped-files.txt").read_text().split()


class CMakeExtension(Extension):
    def __init__(self, name: str):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        ext_path = Path(self.get_ext_fullpath(ext.name)).resolve()
        out_dir = ext_path.parent
        out_dir.mkdir(parents=True, exist_ok=True)
        build_dir = Path(os.environ.get("SINC_CMAKE_BUILD_DIR") or ROOT / "build-pip" / "cmake").resolve()
        build_dir.mkdir(parents=True, exist_ok=True)
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            f"-DPython3_EXECUTABLE={sys.executable}",
            f"-DSINC_PYTHON_OUTPUT_DIR={out_dir}",
            "-DCMAKE_BUILD_TYPE=Release",
            "-DSINC_BUILD_TESTS=OFF", "-DSINC_BUILD_TOOLS=OFF",
        ] + shlex.split(os.environ.get("SINC_CMAKE_ARGS", ""))
        subprocess.check_call(configure)
        jobs = os.environ.get("SINC_BUILD_JOBS", "2")
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "_native", "-j", jobs])
        built = sorted(out_dir.glob("_native*.so"))
        if not built:
            raise RuntimeError(f"CMake did not produce sinc/_native*.so in {out_dir}")
        self._copy_models(out_dir / "models")

    @staticmethod
    def _copy_models(target: Path) -> None:
        for rel in MODEL_FILES:
            src = ROOT / "models" / rel
            if src.is_file():
                (target / rel).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(src, target / rel)


setup(
    ext_modules=[CMakeExtension("sinc._native")],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own build folder must not be the project's CMake build/ folder.
    options={"build": {"build_base": "build-pip"}, "egg_info": {"egg_base": "build-pip"}},
)
