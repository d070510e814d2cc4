#!/bin/sh
# Runs every test suite and ends with one line "N passed, N failed".
# Placeholder: unit tests only until the suites land.
T="$1"
out=$(./build/test/unit $T)
status=$?
echo "$out"
exit $status
