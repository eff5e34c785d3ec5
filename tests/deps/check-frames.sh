#!/bin/sh
# inet-run runs a stream net until its source ends and saves each frame under its number.
set -eu
run=${1:?inet-run}
net=${2:?net}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$run" "$net" --save "plus.sum=$dir/sum%02d.txt" --profile
for i in 0 1 2 3 4; do
  want=$((i + 10))
  got=$(cat "$dir/sum0$i.txt")
  [ "$got" = "$want" ] || { echo "FAIL: frame $i: got '$got', want $want"; exit 1; }
done
[ ! -e "$dir/sum05.txt" ] || { echo "FAIL: ran past the end of the stream"; exit 1; }
"$run" "$net" --frames 2 --save "plus.sum=$dir/two%d.txt" --quiet
[ -e "$dir/two1.txt" ] && [ ! -e "$dir/two2.txt" ] || { echo "FAIL: --frames 2"; exit 1; }
echo "ok: five frames saved, --frames honoured"
