#!/bin/sh
# SPDX-License-Identifier: MIT
# lint_scenes.sh - check the reference scenes against the cross-check's rules (issue 3):
# line 1 is `#version 3.7;`, line 2 `global_settings { assumed_gamma 1.0 ... }`, the camera
# uses `right x*image_width/image_height` or an explicit right/up matching the manifest
# size, no area-light `jitter` (random in POV-Ray), every manifest scene exists and every
# scene is in the manifest, and a looser-than-default threshold has a reason.
# Usage: sh tools/lint_scenes.sh   (from the top of the tree; exit 1 on a problem)
dir=reference_scenes
man=$dir/manifest
bad=0
err() { echo "lint: $*"; bad=1; }
for f in "$dir"/*.pov; do
    n=$(basename "$f" .pov)
    [ "$(sed -n 1p "$f")" = "#version 3.7;" ] || err "$f: line 1 is not '#version 3.7;'"
    sed -n 2p "$f" | grep -q '^global_settings { assumed_gamma 1\.0[ }]' ||
        err "$f: line 2 is not 'global_settings { assumed_gamma 1.0 ... }'"
    grep -v '^[[:space:]]*//' "$f" | grep -q 'jitter' && err "$f: uses jitter"
    grep -q "^$n " "$man" || err "$f: not in $man"
done
awk '!/^[[:space:]]*(#|$)/' "$man" | while read -r n size popts maxabs maxover2 allow reason; do
    f=$dir/$n.pov
    [ -f "$f" ] || { echo "lint: $man: $n: no $f"; echo x >>"${TMPDIR:-/tmp}/lint.$$"; continue; }
    if [ "$maxabs$maxover2$allow" != "---" ] && [ -z "$reason" ]; then
        echo "lint: $man: $n: looser thresholds need a reason"; echo x >>"${TMPDIR:-/tmp}/lint.$$"
    fi
    w=${size%x*} h=${size#*x}
    if ! grep -q 'right x\*image_width/image_height' "$f"; then
        # An explicit right/up (or the default camera): check |right|/|up| = w/h roughly.
        r=$(grep -o 'right [-0-9.]*\*\{0,1\}x' "$f" | head -n 1 | sed 's/right //; s/\*\{0,1\}x$//; s/^-//')
        u=$(grep -o 'up [-0-9.]*\*\{0,1\}y' "$f" | head -n 1 | sed 's/up //; s/\*\{0,1\}y$//')
        [ -z "$r" ] && r=1.33
        [ -z "$u" ] && u=1
        awk -v r="$r" -v u="$u" -v w="$w" -v h="$h" 'BEGIN { a = r / u; b = w / h; exit (a / b > 1.01 || b / a > 1.01) }' ||
            { echo "lint: $f: right/up $r/$u does not match $size"; echo x >>"${TMPDIR:-/tmp}/lint.$$"; }
    fi
done
if [ -f "${TMPDIR:-/tmp}/lint.$$" ]; then
    bad=1
    rm -f "${TMPDIR:-/tmp}/lint.$$"
fi
[ $bad -eq 0 ] && echo "lint: $(ls "$dir"/*.pov | wc -l | tr -d ' ') scenes ok"
exit $bad
