#!/bin/sh
# ImageNets set-up, build and run on Debian 12. Installs what it needs (apt-get, as root).
#
#   cmake/build.sh run    build, then run the main job: the Designer on a demo net when a
#                         display is available (DISPLAY set), else the headless runner on it
#   cmake/build.sh test   build everything (warnings are errors), run all tests, run the
#                         fuzzers for a bounded time (tests/fuzz), then the sanitizer suites
set -e
cd "$(dirname "$0")/.."
what=${1:-run}
./cmake/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
case "$what" in
  run)
    cmake --preset release >/dev/null
    # The product only: the tools, the Designer and the plug-ins (the tests build with 'test').
    cmake --build --preset release -j "$jobs" --target inet_plugins inet-run inet-inspect imagenet-designer
    mkdir -p out
    if [ -n "${DISPLAY:-}" ] && [ -x build/release/bin/imagenet-designer ]; then
      echo "== ImageNet Designer on nets/gray-threshold.inet (press F5 to run) =="
      exec ./build/release/bin/imagenet-designer nets/gray-threshold.inet
    fi
    echo "== no display: inet-run nets/gray-threshold.inet (the paper's Table 4 task) =="
    ./build/release/bin/inet-run nets/gray-threshold.inet --set threshold.value=97 \
        --save threshold.image=out/gray-threshold.png --print threshold.threshold --profile
    ;;
  test)
    cmake --preset ci
    cmake --build --preset ci -j "$jobs"
    ctest --preset ci -j "$jobs"
    # Every reader of outside bytes under libFuzzer (clang, address and undefined sanitizers),
    # each for a bounded time from the shipped files and the tests' malformed ones.
    cmake --preset fuzz >/dev/null
    cmake --build --preset fuzz -j "$jobs"
    ./tests/fuzz/run-fuzzers.sh build/fuzz "${INET_FUZZ_SECONDS:-30}"
    # The core and every plug-in's block tests under AddressSanitizer + UndefinedBehaviorSanitizer,
    # and the scheduler, session and feedback tests under ThreadSanitizer (each suite once: the
    # Designer's and the remote engine's run in the ci build only). tests/sanitizers.sh says how.
    ./tests/sanitizers.sh "$jobs"
    ;;
  *)
    echo "usage: cmake/build.sh run|test" >&2
    exit 2
    ;;
esac
