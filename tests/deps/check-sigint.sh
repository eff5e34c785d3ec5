#!/bin/sh
# SIGINT stops a running net within a second and inet-run exits with code 3.
run=${1:?inet-run}
net=${2:?net}
"$run" "$net" > /tmp/inet-sigint.$$ 2>&1 &
pid=$!
# Wait until inet-run catches SIGINT (bit 2 of SigCgt in /proc), however long it takes to
# start on a busy machine, then give it a moment to be inside the run.
i=0
while [ $i -lt 600 ]; do
  cgt=$(awk '/^SigCgt:/ {print $2}' /proc/$pid/status 2>/dev/null)
  [ -n "$cgt" ] && [ $(( 0x$cgt & 2 )) -ne 0 ] && break
  sleep 0.1
  i=$((i + 1))
done
sleep 1
start=$(date +%s%N)
kill -INT $pid
wait $pid
code=$?
end=$(date +%s%N)
cat /tmp/inet-sigint.$$
rm -f /tmp/inet-sigint.$$
ms=$(( (end - start) / 1000000 ))
echo "exit code $code, stopped $ms ms after SIGINT"
[ "$code" -eq 3 ] || { echo "FAIL: expected exit code 3"; exit 1; }
[ "$ms" -lt 1000 ] || { echo "FAIL: took longer than 1 s"; exit 1; }
