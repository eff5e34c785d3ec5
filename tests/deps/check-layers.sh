#!/bin/sh
# The layers (docs/architecture.md): the engine library builds and links without OpenCV, Eigen
# or PCL; the vocabularies it does not carry live in libraries of their own.
#   check-layers.sh CXX SOURCE_DIR ENGINE_LIB QTCORE_INCLUDES...
# Every public header of the engine is compiled alone with the Qt include folders only (no
# OpenCV, Eigen or PCL on the include path); the engine's sources include none of them; the
# engine library needs none of them, directly or through another library.
set -u
cxx=${1:?compiler}
src=${2:?source dir}
lib=${3:?engine library}
shift 3
qt=""
for d in "$@"; do qt="$qt -I$d"; done
fail=0
for h in "$src"/core/include/logicnet/*.h; do
  # shellcheck disable=SC2086
  if ! echo "#include \"logicnet/$(basename "$h")\"" | "$cxx" -std=c++20 -fsyntax-only -x c++ -I"$src/core/include" $qt - 2> /tmp/inet-layers.$$; then
    echo "FAIL: engine header $(basename "$h") does not compile without OpenCV, Eigen and PCL:"
    head -5 /tmp/inet-layers.$$
    fail=1
  fi
done
rm -f /tmp/inet-layers.$$
if grep -lE '#include *<(opencv2|Eigen|pcl)/' "$src"/core/src/*.cpp "$src"/core/src/*.h "$src"/core/src/feedback/*; then
  echo "FAIL: the engine's sources above include OpenCV, Eigen or PCL"
  fail=1
fi
if ldd "$lib" | grep -E 'libopencv|libpcl|libvtk'; then
  echo "FAIL: $lib loads OpenCV, PCL or VTK"
  fail=1
fi
[ $fail -eq 0 ] && echo "ok: the engine builds and links without OpenCV, Eigen and PCL"
exit $fail
