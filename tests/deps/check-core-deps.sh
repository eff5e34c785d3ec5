#!/bin/sh
# The core library may use QtCore only: never QtGui, QtWidgets, QtOpenGL or VTK.
set -u
lib=${1:?core library}
if readelf -d "$lib" | grep NEEDED | grep -E 'libQt6(Gui|Widgets|OpenGL)|libvtk|libQt5'; then
  echo "FAIL: $lib links a forbidden library directly"
  exit 1
fi
if ldd "$lib" | grep -E 'libQt6(Gui|Widgets|OpenGL)|libvtk|libQt5'; then
  echo "FAIL: $lib loads a forbidden library"
  exit 1
fi
readelf -d "$lib" | grep -q 'libQt6Core' || { echo "FAIL: $lib does not link QtCore (is this the core library?)"; exit 1; }
echo "ok: $lib needs QtCore only"
