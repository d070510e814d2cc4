#!/bin/sh
# tests/cli/test_cli.sh LUZ - the command line's behaviour: usage errors,
# bad scenes (message with position, exit 1, no output file), outputs.
# Ends with "N passed, N failed".
LUZ=${1:-build/luz}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0

ok() { pass=$((pass + 1)); echo "PASS $1"; }
bad() { fail=$((fail + 1)); echo "FAIL $1"; shift; for l in "$@"; do echo "    $l"; done; }

# expect NAME STATUS PATTERN -- ARGS...: runs luz, checks the exit status and
# that stderr+stdout match the extended regex PATTERN.
expect() {
    name=$1; want=$2; pat=$3; shift 4
    "$LUZ" "$@" > "$TMP/out" 2>&1
    got=$?
    if [ "$got" -ne "$want" ]; then
        bad "$name" "exit $got, expected $want" "$(head -5 "$TMP/out")"
    elif [ -n "$pat" ] && ! grep -Eq "$pat" "$TMP/out"; then
        bad "$name" "output lacks /$pat/:" "$(head -5 "$TMP/out")"
    else
        ok "$name"
    fi
}

expect cli_help 0 '^usage: luz' -- --help
expect cli_version 0 '^luz [0-9]+\.[0-9]+' -- --version
expect cli_unknown_option 2 "unknown option '--frobnicate'" -- --frobnicate
expect cli_negative_size 2 "invalid image size '-5'" -- -W -5
expect cli_zero_size 2 "invalid image size" -- +W0
expect cli_bits_pfm 2 "PFM is always 32-bit" -- --bits 16 -o "$TMP/x.pfm"
expect cli_bits_value 2 "takes 8 or 16" -- --bits 12
expect cli_explain_outside 2 "outside the 10x10 image" -- -W 10 -H 10 --explain 10,3
expect cli_missing_arg 2 "needs an argument" -- -o
expect cli_two_scenes 2 "only one scene" -- a.pov b.pov

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
