#!/bin/sh
# Installs every Debian 12 package ImageNets needs to build, test and run.
# Runs apt-get as root (directly, or through sudo when available).
set -e
PKGS="build-essential cmake ninja-build ccache pkg-config file
qt6-base-dev libqt6opengl6-dev libgl-dev
libopencv-dev opencv-doc opencv-data
libpcl-dev libeigen3-dev libtinyxml2-dev libtbb-dev
libgtest-dev libgmock-dev libbenchmark-dev
liburdfdom-dev libassimp-dev liborocos-kdl-dev libkdl-parser-dev
libgstreamer1.0-dev libgstreamer-plugins-base1.0-dev gstreamer1.0-plugins-base gstreamer1.0-plugins-good
libaravis-dev
librosbag-storage-dev libsensor-msgs-dev libgeometry-msgs-dev libstd-msgs-dev python3-rosbag
libroscpp-dev libcv-bridge-dev libtf2-ros-dev libpcl-conversions-dev libnodeletlib-dev libnodeletlib-tools
libdiagnostic-msgs-dev ros-core python3-rostopic python3-rosnode python3-sensor-msgs python3-geometry-msgs python3-std-msgs
python3-diagnostic-msgs python3-rosparam python3-rospy python3-dynamic-reconfigure libdynamic-reconfigure-config-init-mutex-dev
clang-14 libclang-rt-14-dev
libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc openssl python3-grpcio python3-protobuf
xvfb xauth python3"
if [ "$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "Installing Debian packages:$missing"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends $missing
fi
