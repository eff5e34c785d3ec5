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
# Every library of the package, with the headers it installs, used from a project of its own:
# the engine, the vision and robot vocabularies, and the point-cloud component.
mkdir -p "$work/layers"
cat > "$work/layers/CMakeLists.txt" <<'CML'
cmake_minimum_required(VERSION 3.25)
project(layers LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ImageNets REQUIRED COMPONENTS PointCloud)
add_executable(layers main.cpp)
target_link_libraries(layers PRIVATE ImageNets::LogicNet ImageNets::Vision ImageNets::Robot ImageNets::PointCloud
  ImageNets::CloudFiles)
CML
cat > "$work/layers/main.cpp" <<'CPP'
#include <logicnet/CameraModel.h>
#include <logicnet/Checks.h>
#include <logicnet/CloudFiles.h>
#include <logicnet/Net.h>
#include <logicnet/Payloads.h>
#include <logicnet/PointCloud.h>
#include <logicnet/RobotModel.h>
#include <logicnet/Types.h>
#include <iostream>
int main() {
  inet::PointCloud pc;
  pcl::PointXYZRGB p;
  p.x = 1, p.y = 2, p.z = 3;
  pc.push_back(p);
  inet::RobotModel robot;
  std::cout << inet::Value::make<cv::Mat>(inet::type::Image, cv::Mat(3, 4, CV_8UC1)).describe() << "; "
            << inet::Value::make<inet::PointCloud>(inet::type::PointCloud, pc).describe() << "; "
            << inet::fileFormats(inet::type::PointCloud).size() << " cloud format(s); " << robot.links.size() << " links\n";
}
CPP
cmake -S "$work/layers" -B "$work/layers/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/layers.log" 2>&1 &&
  cmake --build "$work/layers/build" >> "$work/layers.log" 2>&1 || { cat "$work/layers.log"; exit 1; }
said=$("$work/layers/build/layers")
test "$said" = "image 4x3 CV_8UC1; point cloud of 1 point; 1 cloud format(s); 0 links" ||
  { echo "FAIL: the vocabulary libraries: $said"; exit 1; }
# The plug-in built out of tree is found through INET_PLUGIN_PATH; the product's own plug-ins
# are found beside the installed core library with no variable at all.
out=$(INET_PLUGIN_PATH="$work/plugin" "$work/prefix/bin/inet-inspect")
echo "$out" | grep -q "Example/Invert" || { echo "FAIL: the out-of-tree plug-in is not listed"; echo "$out"; exit 1; }
echo "$out" | grep -q "Segmentation/Threshold" || { echo "FAIL: installed plug-ins not found"; exit 1; }
INET_PLUGIN_PATH="$work/plugin" "$work/robot-app/robot-app" "$src/nets/gray-threshold.inet" \
   /usr/share/doc/opencv-doc/examples/data/fruits.jpg "$work/out.png"
test -s "$work/out.png" || { echo "FAIL: the robot application wrote nothing"; exit 1; }
# The same in an engine process of its own (the installed inet-run): the same pixels.
INET_PLUGIN_PATH="$work/plugin" INET_ENGINE_PROGRAM="$work/prefix/bin/inet-run" "$work/robot-app/robot-app" --isolated \
   "$src/nets/gray-threshold.inet" /usr/share/doc/opencv-doc/examples/data/fruits.jpg "$work/out-isolated.png"
cmp "$work/out.png" "$work/out-isolated.png" || { echo "FAIL: the isolated robot application computed other pixels"; exit 1; }

# The plug-in's own data type, known to nothing but the plug-in: its values print, save and
# show in the Designer through what the type registers (description, CSV format, table view).
# The per-channel means are checked against Measure/MeanStdDev's on the same image.
img=/usr/share/doc/opencv-doc/examples/data/fruits.jpg
cat > "$work/stats.inet" <<NET
<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="IO/LoadImage" name="load" x="0" y="0"><param name="path">$img</param></block>
  <block id="2" type="Example/ChannelStats" name="stats" x="300" y="0"/>
  <block id="3" type="Measure/MeanStdDev" name="ref" x="300" y="150"/>
  <link from="1" out="image" to="2" in="image"/>
  <link from="1" out="image" to="3" in="image"/>
</inet>
NET
printed=$(INET_PLUGIN_PATH="$work/plugin" "$work/prefix/bin/inet-run" "$work/stats.inet" --print stats.stats --quiet)
echo "$printed" | grep -q "3 channel(s), mean" || { echo "FAIL: the plug-in's type does not print itself: $printed"; exit 1; }
INET_PLUGIN_PATH="$work/plugin" "$work/prefix/bin/inet-run" "$work/stats.inet" --quiet \
  --save stats.stats="$work/stats.csv" --save ref.means="$work/means.csv"
head -1 "$work/stats.csv" | grep -q "channel,min,max,mean" || { echo "FAIL: stats.csv"; cat "$work/stats.csv"; exit 1; }
test "$(wc -l < "$work/stats.csv")" -eq 4 || { echo "FAIL: stats.csv has not 3 channels"; cat "$work/stats.csv"; exit 1; }
paste -d, "$work/stats.csv" "$work/means.csv" | awk -F, 'NR > 1 {
    d = $4 - $6; if (d < 0) d = -d; if (d > 1e-9) bad = 1
    if ($2 < 0 || $3 > 255 || $2 > $4 || $4 > $3) bad = 1 }
  END { exit bad }' || { echo "FAIL: the means differ from Measure/MeanStdDev's"; paste "$work/stats.csv" "$work/means.csv"; exit 1; }
err=$(INET_PLUGIN_PATH="$work/plugin" "$work/prefix/bin/inet-run" "$work/stats.inet" --quiet \
  --save stats.stats="$work/stats.png" 2>&1) && { echo "FAIL: a stats value was saved as PNG"; exit 1; }
echo "$err" | grep -q "use .csv" || { echo "FAIL: the wrong extension is not explained: $err"; exit 1; }
if command -v xvfb-run > /dev/null; then
  shown=$(INET_PLUGIN_PATH="$work/plugin" QT_QPA_PLATFORM=xcb "$src/tests/gui/xvfb-run.sh" \
    "$work/prefix/bin/imagenet-designer" "$work/stats.inet" --run --show stats.stats \
    --screenshot "$work/stats-shown.png" --quit 2>&1)
  echo "$shown" | grep -q "stats.stats shown as table: 3 channel(s)" || { echo "FAIL: not shown as a table: $shown"; exit 1; }
  test -s "$work/stats-shown.png" || { echo "FAIL: no screenshot"; exit 1; }
  if [ -n "${INET_GUI_SCREENSHOT_DIR:-}" ]; then cp "$work/stats-shown.png" "$INET_GUI_SCREENSHOT_DIR/example-type-in-viewer.png"; fi
fi
echo "ok: installed package used out of tree, with a plug-in's own type"
