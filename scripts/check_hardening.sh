#!/usr/bin/env bash
# The hardening checks of issue 8, in a build folder of their own (default build-hardening):
# clang with AddressSanitizer + UndefinedBehaviorSanitizer and libFuzzer (MPS_HARDENING,
# cmake/hardening.cmake); then the hostile-input corpus, the kill/resume test and the two fuzz
# targets (60 s each, MPS_FUZZ_SECONDS) under the sanitizers. Not part of the default test run
# (it builds the project a second time); CTest labels: hostile_input, checkpoint, fuzz.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-hardening}"
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMPS_HARDENING=ON \
  -DMPS_FUZZ_SECONDS="${MPS_FUZZ_SECONDS:-60}"
ninja -C "$build" -j"${JOBS:-2}" mps fuzz_case_reader fuzz_mesh_reader
# Leaks of the third-party libraries (VTK, gmsh) at exit are not what this checks.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=0" UBSAN_OPTIONS="print_stacktrace=1"
cd "$build" && ctest --output-on-failure -L "hostile_input|checkpoint|fuzz"
