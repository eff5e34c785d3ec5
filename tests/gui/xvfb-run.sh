#!/bin/sh
# xvfb-run.sh COMMAND [ARG]...: runs COMMAND on a private Xvfb screen of 1600x1000 pixels and
# returns its exit status. The X authority file lives in a folder of this script's own, so
# xvfb-run makes no temporary folder (its clean-up of one can fail and would then replace the
# command's exit status by 5).
set -u
tmp=$(mktemp -d)
touch "$tmp/Xauthority"
xvfb-run -a -f "$tmp/Xauthority" -s "-screen 0 1600x1000x24" "$@"
rc=$?
rm -rf "$tmp"
exit $rc
