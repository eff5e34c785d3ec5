#!/bin/sh
# The committed block reference equals what inet-inspect generates from the product's plug-ins.
set -eu
inspect=${1:?inet-inspect}
docs=${2:?docs/blocks}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
env -u INET_PLUGIN_PATH "$inspect" --markdown "$tmp" > /dev/null
if ! diff -ru "$docs" "$tmp"; then
  echo "FAIL: docs/blocks is out of date; regenerate it with: inet-inspect --markdown docs/blocks"
  exit 1
fi
echo "ok: the block reference is current"
