#!/bin/sh
# Installs the build into a temporary prefix, then builds the examples in docs/examples
# against the installed CMake package, as a robot application and a plug-in author would,
# and runs them.
set -eu
src=${1:?source dir}
build=${2:?build dir}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for ex in robot-app plugin; do
  cmake -S "$src/docs/examples/$ex" -B "$work/$ex" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" \
        -DCMAKE_BUILD_TYPE=Release > "$work/$ex.log" 2>&1 || { cat "$work/$ex.log"; exit 1; }
  cmake --build "$work/$ex" > "$work/$ex-build.log" 2>&1 || { cat "$work/$ex-build.log"; exit 1; }
done
# The plug-in built out of tree is found through INET_PLUGIN_PATH; the product's own plug-ins
# are found beside the installed core library with no variable at all.
out=$(INET_PLUGIN_PATH="$work/plugin" "$work/prefix/bin/inet-inspect")
echo "$out" | grep -q "Example/Invert" || { echo "FAIL: the out-of-tree plug-in is not listed"; echo "$out"; exit 1; }
echo "$out" | grep -q "Segmentation/Threshold" || { echo "FAIL: installed plug-ins not found"; exit 1; }
INET_PLUGIN_PATH="$work/plugin" "$work/robot-app/robot-app" "$src/nets/gray-threshold.inet" \
   /usr/share/doc/opencv-doc/examples/data/fruits.jpg "$work/out.png"
test -s "$work/out.png" || { echo "FAIL: the robot application wrote nothing"; exit 1; }
echo "ok: installed package used out of tree"
