#!/usr/bin/env bash
# The test suite under the sanitizers (Clang), each in its own build folder:
#   build-sanitize  AddressSanitizer + UndefinedBehaviorSanitizer with libFuzzer's coverage:
#                   every test but five kinds, then each fuzz target for ARDL_FUZZ_SECONDS
#                   (default 25; 0 skips them). Left out: the tests that count allocations by
#                   interposing malloc (the sanitizer owns malloc), the KDL oracle (it loads KDL
#                   with RTLD_DEEPBIND, which the sanitizer runtime refuses) and the packaging
#                   test (it builds an unsanitized consumer against the installed library);
#                   and the semi-parametric controllers' MuJoCo closed loops (SemiParametricInMujoco:
#                   up to 112 s of simulated learning, most of an hour under the sanitizers; the
#                   same code runs sanitized in the controller, learning and doc-snippet tests)
#                   and long_run_60s (60 s of simulated time against drift, over a minute
#                   sanitized; the same controllers run sanitized in AdaptiveControlInMujoco);
#   build-tsan      ThreadSanitizer: the library and the test of threads sharing one model.
# Any report fails the run (halt_on_error, no recovery from undefined behaviour). Debug builds
# (Eigen's bounds assertions on) at -O1 with line tables only (-g1: full -g triples the build).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
fuzz_seconds="${ARDL_FUZZ_SECONDS:-25}"
export CC=clang CXX=clang++

asan="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="$asan" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DARDL_BUILD_BENCHMARKS=OFF -DARDL_BUILD_FUZZERS=ON -DARDL_BUILD_PYTHON=OFF
cmake --build build-sanitize -j "$jobs"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
ctest --test-dir build-sanitize --output-on-failure -j "$jobs" -E "NoAllocation|KdlOracle|packaging_consumer|SemiParametricInMujoco|long_run_60s"
if [ "$fuzz_seconds" -gt 0 ]; then ./scripts/run_fuzzers.sh "$fuzz_seconds"; fi

tsan="-O1 -g1 -fno-omit-frame-pointer -fsanitize=thread"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="$tsan" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" \
  -DARDL_BUILD_BENCHMARKS=OFF -DARDL_BUILD_SIM=OFF -DARDL_BUILD_APPS=OFF -DARDL_BUILD_EXAMPLES=OFF \
  -DARDL_BUILD_PYTHON=OFF
cmake --build build-tsan -j "$jobs" --target ardl_thread_tests
TSAN_OPTIONS="halt_on_error=1" build-tsan/tests/ardl_thread_tests
