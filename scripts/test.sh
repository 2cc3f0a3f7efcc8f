#!/usr/bin/env bash
# The test command: installs what the tests need, then runs every test, C++ (GoogleTest through
# ctest, once plain and once under ASan + UBSan) and Python (pytest), and ends in one summary line.
set -uo pipefail
cd "$(dirname "$0")/.." || exit 1
ROOT=$(pwd)
rc=0
RESULTS="$ROOT/build/test-results"
rm -rf "$RESULTS" && mkdir -p "$RESULTS"
JOBS=${CMAKE_BUILD_PARALLEL_LEVEL:-$(nproc)}

# GoogleTest is not on PyPI: take Debian's package when it is missing.
if [ ! -f /usr/include/gtest/gtest.h ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq || exit 1
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libgtest-dev || exit 1
fi

echo "== installing gimbalkit, its test requirements, Basilisk 2.12.1 and the gimbalkit_bsk extension"
python -m pip install --quiet --disable-pip-version-check ".[test,basilisk]" ./swig || exit 1
# The Basilisk cross-validation must run here, never skip.
export GIMBALKIT_REQUIRE_BASILISK=1

PREFIX="$(python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
cpp_suite() {  # name, extra cmake args...
  local name=$1; shift
  echo "== C++ tests ($name)"
  cmake -S . -B "build/$name" -G Ninja -DGK_BUILD_TESTS=ON -DGK_WERROR=ON \
    -DCMAKE_PREFIX_PATH="$PREFIX" "$@" > "build/$name.configure.log" || return 1
  cmake --build "build/$name" --parallel "$JOBS" || return 1
  (cd "build/$name" && ctest --parallel "$JOBS" --output-on-failure --no-tests=error \
    --output-junit "$RESULTS/ctest-$name.xml")
}
cpp_suite cpp-tests -DCMAKE_BUILD_TYPE=Release || rc=1
cpp_suite cpp-tests-sanitize -DCMAKE_BUILD_TYPE=Debug -DGK_SANITIZE=ON || rc=1

echo "== Python tests"
# Run from a scratch directory so that the installed package, not the source tree, is imported.
(cd "$RESULTS" && python -m pytest -q -p no:cacheprovider "$ROOT/tests/python" \
  --junitxml="$RESULTS/pytest.xml") || rc=1

# One closing line over every report; it fails when a suite failed or no test ran.
python scripts/summarize_tests.py "$RESULTS"/*.xml || rc=1
exit $rc
