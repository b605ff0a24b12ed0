"""Builds psd._psd, the C++ extension of the psd package, with CMake.

The package metadata is in pyproject.toml. The extension is the CMake target
psd_python, the one `make build` builds: a new Release build tree under
setuptools' build_temp, or, with PSD_CMAKE_BUILD_DIR set, that configured tree
(only the target is brought up to date). CMake is told to use the Python
that runs this build, so the module matches the interpreter it installs into.
"""
import atexit
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = pathlib.Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name: str) -> None:
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        tree = os.environ.get("PSD_CMAKE_BUILD_DIR")
        if tree:
            build = pathlib.Path(tree).resolve()
            if not (build / "CMakeCache.txt").exists():
                raise RuntimeError(f"PSD_CMAKE_BUILD_DIR={tree}: not a configured CMake build tree")
        else:
            build = pathlib.Path(self.build_temp).resolve() / "cmake"
            build.mkdir(parents=True, exist_ok=True)
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), *generator, "-DCMAKE_BUILD_TYPE=Release",
                            f"-DPython3_EXECUTABLE={sys.executable}", "-DPSD_BUILD_TESTS=OFF", "-DPSD_BUILD_BENCH=OFF"],
                           check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        subprocess.run(["cmake", "--build", str(build), "--target", "psd_python", "-j", jobs], check=True)
        built = sorted((build / "python" / "psd").glob("_psd*.so"))
        if not built:
            raise RuntimeError(f"no _psd*.so under {build / 'python' / 'psd'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], target)


# setuptools' own files (its build directories, the egg-info and, without
# PSD_CMAKE_BUILD_DIR, CMake's tree) go to a temporary folder (or
# PSD_SETUPTOOLS_DIR), so that installing from a clone leaves the clone as it was
STAGING = os.environ.get("PSD_SETUPTOOLS_DIR", "")
if not STAGING:
    STAGING = tempfile.mkdtemp(prefix="psd-setuptools-")
    atexit.register(shutil.rmtree, STAGING, True)  # the wheel is already in pip's folder by then
os.makedirs(STAGING, exist_ok=True)
setup(ext_modules=[CMakeExtension("psd._psd")], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": STAGING}, "egg_info": {"egg_base": STAGING}})
