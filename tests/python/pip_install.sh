#!/usr/bin/env bash
# `pip install --no-build-isolation .` into a fresh virtual environment (with Debian's NumPy and
# SciPy through --system-site-packages, and no package index at all), then `import cubemono` there
# and run a call against the command line's answer.
#   pip_install.sh BUILD_DIR SOURCE_DIR
# The build reuses BUILD_DIR ($CUBEMONO_BUILD_DIR: the module is brought up to date there, not
# compiled again); a user without it gets a build of its own in build/pip.
set -euo pipefail
build=$(cd "$1" && pwd)
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
(cd "$work" && CUBEMONO_BUILD_DIR="$build" "$work/venv/bin/pip" install --no-build-isolation --no-index --no-cache-dir "$source" > "$work/pip.log" 2>&1) ||
  { cat "$work/pip.log"; exit 1; }
cd "$work"  # not the source tree: the import must come from the environment
"$work/venv/bin/python" - "$build/bin/cubemono" <<'PY'
import subprocess, sys
import cubemono
assert cubemono.__file__.startswith(sys.prefix), cubemono.__file__
out = subprocess.run([sys.argv[1], "--version"], capture_output=True, text=True, check=True).stdout
assert out == "cubemono %s (commit %s)\n" % (cubemono.__version__, cubemono.__commit__), out
assert cubemono.branching(M=4) == {"E": 1, "T2": 1}  # the paper's Table IV, M = 4
print("pip_install: cubemono", cubemono.__version__, "imported from", cubemono.__file__)
PY
"$work/venv/bin/pip" uninstall -y cubemono > /dev/null
