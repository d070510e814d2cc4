#!/bin/sh
# SPDX-License-Identifier: MIT
# gallery.sh - render the illumination chapter's scenes (reference_scenes/chapter/*.pov)
# into build/gallery/ and write build/gallery/index.html, one figure per scene with its
# caption: the scene's first comment line, without the leading "// Chapter: ".
#
# With --xcheck, instead: render the scenes of reference_scenes/chapter/xcheck.list with
# luz and with POV-Ray (the cross-check's options) at 160x120 and compare them with
# build/tools/imgdiff's default thresholds; one line a scene, exit 1 if one differs.
#
# Usage: sh tools/gallery.sh [-W width] [-H height] [-t threads] [--xcheck]
# Run from the top of the source tree after building build/luz (LUZ overrides it).

LUZ=${LUZ:-build/luz}
W=320
H=240
T=0
XCHECK=0
while [ $# -gt 0 ]; do
    case $1 in
    -W) W=$2; shift 2 ;;
    -H) H=$2; shift 2 ;;
    -t) T=$2; shift 2 ;;
    --xcheck) XCHECK=1; shift ;;
    *) sed -n '/^# Usage:/,/^# Run from/p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
    esac
done
SRC=reference_scenes/chapter
OUT=build/gallery
mkdir -p "$OUT" || exit 1

if [ $XCHECK = 1 ]; then
    IMGDIFF=${IMGDIFF:-build/tools/imgdiff}
    POVRAY=${POVRAY:-povray}
    command -v "$POVRAY" >/dev/null 2>&1 || { echo "gallery: no $POVRAY on PATH" >&2; exit 2; }
    bad=0 npass=0 nfail=0
    for name in $(grep -v '^#' "$SRC/xcheck.list"); do
        sc=$SRC/$name.pov
        "$POVRAY" +I"$sc" +O"$OUT/$name.pov.ppm" +W160 +H120 -A -D -GA +FP16 File_Gamma=1.0 \
            +WT1 </dev/null >"$OUT/$name.pov.log" 2>&1
        "$LUZ" "$sc" -o "$OUT/$name.luz.ppm" -W 160 -H 120 --bits 16 --linear -q -t 1 \
            </dev/null 2>"$OUT/$name.luz.log"
        if res=$("$IMGDIFF" "$OUT/$name.pov.ppm" "$OUT/$name.luz.ppm" 2>&1); then
            echo "PASS $name: $(echo "$res" | tail -1 | sed 's/^.*160x120 //')"
            npass=$((npass + 1))
        else
            echo "FAIL $name: $(echo "$res" | tail -1)"
            nfail=$((nfail + 1))
            bad=1
        fi
    done
    echo "$npass passed, $nfail failed"
    exit $bad
fi

# Escape text for HTML.
html() { sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g'; }

fail=0
{
    echo '<!DOCTYPE html>'
    echo '<html><head><meta charset="utf-8"><title>luz: the illumination chapter</title>'
    echo '<style>body{font-family:sans-serif;max-width:72em;margin:auto;background:#fafafa}'
    echo 'figure{display:inline-block;vertical-align:top;width:'"$W"'px;margin:0.8em}'
    echo 'figcaption{font-size:0.85em}code{font-size:0.95em}</style></head><body>'
    echo '<h1>luz: the illumination chapter</h1>'
    echo "<p>Scenes from <code>$SRC</code>, rendered by luz at ${W}x${H}. Luz-only features are"
    echo 'written inside <code>#ifdef (luz) ... #end</code>, so every scene also renders in POV-Ray.</p>'
} > "$OUT/index.html.tmp"
for scene in "$SRC"/*.pov; do
    name=$(basename "$scene" .pov)
    caption=$(sed -n '1s|^// *\(Chapter: *\)\{0,1\}||p' "$scene")
    if "$LUZ" -q -t "$T" -W "$W" -H "$H" "$scene" -o "$OUT/$name.png" 2> "$OUT/$name.log"; then
        echo "rendered $name"
        img="<img src=\"$name.png\" width=\"$W\" height=\"$H\" alt=\"$name\">"
    else
        echo "FAILED $name (see $OUT/$name.log)" >&2
        fail=1
        img="<p><b>render failed</b></p>"
    fi
    {
        echo "<figure>$img<figcaption><b>$name</b>: $(printf '%s\n' "$caption" | html)</figcaption></figure>"
    } >> "$OUT/index.html.tmp"
done
echo '</body></html>' >> "$OUT/index.html.tmp"
mv "$OUT/index.html.tmp" "$OUT/index.html"
echo "gallery: $OUT/index.html"
exit $fail
