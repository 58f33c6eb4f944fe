#!/usr/bin/env bash
# Every test suite, from a fresh Debian 12 machine to CTest's summary:
#   installs missing packages (as root), builds the SH2A toolchain unless cached,
#   configures and builds the native, asan, tsan and sh2a presets, then runs all their
#   tests in one CTest invocation (native + sanitizers + fuzzers + SH2A simulator).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$(pwd)
jobs="${RD_JOBS:-2}"
start=$(date +%s)
step() { printf '[run-all %4ds] %s\n' "$(( $(date +%s) - start ))" "$*"; }

step "Debian packages"
./toolchain/install-deps.sh all

step "SH2A cross toolchain"
prefix=$(RD_JOBS="$jobs" ./toolchain/build-sh2a-toolchain.sh | tail -n1)
export RD_SH2A_TOOLCHAIN_PREFIX="$prefix"

step "native build (GCC)"
cmake --preset native -DRD_ALSO_TEST_BUILDS="$root/build/asan;$root/build/tsan;$root/build/sh2a" >/dev/null
cmake --build --preset native -j "$jobs"

step "sanitizer + fuzz build (clang, ASan + UBSan)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"

step "thread sanitizer build (clang, TSan; host suites)"
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j "$jobs"

step "SH2A build"
cmake --preset sh2a -DRD_SH2A_TOOLCHAIN_PREFIX="$prefix" >/dev/null
cmake --build --preset sh2a -j "$jobs"

step "all suites"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/tsan.supp"
ctest --test-dir build/native --output-on-failure -j "$jobs"
