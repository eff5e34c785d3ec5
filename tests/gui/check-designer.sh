#!/bin/sh
# Runs the real Designer under Xvfb on the Table 4 net: it opens, runs, saves the threshold
# image and a screenshot. The saved pixels must equal inet-run's (which equal plain OpenCV's,
# see Imgproc.InetRunGrayThresholdWritesExactlyWhatOpenCvComputes); the screenshot is kept
# in the build tree for a person to look at.
set -eu
xvfb="$(dirname "$0")/xvfb-run.sh"
designer=${1:?imagenet-designer}
run=${2:?inet-run}
net=${3:?net}
out=${4:?output folder}
mkdir -p "$out"
export XDG_RUNTIME_DIR=$(mktemp -d)
rm -f "$out/designer.png" "$out/designer-threshold.png" "$out/run-threshold.png"
"$run" "$net" --set threshold.value=97 --save "threshold.image=$out/run-threshold.png" --quiet
# the net's own value is 128: set 97 through a copy of the net
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed 's|<param name="value">128</param>|<param name="value">97</param>|' "$net" > "$tmp/net.inet"
timeout 120 "$xvfb" "$designer" "$tmp/net.inet" --run \
    --save "threshold.image=$out/designer-threshold.png" --screenshot "$out/designer.png" --quit
test -s "$out/designer.png" || { echo "FAIL: no screenshot"; exit 1; }
cmp "$out/designer-threshold.png" "$out/run-threshold.png" || { echo "FAIL: the Designer computed other pixels"; exit 1; }
# A net that cannot be loaded: a clear message and exit code 2, no crash.
printf 'not xml' > "$tmp/broken.inet"
set +e
msg=$(timeout 60 "$xvfb" "$designer" "$tmp/broken.inet" --quit 2>&1)
code=$?
set -e
echo "$msg" | grep -q "broken.inet:1: not well-formed XML" || { echo "FAIL: no clear message: $msg"; exit 1; }
[ "$code" -eq 2 ] || { echo "FAIL: exit code $code for a broken net"; exit 1; }
# A block that crashes: run in the Designer's own process (--in-process), it takes the Designer
# down, which names the block and the signal first; run in the engine process (the default), the
# Designer stays up, names them, starts the engine again and the run ends failed (exit code 1).
cat > "$tmp/crash.inet" <<'NET'
<?xml version="1.0" encoding="UTF-8"?>
<inet version="1">
  <block id="1" type="Test/Crash" name="boom" x="0" y="0">
    <param name="how">segfault</param>
  </block>
</inet>
NET
if [ -n "${INET_PLUGIN_PATH:-}" ]; then
  set +e
  msg=$(timeout 60 "$xvfb" "$designer" "$tmp/crash.inet" --in-process --run --quit 2>&1)
  code=$?
  set -e
  echo "$msg" | grep -q "imagenet-designer: crashed in block 'boom' (Test/Crash): SIGSEGV" ||
    { echo "FAIL: the crash does not name its block: $msg"; exit 1; }
  [ "$code" -gt 128 ] || { echo "FAIL: exit code $code after a crash in the Designer's process"; exit 1; }
  set +e
  msg=$(timeout 60 "$xvfb" "$designer" "$tmp/crash.inet" --isolated --run --quit 2>&1)
  code=$?
  set -e
  echo "$msg" | grep -q "imagenet-designer: block 'boom' (Test/Crash) crashed: SIGSEGV (invalid memory access); the engine process was started again" ||
    { echo "FAIL: the isolated crash is not told: $msg"; exit 1; }
  [ "$code" -eq 1 ] || { echo "FAIL: exit code $code after a crash in the engine process (the Designer must survive: 1)"; exit 1; }
fi
echo "ok: the Designer ran the net and computed the same pixels; screenshot in $out/designer.png"
