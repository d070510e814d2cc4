#!/bin/sh
# tests/run.sh - runs every test suite of luz and ends with ONE line
# "N passed, N failed" summing them (each unit test, each CLI check, the
# embedding example and each cross-check scene count once).  Exit status is
# non-zero if and only if something failed.
#   sh tests/run.sh [PREFIX]     PREFIX filters unit tests by name
T="$1"
total_pass=0
total_fail=0
log=build/test/logs
mkdir -p "$log"

# Adds the counts of a suite whose output ends with "N passed, N failed".
count() {
    name=$1
    file=$2
    line=$(grep -E '[0-9]+ passed, [0-9]+ failed' "$file" | tail -n 1)
    p=$(echo "$line" | awk '{ for (i = 2; i <= NF; i++) if ($i == "passed,") print $(i-1) }')
    f=$(echo "$line" | awk '{ for (i = 2; i <= NF; i++) if ($i ~ /^failed/) print $(i-1) }')
    if [ -z "$p" ] || [ -z "$f" ]; then
        echo "$name: no summary line (suite crashed?)"
        p=0
        f=1
    fi
    total_pass=$((total_pass + p))
    total_fail=$((total_fail + f))
    echo "== $name: $p passed, $f failed"
}

echo "== unit tests (ASan + UBSan)"
./build/test/unit $T > "$log/unit.txt" 2>&1
grep -E '^FAIL|^    ' "$log/unit.txt"
count unit "$log/unit.txt"

if [ -z "$T" ]; then
    echo "== embedding example (tests/api/embed.c, luz.h only)"
    if ./build/test/embed > "$log/embed.txt" 2>&1; then
        echo "1 passed, 0 failed" >> "$log/embed.txt"
    else
        cat "$log/embed.txt"
        echo "0 passed, 1 failed" >> "$log/embed.txt"
    fi
    count embed "$log/embed.txt"

    echo "== command line (tests/cli/test_cli.sh)"
    sh tests/cli/test_cli.sh build/test/luz > "$log/cli.txt" 2>&1
    grep -E '^FAIL|^    ' "$log/cli.txt"
    count cli "$log/cli.txt"

    if [ -x build/test/preview_window ]; then
        echo "== GL window under Xvfb (tests/preview/run.sh)"
        sh tests/preview/run.sh build/test/preview_window > "$log/window.txt" 2>&1
        grep -E '^FAIL|^    |skipped' "$log/window.txt"
        count window "$log/window.txt"
    fi

    echo "== make install and pkg-config (tests/install.sh)"
    sh tests/install.sh > "$log/install.txt" 2>&1
    grep -E '^FAIL|^    ' "$log/install.txt"
    count install "$log/install.txt"

    echo "== symbol hygiene (tests/symbols.sh)"
    sh tests/symbols.sh > "$log/symbols.txt" 2>&1
    grep -E '^FAIL|^    ' "$log/symbols.txt"
    count symbols "$log/symbols.txt"

    if command -v povray > /dev/null 2>&1; then
        echo "== chapter scenes with a POV-Ray equivalent (tools/gallery.sh --xcheck)"
        sh tools/gallery.sh --xcheck > "$log/chapter.txt" 2>&1
        grep -E '^FAIL' "$log/chapter.txt"
        count chapter "$log/chapter.txt"
    fi

    if [ -f tools/crosscheck.sh ]; then
        echo "== cross-check against POV-Ray (tools/crosscheck.sh)"
        sh tools/crosscheck.sh > "$log/crosscheck.txt" 2>&1
        grep -E 'FAIL|POV-Ray|references' "$log/crosscheck.txt" | head -60
        count crosscheck "$log/crosscheck.txt"
    fi
fi

echo "$total_pass passed, $total_fail failed"
[ "$total_fail" -eq 0 ]
