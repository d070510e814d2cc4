#!/bin/sh
# tests/symbols.sh - symbol hygiene: every global symbol libluz.a defines starts
# with luz_ or lz_, and libluz.so exports exactly the functions luz.h declares.
# Ends with "N passed, N failed".
pass=0
fail=0
bad_static=$(nm -g --defined-only build/libluz.a 2>/dev/null | awk 'NF == 3 { print $3 }' |
    grep -Ev '^(luz_|lz_)' | sort -u)
if [ -z "$bad_static" ]; then
    pass=$((pass + 1)); echo "PASS symbols_static_prefix"
else
    fail=$((fail + 1)); echo "FAIL symbols_static_prefix"; echo "$bad_static" | sed 's/^/    /'
fi
exported=$(nm -D --defined-only build/libluz.so | awk 'NF == 3 && $2 == "T" { print $3 }' | sort -u)
declared=$(sed -n 's/^LUZ_API [^(]*[ *]\(luz_[a-z0-9_]*\)(.*/\1/p' include/luz.h | sort -u)
if [ "$exported" = "$declared" ]; then
    pass=$((pass + 1)); echo "PASS symbols_shared_exports"
else
    fail=$((fail + 1)); echo "FAIL symbols_shared_exports"
    echo "    exported but not declared: $(echo "$exported" | grep -vxF "$declared" | tr '\n' ' ')"
    echo "    declared but not exported: $(echo "$declared" | grep -vxF "$exported" | tr '\n' ' ')"
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
