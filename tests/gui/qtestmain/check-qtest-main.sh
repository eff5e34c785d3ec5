#!/bin/sh
# check-qtest-main.sh PROGRAM SHARED-NAME-PROGRAM CMAKE LISTING-SCRIPT OUT-FOLDER
# What the GUI tests' discovery relies on, checked on two small programs built on
# inet_gui_test_main (tests/gui/GuiTestMain.h): the functions listed (all, serial), the runs of
# chosen functions and of all classes, and the refusals (unknown function, a shared name).
set -u
prog=${1:?program}
shared=${2:?program with a shared name}
cmake=${3:?cmake}
script=${4:?InetQtTestFunctions.cmake}
out=${5:?output folder}
export QT_QPA_PLATFORM=offscreen
mkdir -p "$out"
rm -f "$out/functions.cmake" "$out/shared.cmake"
fail() { echo "FAIL: $*"; exit 1; }
nl='
'

got=$("$prog" -functions) || fail "-functions exited with $?"
want="alphaCounts()${nl}alphaMeasures()${nl}betaAdds()${nl}betaFails()"
[ "$got" = "$want" ] || fail "-functions listed:${nl}$got${nl}instead of:${nl}$want"
got=$("$prog" -serial-functions) || fail "-serial-functions exited with $?"
[ "$got" = "alphaMeasures()" ] || fail "-serial-functions listed: $got"

# One function of one class: only that class runs, with QTest's options.
log=$("$prog" -v1 betaAdds 2>&1) || fail "betaAdds failed: $log"
echo "$log" | grep -q "PASS   : BetaTests::betaAdds()" || fail "betaAdds did not run: $log"
echo "$log" | grep -q "AlphaTests" && fail "AlphaTests ran for betaAdds: $log"
echo "$log" | grep -q "betaFails" && fail "betaFails ran for betaAdds: $log"
# Functions of two classes: both run.
log=$("$prog" alphaMeasures betaAdds 2>&1) || fail "alphaMeasures betaAdds failed: $log"
echo "$log" | grep -q "PASS   : AlphaTests::alphaMeasures()" && echo "$log" | grep -q "PASS   : BetaTests::betaAdds()" ||
  fail "not both ran: $log"
# All classes, in the order of their names; the failure is counted in the exit code.
log=$("$prog" 2>&1)
rc=$?
[ "$rc" -eq 1 ] || fail "a full run with one failing function exited with $rc: $log"
order=$(echo "$log" | sed -n 's/^\*\*\*\*\*\*\*\*\* Start testing of \([A-Za-z]*\).*/\1/p' | tr '\n' ' ')
[ "$order" = "AlphaTests BetaTests " ] || fail "the classes ran in the order: $order"
echo "$log" | grep -q "FAIL!  : BetaTests::betaFails()" || fail "betaFails did not fail: $log"

# Refusals, with their reasons.
log=$("$prog" noSuchFunction 2>&1) && fail "an unknown function was accepted: $log"
echo "$log" | grep -q "Unknown test function: 'noSuchFunction'" || fail "no reason for the unknown function: $log"
log=$("$shared" -functions 2>&1) && fail "a name two classes share was listed: $log"
echo "$log" | grep -q "sameName() of SecondTests is also in another class" || fail "no reason for the shared name: $log"

# The build's listing writes what ctest reads, and fails, saying why, on the shared name.
"$cmake" -D "EXECUTABLE=$prog" -D "OUTPUT=$out/functions.cmake" -P "$script" || fail "the listing failed"
grep -qx 'set(INET_QTEST_FUNCTIONS "alphaCounts;alphaMeasures;betaAdds;betaFails")' "$out/functions.cmake" &&
  grep -qx 'set(INET_QTEST_SERIAL "alphaMeasures")' "$out/functions.cmake" || fail "the listing wrote: $(cat "$out/functions.cmake")"
log=$("$cmake" -D "EXECUTABLE=$shared" -D "OUTPUT=$out/shared.cmake" -P "$script" 2>&1) && fail "the listing took a shared name"
flat=$(echo "$log" | tr -s ' \n' '  ')  # CMake wraps its messages
echo "$flat" | grep -q "tests cannot be listed" && echo "$flat" | grep -q "sameName() of SecondTests is also in another class" ||
  fail "the listing did not say why: $log"
[ -e "$out/shared.cmake" ] && fail "the listing left a file for the shared name"
echo "ok: listed, ran and refused as ctest's discovery expects"
