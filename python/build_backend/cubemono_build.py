"""cubemono's own PEP 517 build backend: `pip install --no-build-isolation .` builds the Python
module with the project's CMake build and packs it into a wheel, needing nothing from a package
index (Debian's cmake, a C++ compiler, pybind11 and the libraries of tools/install-deps.sh; pip
and the standard library do the rest). No setuptools, meson or scikit-build is involved: the
module is one CMake target, cubemono_python, and a wheel is a zip file with three metadata files.

$CUBEMONO_BUILD_DIR names an existing configured build (e.g. build/) whose module is reused after
`cmake --build` brings it up to date; otherwise the build goes to build/pip in the source tree.
"""
import base64
import hashlib
import os
import re
import subprocess
import sys
import sysconfig
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _version():
    text = open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8").read()
    return re.search(r"project\(cubemono VERSION ([0-9.]+)", text).group(1)


def _tag():
    impl = "cp%d%d" % sys.version_info[:2]
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return "%s-%s-%s" % (impl, impl, platform)


def _metadata():
    return ("Metadata-Version: 2.1\nName: cubemono\nVersion: %s\n"
            "Summary: Exact, checkable Landau levels on the surface of a cube: a test oracle for other solvers\n"
            "License: MIT\nRequires-Python: >=3.9\nRequires-Dist: numpy\nRequires-Dist: scipy\n" % _version())


def _build_module():
    build = os.environ.get("CUBEMONO_BUILD_DIR") or os.path.join(ROOT, "build", "pip")
    if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DCUBEMONO_BUILD_TESTS=OFF",
                               "-DCUBEMONO_BUILD_BENCH=OFF", "-DCUBEMONO_BUILD_PYTHON=ON",
                               "-DPython_EXECUTABLE=" + os.path.realpath(sys.executable)], stdout=sys.stderr)
    jobs = str(os.cpu_count() or 2)
    subprocess.check_call(["cmake", "--build", build, "--target", "cubemono_python", "-j", jobs], stdout=sys.stderr)
    suffix = sysconfig.get_config_var("EXT_SUFFIX")
    module = os.path.join(build, "python", "cubemono" + suffix)
    if not os.path.exists(module):
        raise RuntimeError("cubemono_build: the build made no %s (built for another Python?)" % module)
    return module, suffix


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d\n" % (name, digest, len(data))


def get_requires_for_build_wheel(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    info = "cubemono-%s.dist-info" % _version()
    os.makedirs(os.path.join(metadata_directory, info), exist_ok=True)
    with open(os.path.join(metadata_directory, info, "METADATA"), "w", encoding="utf-8") as f:
        f.write(_metadata())
    return info


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    module, suffix = _build_module()
    version = _version()
    info = "cubemono-%s.dist-info" % version
    name = "cubemono-%s-%s.whl" % (version, _tag())
    files = [("cubemono" + suffix, open(module, "rb").read()),
             (info + "/METADATA", _metadata().encode()),
             (info + "/WHEEL", ("Wheel-Version: 1.0\nGenerator: cubemono_build\nRoot-Is-Purelib: false\nTag: %s\n" % _tag()).encode()),
             (info + "/LICENSE", open(os.path.join(ROOT, "LICENSE"), "rb").read())]
    record = "".join(_record_line(n, d) for n, d in files) + info + "/RECORD,,\n"
    with zipfile.ZipFile(os.path.join(wheel_directory, name), "w", zipfile.ZIP_DEFLATED) as z:
        for n, d in files:
            z.writestr(n, d)
        z.writestr(info + "/RECORD", record)
    return name
