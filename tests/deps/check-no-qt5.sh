#!/bin/sh
# Fails if any ELF file the build produced (executables, libraries, plug-ins) loads Qt5.
# Debian's opencv_highgui/cvv/ccalib and PCL's visualization link Qt5, which clashes with Qt6.
set -u
build=${1:?build dir}
bad=0
count=0
for f in $(find "$build" -type f \( -perm -u+x -o -name '*.so' -o -name '*.so.*' \) -not -path '*/CMakeFiles/*' -not -path '*/oot/*'); do
  file -b "$f" | grep -q '^ELF' || continue
  count=$((count + 1))
  if ldd "$f" 2>/dev/null | grep -q 'libQt5'; then
    echo "FAIL: $f loads Qt5:"
    ldd "$f" | grep libQt5
    bad=1
  fi
done
echo "checked $count binaries"
[ "$count" -gt 3 ] || { echo "FAIL: found too few binaries in $build"; exit 1; }
exit $bad
