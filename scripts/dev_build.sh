#!/usr/bin/env bash
# Development build: configures and builds build/<name> (C++ tests + Python extension) and prints
# how to run them. Usage: scripts/dev_build.sh [name] [cmake --build args...]
set -euo pipefail
cd "$(dirname "$0")/.."
NAME=${1:-dev}; shift || true
PREFIX="$(python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
PYBIND="$(python -c 'import pybind11; print(pybind11.get_cmake_dir())')"
if [ ! -f "build/$NAME/build.ninja" ]; then
  cmake -S . -B "build/$NAME" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGK_BUILD_TESTS=ON \
    -DGK_BUILD_PYTHON=ON -DCMAKE_PREFIX_PATH="$PREFIX;$PYBIND" > "build/$NAME.configure.log"
fi
cmake --build "build/$NAME" "$@"
echo "built build/$NAME: (cd build/$NAME && ctest) ; GIMBALKIT_BUILD_DIR=build/$NAME PYTHONPATH=python python -m pytest tests/python"
