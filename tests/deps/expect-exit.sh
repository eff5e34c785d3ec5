#!/bin/sh
# expect-exit.sh CODE COMMAND...: runs COMMAND, passes if it exits with CODE and printed a message.
want=$1
shift
out=$("$@" 2>&1)
got=$?
echo "$out"
if [ "$got" -ne "$want" ]; then
  echo "FAIL: exit code $got, expected $want"
  exit 1
fi
[ -n "$out" ] || { echo "FAIL: no message"; exit 1; }
exit 0
