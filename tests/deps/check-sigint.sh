#!/bin/sh
# SIGINT stops a running net within a second and inet-run exits with code 3.
run=${1:?inet-run}
net=${2:?net}
"$run" "$net" > /tmp/inet-sigint.$$ 2>&1 &
pid=$!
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
