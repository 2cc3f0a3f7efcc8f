#!/usr/bin/env bash
# Regenerate the type stubs of gimbalkit._core (python/gimbalkit/_core/*.pyi) from a build.
# Usage: scripts/gen_stubs.sh [build-name]   (default: dev; builds it first)
set -euo pipefail
cd "$(dirname "$0")/.."
NAME=${1:-dev}
scripts/dev_build.sh "$NAME" --target _core > /dev/null
python -m pip install --quiet --disable-pip-version-check "pybind11-stubgen>=2.5"
TMP=$(mktemp -d)
GIMBALKIT_BUILD_DIR="build/$NAME" PYTHONPATH=python python -m pybind11_stubgen gimbalkit._core \
  -o "$TMP" --numpy-array-use-type-var > /dev/null
rm -rf python/gimbalkit/_core
cp -r "$TMP/gimbalkit/_core" python/gimbalkit/_core
rm -rf "$TMP"
echo "stubs written to python/gimbalkit/_core/"
