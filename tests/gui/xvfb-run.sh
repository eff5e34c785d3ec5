#!/bin/sh
# xvfb-run.sh COMMAND [ARG]...: runs COMMAND on a private Xvfb screen of 1600x1000 pixels and
# returns its exit status. The X authority file lives in a folder of this script's own, so
# xvfb-run makes no temporary folder; and the command's exit status is taken from a file the
# command's shell writes, not from xvfb-run, whose clean-up can fail after the command is done
# ("problem while cleaning up temporary directory", exit status 5: seen once in CI with a test
# that had passed).
set -u
tmp=$(mktemp -d)
touch "$tmp/Xauthority"
unset XVFB_RUN_TMPDIR
xvfb-run -a -f "$tmp/Xauthority" -s "-screen 0 1600x1000x24" \
  sh -c '"$@"; echo $? > "$0"' "$tmp/status" "$@"
rc=$?
if [ -s "$tmp/status" ]; then
  [ "$rc" -ne 0 ] && [ "$(cat "$tmp/status")" -eq 0 ] && echo "xvfb-run.sh: xvfb-run said $rc after the command passed" >&2
  rc=$(cat "$tmp/status")
fi
rm -rf "$tmp"
exit "$rc"
