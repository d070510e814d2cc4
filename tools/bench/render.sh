#!/bin/sh
# SPDX-License-Identifier: MIT
#
# render.sh - the rendering half of `make bench` (issue 4): the same mesh
# scenes rendered by luz and by POV-Ray 3.7, whole-process wall time on 2
# threads for both, and the two images compared with imgdiff.
#
# Each model of the models directory (skipped with a message when missing)
# is written as a mesh2 include plus a framed scene by build/tools/mesh2pov
# (640x480, one point light, a floor, AA off), so both renderers parse the
# same mesh2 text.  POV-Ray's own parse and trace times come from its
# statistics.  Both write 16-bit linear PPM, compared as the cross-check does
# (imgdiff's default thresholds).  Where pixels exceed them, each is rendered
# alone by POV-Ray (its shadow cache of povray-semantics.md 6.3 then starts
# empty; with 2 threads the cache depends on the threads' timing): every such
# pixel must then agree with luz, and with those pixels replaced the images
# must pass.  That takes a POV-Ray parse per pixel (minutes for the dragon);
# BENCH_VERIFY=0 skips it.  Usage: tools/bench/render.sh [MODELS_DIR]
#
# The machine may be shared: these are single runs, noisy; the ratio of the
# two times taken back to back is the figure to look at.

MODELS=${1:-../shared/models}
ROOT=$(pwd)
OUT=$ROOT/build/bench
mkdir -p "$OUT"
case $MODELS in /*) ;; *) MODELS=$ROOT/$MODELS ;; esac
POVRAY=${POVRAY:-povray}
IMGDIFF=$ROOT/build/tools/imgdiff
. "$ROOT/tools/xcheck_lib.sh"

now() { date +%s.%N; }
elapsed() { echo "$1 $2" | awk '{ printf "%.2f", $2 - $1 }'; }

printf '%-26s %9s %9s %9s %9s %7s  %s\n' "scene (640x480, 2 threads)" "luz s" "POV s" "POV parse" "POV trace" "POV/luz" "image difference"
for spec in "bun_zipper Bunny" "dragon_vrip_res2 Dragon" "san-miguel-architecture SanMiguel --z-up"; do
    set -- $spec
    file=$1 name=$2 extra=$3
    if [ ! -f "$MODELS/$file.ply" ]; then
        echo "$file: $MODELS/$file.ply not found, skipped"
        continue
    fi
    (cd "$OUT" && "$ROOT/build/tools/mesh2pov" -n "$name" $extra -o "$file.inc" --scene "$file.pov" "$MODELS/$file.ply") || continue
    t0=$(now)
    (cd "$OUT" && "$ROOT/build/luz" "$file.pov" -o "$file.luz.ppm" --bits 16 --linear -W 640 -H 480 -A -t 2 \
        >/dev/null 2>"$file.luz.log")
    t1=$(now)
    lt=$(elapsed "$t0" "$t1")
    if command -v "$POVRAY" >/dev/null 2>&1; then
        t0=$(now)
        (cd "$OUT" && "$POVRAY" "+I$file.pov" "+O$file.pov.ppm" +FP16 File_Gamma=1.0 +W640 +H480 -A -D +WT2 \
            >/dev/null 2>"$file.povray.log")
        t1=$(now)
        pt=$(elapsed "$t0" "$t1")
        parse=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$OUT/$file.povray.log" | head -1)
        trace=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$OUT/$file.povray.log" | head -1)
        ratio=$(echo "$pt $lt" | awk '{ if ($2 > 0) printf "%.1f", $1 / $2; else print "-" }')
        diff=$("$IMGDIFF" "$OUT/$file.pov.ppm" "$OUT/$file.luz.ppm" 2>&1 | sed 's/^.* [0-9]*x[0-9]* //')
        case $diff in *FAIL)
            xc_diff_pixels "$OUT/$file.pov.ppm" "$OUT/$file.luz.ppm" 640 480 257 >"$OUT/$file.over.txt"
            nover=$(wc -l <"$OUT/$file.over.txt" | tr -d ' ')
            if [ "${BENCH_VERIFY:-1}" = 0 ]; then
                diff="$diff ($nover pixels over 1/255 not verified: BENCH_VERIFY=0)"
            elif xc_cache_patch "$OUT/$file.pov" "$OUT/$file.pov.ppm" "$OUT/$file.luz.ppm" "$OUT/$file.patched.ppm" \
                640 480 - "$OUT/$file.over.txt" 2; then
                diff="$diff; $nover pixels over 1/255, each confirmed as a shadow-cache pixel (POV-Ray alone agrees with luz); with them replaced: $("$IMGDIFF" "$OUT/$file.patched.ppm" "$OUT/$file.luz.ppm" 2>&1 | sed 's/^.* [0-9]*x[0-9]* //')"
            else
                diff="$diff; not explained by the shadow cache: $XC_CACHE_BAD"
            fi
            ;;
        esac
    else
        pt=- parse=- trace=- ratio=- diff="(no povray)"
    fi
    printf '%-26s %9s %9s %9s %9s %7s  %s\n' "$file" "$lt" "$pt" "${parse:--}" "${trace:--}" "$ratio" "$diff"
done

# mesh2 parsing alone: the San Miguel include (1M triangles) declared but not used, so
# no tree is built; the whole luz process (reading, parsing, a 1x1 render) bounds it.
inc=$OUT/san-miguel-architecture.inc
if [ -f "$inc" ]; then
    printf '#include "san-miguel-architecture.inc"\ncamera { location <0, 0, -5> look_at <0, 0, 0> }\n' \
        >"$OUT/parse_only.pov"
    best=
    for run in 1 2 3; do
        t0=$(now)
        (cd "$OUT" && "$ROOT/build/luz" parse_only.pov -o parse_only.png -W 1 -H 1 -q -t 2 >/dev/null 2>&1)
        t1=$(now)
        t=$(elapsed "$t0" "$t1")
        if [ -z "$best" ]; then
            best=$t
        else
            best=$(echo "$best $t" | awk '{ print ($2 < $1) ? $2 : $1 }')
        fi
    done
    printf 'mesh2 parse, San Miguel (%s MB of mesh2 text): luz %s s (best of 3, whole process: read, parse, a 1x1 render without the mesh)\n' \
        "$(($(wc -c <"$inc") / 1000000))" "$best"
fi

