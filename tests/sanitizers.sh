#!/bin/sh
# The sanitizer runs of CI (cmake/build.sh test), each suite once:
#  - asan (AddressSanitizer + UndefinedBehaviorSanitizer, leaks checked): the core tests and the
#    block tests of every plug-in, with the plug-ins and the tools they start built the same way;
#  - tsan (ThreadSanitizer): the scheduler, the passes, the detached executor, sessions, sub-nets
#    and feedback loops: the code where threads meet.
# Suppressions: tests/lsan.supp and tests/tsan.supp, one line each, with the reason above it.
# The asan preset defines EIGEN_MALLOC_ALREADY_ALIGNED=1: Eigen turns it off by itself under
# AddressSanitizer and then frees point clouds with its own scheme, while Debian's PCL, built
# without it, allocates them with malloc (a false heap-buffer-overflow, and a real mismatch).
#
#   tests/sanitizers.sh [JOBS] [asan|tsan ...]
set -e
cd "$(dirname "$0")/.."
jobs=${1:-2}
[ $# -gt 0 ] && shift
which=${*:-asan tsan}
blocks="inet_crash_tests inet_bag_tests inet_calib_tests inet_detect_tests inet_features_tests inet_genicam_tests
  inet_imgproc_tests inet_io_tests inet_measure_tests inet_net_tests inet_pointcloud_tests inet_robot_tests
  inet_robot_device_tests inet_scalar_tests inet_segmentation_tests inet_shape_tests inet_stereo_tests
  inet_sync_tests inet_video_tests inet_viz_tests inet_photo_tests inet_ximgproc_tests inet_analysis_tests"
for preset in $which; do
  start=$(date +%s)
  cmake --preset "$preset" -DINET_BUILD_DESIGNER=OFF >/dev/null
  case "$preset" in
    asan)
      # shellcheck disable=SC2086
      cmake --build --preset asan -j "$jobs" --target inet_core_tests $blocks
      ctest --preset asan -j "$jobs" -L '^(core|blocks)$'
      ;;
    tsan)
      cmake --build --preset tsan -j "$jobs" --target inet_core_tests
      ctest --preset tsan -j "$jobs" -R '^(Scheduler|Passes|Detached|Session|SubNet|SubNetSplit|Feedback|FeedbackStrategies|EventLog)\.'
      ;;
    *)
      echo "tests/sanitizers.sh: no sanitizer preset '$preset' (asan, tsan)" >&2
      exit 2
      ;;
  esac
  echo "== $preset: built and passed in $(( $(date +%s) - start )) s =="
done
