#!/usr/bin/env bash
# Quick start (b): set up, build, and run every test: the whole CTest suite (CPU, GPU on llvmpipe, command
# line, window under Xvfb), the Khronos glTF-Validator over every glTF the project ships or writes, then the CPU-side tests again under ASan + UBSan, then the scene loader under
# libFuzzer (clang; a fixed seed and count, about a minute) and every input that ever broke it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build_dir=${SVOGI_BUILD_DIR:-build}
export MESA_SHADER_CACHE_DIR="$PWD/$build_dir/mesa-shader-cache"
ctest --test-dir "$build_dir" --output-on-failure --timeout 900 -j2
# Every glTF the project ships or writes through the Khronos validator (0 errors).
bash scripts/validate-gltf.sh "$build_dir" --optional

asan_dir=${build_dir}-asan
cmake -S . -B "$asan_dir" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DSVOGI_SANITIZE=ON >/dev/null
cmake --build "$asan_dir" --parallel --target svogi_cpu_tests
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --test-dir "$asan_dir" --output-on-failure -j2

fuzz_dir=${build_dir}-fuzz
cmake -S . -B "$fuzz_dir" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSVOGI_FUZZ=ON >/dev/null
cmake --build "$fuzz_dir" --parallel
ctest --test-dir "$fuzz_dir" --output-on-failure
