#!/bin/sh
# check-port-handles.sh SOURCE_DIR: no block reads or writes a port by a bare number. Blocks
# name their ports with handles (logicnet/Ports.h); a number in ctx.in<T>(0), ctx.out(1, ...),
# ctx.has(2), requireImage(ctx, 0) ... is an error that names the file and line.
set -u
src=$1
found=$(grep -rnE \
  -e '\b(ctx|c|context)\.(in|out|has|value|number|setOutput)(<[^>]*>)?\( *[0-9]' \
  -e '\((ctx|c|context), *[0-9]+ *[,)]' \
  --include='*.cpp' --include='*.h' \
  "$src/plugins" "$src/tests/plugins" "$src/docs/examples" "$src/core/src/CoreBlocks.cpp" "$src/core/src/CoreBlocks.h")
if [ -n "$found" ]; then
  echo "ports addressed by number (use the block's port handles, logicnet/Ports.h):"
  echo "$found"
  exit 1
fi
echo "every block addresses its ports by handle"
