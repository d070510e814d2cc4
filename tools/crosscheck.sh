#!/bin/sh
# SPDX-License-Identifier: MIT
# crosscheck.sh - render every reference scene with luz and with POV-Ray and compare.
#
# For each line of reference_scenes/manifest this renders the scene with luz and (live,
# when `povray` is on PATH) with POV-Ray 3.7 into build/crosscheck/, compares the two
# 16-bit linear images with build/tools/imgdiff using the manifest's thresholds, prints
# one line per scene and writes build/crosscheck/index.html (POV-Ray image, luz image and
# diff heat-map side by side, failures first). The last line is "N passed, N failed";
# the exit status is non-zero iff a scene failed.
# Without povray (or with --refs) the POV-Ray side comes from the committed references
# reference_scenes/ref/NAME.ppm.gz; `--references` regenerates those with POV-Ray.
#
# Usage: sh tools/crosscheck.sh [-j N] [-t N] [--refs] [--references] [NAME...]
#   -j N          scenes rendered at once (default 2)
#   -t N          luz threads per scene (default 1)
#   --refs        compare against the committed references even if povray is installed
#   --references  regenerate reference_scenes/ref/ with POV-Ray (no luz needed)
#   --scale F     live robustness run with every size multiplied by F (e.g. 1.5)
#   NAME...       only these scenes (manifest names, with or without .pov)
# Run from the top of the source tree. See tools/xcheck_lib.sh for LUZ/IMGDIFF/POVRAY.

TOOLS=$(dirname "$0")
. "$TOOLS/xcheck_lib.sh"

SCENES=reference_scenes
MANIFEST=$SCENES/manifest
REFDIR=$SCENES/ref
OUT=build/crosscheck

usage() {
    sed -n '/^# Usage:/,/^# Run from/p' "$0" | sed 's/^# \{0,1\}//' >&2
    exit 2
}

# manifest_line NAME: the manifest line of one scene (empty if none).
manifest_line() {
    awk -v n="$1" '!/^[[:space:]]*(#|$)/ && $1 == n { print; exit }' "$MANIFEST"
}

# Quote a value for a sourced result file.
shq() {
    printf "'%s'" "$(printf '%s' "$1" | sed "s/'/'\\\\''/g")"
}

# check_cache_pixels: the manifest's `cache:N` exemption. Every pixel over max_abs (at
# most N) must be one that POV-Ray's shadow cache (povray-semantics.md 6.3) changed:
# rendered alone by POV-Ray (so the cache starts empty) it must agree with luz within
# 2/65535. Those pixels are then replaced by their lone renders and the images compared
# again with the scene's thresholds and no exemption: that comparison decides. Live only;
# against committed references the pixels can only be counted (imgdiff --allow N
# decides). Sets status and note.
check_cache_pixels() {
    lim=$maxabs
    [ "$lim" = - ] && lim=257
    xc_diff_pixels "$base.pov.ppm" "$base.luz.ppm" "$w" "$h" "$lim" >"$base.cache.txt"
    nover=$(wc -l <"$base.cache.txt" | tr -d ' ')
    [ "$nover" -eq 0 ] && return 0
    if [ "$mode" != live ]; then
        note="${note:+$note; }$nover pixel(s) over max_abs exempt as shadow-cache pixels (not verified: no live POV-Ray)"
        return 0
    fi
    if [ "$nover" -gt "${allow#cache:}" ]; then
        status=FAIL
        note="${note:+$note; }$nover pixels over max_abs, more than the manifest's cap ${allow#cache:}"
        return 0
    fi
    if ! xc_cache_patch "$scene" "$base.pov.ppm" "$base.luz.ppm" "$base.patched.ppm" "$w" "$h" "$popts" \
        "$base.cache.txt" 1; then
        status=FAIL
        note="${note:+$note; }not explained by the shadow cache: $XC_CACHE_BAD"
        return 0
    fi
    set --
    [ "$maxabs" = - ] || set -- "$@" --max-abs "$maxabs"
    [ "$maxover2" = - ] || set -- "$@" --max-over2 "$maxover2"
    pres=$("$IMGDIFF" "$@" "$base.patched.ppm" "$base.luz.ppm" 2>&1)
    pst=$?
    pm=$(printf '%s\n' "$pres" | awk '/^imgdiff: / { sub(/^imgdiff: [^ ]* vs [^ ]* [0-9]*x[0-9]* /, ""); sub(/ (PASS|FAIL)$/, ""); print; exit }')
    if [ $pst -eq 0 ]; then
        status=PASS
    else
        status=FAIL
    fi
    note="${note:+$note; }$nover pixel(s) over max_abs, each confirmed as a shadow-cache pixel (POV-Ray rendering that pixel alone agrees with luz); with those replaced: $pm"
}

# ---- one scene (run by the parallel driver below) ----
# run_one MODE NAME, MODE is live|refs|references. Writes $OUT/NAME.res and prints one line.
run_one() {
    mode=$1 name=$2
    line=$(manifest_line "$name")
    set -f
    set -- $line
    set +f
    size=$2 popts=$3 maxabs=$4 maxover2=$5 allow=$6
    shift 6 2>/dev/null
    reason="$*"
    w=${size%x*} h=${size#*x}
    if [ "${XC_SCALE:-1}" != 1 ]; then
        # --scale: a robustness run at another size; cache:N caps grow with the area.
        w=$(awk -v v="$w" -v s="$XC_SCALE" 'BEGIN { printf "%d", v * s + 0.5 }')
        h=$(awk -v v="$h" -v s="$XC_SCALE" 'BEGIN { printf "%d", v * s + 0.5 }')
        size=${w}x$h
        case $allow in cache:*)
            allow=cache:$(awk -v v="${allow#cache:}" -v s="$XC_SCALE" 'BEGIN { printf "%d", v * s * s + 0.999 }') ;;
        esac
    fi
    scene=$SCENES/$name.pov
    base=$OUT/$name
    # HDR mode: +FE in the options makes both renderers write OpenEXR (half floats,
    # unclamped), compared with imgdiff --hdr (relative error above 1).
    ext=ppm hdr=
    case ",$popts," in *,+FE,*) ext=exr hdr=--hdr ;; esac
    if missing=$(xc_missing_mesh "$scene"); then
        echo "R_status=SKIP" >"$base.res"
        printf 'SKIP %-24s (needs %s, made from %s by tools/mesh2pov: model absent)\n' "$name" \
            "$XC_MESHES/$missing" "$XC_MODELS"
        return 0
    fi
    if [ $ext = exr ] && [ "$mode" != references ] && ! "$LUZ" --version 2>/dev/null | grep -q 'openexr yes'; then
        echo "R_status=SKIP" >"$base.res"
        printf 'SKIP %-24s (this luz is built without OpenEXR)\n' "$name"
        return 0
    fi
    pov_ms=- luz_ms=- status=FAIL note= metrics= json=
    rm -f "$base.res" "$base.pov.png" "$base.luz.png" "$base.diff.png"

    if [ "$mode" = references ]; then
        if xc_render_pov "$scene" "$base.pov.$ext" "$w" "$h" "$popts" "$base.pov.log" &&
            { [ $ext = exr ] && cp "$base.pov.exr" "$base.ref.exr" ||
                xc_strip_ppm "$base.pov.ppm" "$base.ref.ppm"; } &&
            gzip -9 -n -c "$base.ref.$ext" >"$REFDIR/$name.$ext.gz"; then
            status=PASS
            note="$(wc -c <"$REFDIR/$name.$ext.gz" | tr -d ' ') bytes"
        else
            note="povray failed: $(xc_log_head "$base.pov.log" 3 | tr '\n' ' ')"
        fi
        pov_ms=$XC_MS
        printf '%-4s %-24s ref %s  pov %s  %s\n' "$status" "$name" "$REFDIR/$name.$ext.gz" \
            "$(xc_fmt_ms "$pov_ms")" "$note"
        { echo "R_status=$status"; echo "R_name=$name"; } >"$base.res"
        return 0
    fi

    # The POV-Ray side: live render or the committed reference.
    pov_ok=1
    if [ "$mode" = live ]; then
        if xc_render_pov "$scene" "$base.pov.$ext" "$w" "$h" "$popts" "$base.pov.log"; then
            pov_ok=0
        else
            note="povray failed: $(xc_log_head "$base.pov.log" 4 | tr '\n' ' ')"
        fi
        pov_ms=$XC_MS
    elif [ -f "$REFDIR/$name.$ext.gz" ]; then
        gunzip -c "$REFDIR/$name.$ext.gz" >"$base.pov.$ext" && pov_ok=0
        pov_ms=ref
    else
        note="no reference $REFDIR/$name.$ext.gz (run make references)"
    fi

    # The luz side.
    xc_render_luz "$scene" "$base.luz.$ext" "$w" "$h" "$base.luz.log" "$popts"
    luz_st=$?
    luz_ms=$XC_MS
    if [ $luz_st -ne 0 ]; then
        note="${note:+$note; }luz exit $luz_st: $(xc_log_head "$base.luz.log" 4 | tr '\n' ' ')"
    fi

    if [ $pov_ok -eq 0 ] && [ $luz_st -eq 0 ]; then
        set --
        [ "$maxabs" = - ] || set -- "$@" --max-abs "$maxabs"
        [ "$maxover2" = - ] || set -- "$@" --max-over2 "$maxover2"
        case $allow in
        -) ;;
        cache:*) set -- "$@" --allow "${allow#cache:}" ;;
        *) set -- "$@" --allow "$allow" ;;
        esac
        res=$("$IMGDIFF" --diff "$base.diff.png" --json $hdr "$@" "$base.pov.$ext" "$base.luz.$ext" 2>"$base.diff.log")
        dst=$?
        metrics=$(printf '%s\n' "$res" | awk '/^imgdiff: / { sub(/^imgdiff: [^ ]* vs [^ ]* /, ""); sub(/ (PASS|FAIL)$/, ""); print; exit }')
        json=$(printf '%s\n' "$res" | awk '/^[{]/ { print; exit }')
        case $dst in
        0) status=PASS ;;
        1) status=FAIL ;;
        *) note="${note:+$note; }imgdiff exit $dst: $(xc_log_head "$base.diff.log" 3 | tr '\n' ' ')" ;;
        esac
        case $allow in cache:*) { [ $status = PASS ] || [ "$mode" = live ]; } && [ $dst -le 1 ] && check_cache_pixels ;; esac
    fi
    # Web-viewable images (sRGB-encoded, so dark linear values are visible).
    [ -s "$base.pov.$ext" ] && "$IMGDIFF" --convert "$base.pov.$ext" "$base.pov.png" --srgb >/dev/null 2>&1
    [ -s "$base.luz.$ext" ] && "$IMGDIFF" --convert "$base.luz.$ext" "$base.luz.png" --srgb >/dev/null 2>&1

    thr="max_abs=$maxabs max_over2=$maxover2 allow=$allow"
    {
        echo "R_name=$(shq "$name")"
        echo "R_status=$status"
        echo "R_size=$(shq "$size")"
        echo "R_metrics=$(shq "$metrics")"
        echo "R_json=$(shq "$json")"
        echo "R_pov_ms=$(shq "$pov_ms")"
        echo "R_luz_ms=$(shq "$luz_ms")"
        echo "R_note=$(shq "$note")"
        echo "R_thr=$(shq "$thr")"
        echo "R_reason=$(shq "$reason")"
        echo "R_popts=$(shq "$popts")"
    } >"$base.res"
    printf '%-4s %-24s %s  luz %s  pov %s%s\n' "$status" "$name" "${metrics:-(no comparison)}" \
        "$(xc_fmt_ms "$luz_ms")" "$(xc_fmt_ms "$pov_ms")" "${note:+  [$note]}"
}

if [ "$1" = --one ]; then
    run_one "$2" "$3"
    exit 0
fi

# ---- the driver ----
jobs=2 mode= force_refs=0 names=
while [ $# -gt 0 ]; do
    case $1 in
    -j) jobs=$2; shift ;;
    -j*) jobs=${1#-j} ;;
    -t) LUZ_THREADS=$2; shift ;;
    -t*) LUZ_THREADS=${1#-t} ;;
    --refs) force_refs=1 ;;
    --scale) XC_SCALE=$2; shift ;;
    --references) mode=references ;;
    -h|--help) usage ;;
    -*) echo "crosscheck: unknown option '$1'" >&2; usage ;;
    *) names="$names ${1%.pov}" ;;
    esac
    shift
done
export LUZ IMGDIFF POVRAY LUZ_THREADS XC_SCALE
if [ "${XC_SCALE:-1}" != 1 ] && { [ $force_refs -eq 1 ] || [ "$mode" = references ]; }; then
    echo "crosscheck: --scale renders at other sizes, so it needs a live POV-Ray (not --refs/--references)" >&2
    exit 2
fi
case $jobs in ''|*[!0-9]*|0) echo "crosscheck: bad -j value" >&2; exit 2 ;; esac

if [ ! -f "$MANIFEST" ]; then
    echo "crosscheck: $MANIFEST not found (run from the top of the source tree)" >&2
    exit 2
fi
all=$(awk '!/^[[:space:]]*(#|$)/ { print $1 }' "$MANIFEST")
if [ -z "$names" ]; then
    names=$all
else
    for n in $names; do
        case "
$all
" in
        *"
$n
"*) ;;
        *) echo "crosscheck: no scene '$n' in $MANIFEST" >&2; exit 2 ;;
        esac
    done
fi
# Sanity-check the manifest (one awk pass) and the scene files.
bad=$(awk '!/^[[:space:]]*(#|$)/ && (NF < 6 || $2 !~ /^[0-9]+x[0-9]+$/) { print $1 }' "$MANIFEST")
if [ -n "$bad" ]; then
    echo "crosscheck: bad manifest line for:" $bad "(want: name WxH povray-options max_abs max_over2 allow reason...)" >&2
    exit 2
fi
for n in $names; do
    if [ ! -f "$SCENES/$n.pov" ]; then
        echo "crosscheck: $SCENES/$n.pov not found" >&2
        exit 2
    fi
done

mkdir -p "$OUT"
xc_make_meshes
t_start=$(xc_now_ms)

if [ "$mode" = references ]; then
    if ! xc_have_povray; then
        echo "crosscheck: --references needs POV-Ray ('$POVRAY' not on PATH)" >&2
        exit 2
    fi
    mkdir -p "$REFDIR"
    ver=$(xc_povray_version)
    echo "crosscheck: regenerating references in $REFDIR with POV-Ray $ver ($jobs at once)"
else
    if [ $force_refs -eq 0 ] && xc_have_povray; then
        mode=live
        ver=$(xc_povray_version)
        echo "crosscheck: live against POV-Ray $ver ($jobs scenes at once, luz -t $LUZ_THREADS)"
    else
        mode=refs
        ver=$(cat "$REFDIR/VERSION" 2>/dev/null | head -n 1)
        if [ $force_refs -eq 1 ]; then
            why="--refs given"
        else
            why="povray is not installed"
        fi
        echo "crosscheck: $why: comparing luz against the COMMITTED REFERENCES in $REFDIR (${ver:-unknown POV-Ray version}), not a live POV-Ray"
    fi
    if [ "$mode" = refs ] && [ "${XC_SCALE:-1}" != 1 ]; then
        echo "crosscheck: --scale needs a live POV-Ray" >&2
        exit 2
    fi
    if [ ! -x "$IMGDIFF" ]; then
        echo "crosscheck: warning: $IMGDIFF not found (make tools); every scene will fail" >&2
    fi
fi

# Render in parallel: each scene is one `--one` child; each prints its own line.
for n in $names; do echo "$n"; done |
    xargs -P "$jobs" -I{} sh "$0" --one "$mode" {}

t_end=$(xc_now_ms)
total=$(xc_fmt_ms $((t_end - t_start)))

passed=0 failed=0 skipped=0 failnames=
for n in $names; do
    R_status=FAIL
    [ -f "$OUT/$n.res" ] && . "./$OUT/$n.res"
    if [ "$R_status" = PASS ]; then
        passed=$((passed + 1))
    elif [ "$R_status" = SKIP ]; then
        skipped=$((skipped + 1))
    else
        failed=$((failed + 1))
        failnames="$failnames $n"
    fi
done

if [ "$mode" = references ]; then
    if [ $failed -eq 0 ]; then
        {
            echo "POV-Ray $ver"
            echo "command: povray +ISCENE.pov +ONAME.ppm +W<w> +H<h> -A -D -GA +FP16 File_Gamma=1.0 +WT1 (comment lines stripped, gzip -9 -n)"
            echo "HDR scenes (+FE in the manifest): the same command with +FE, written as NAME.exr.gz"
        } >"$REFDIR/VERSION"
    fi
    echo "references: $(du -ck "$REFDIR"/*.gz 2>/dev/null | tail -n 1 | cut -f1) KiB in $REFDIR, total time $total"
    if [ $skipped -gt 0 ]; then
    echo "$passed passed, $failed failed, $skipped skipped"
else
    echo "$passed passed, $failed failed"
fi
    [ $failed -eq 0 ]
    exit $?
fi

# ---- the HTML report ----
_xc_dir=$OUT
html=$OUT/index.html
{
    echo '<!DOCTYPE html><html><head><meta charset="utf-8"><title>luz cross-check</title>'
    xc_html_style
    echo '</head><body><h1>luz vs POV-Ray cross-check</h1>'
    if [ "$mode" = live ]; then
        src="live POV-Ray $ver"
    else
        src="<b>committed references</b> in $REFDIR (${ver:-unknown version}), POV-Ray not run"
    fi
    rev=$(git rev-parse --short HEAD 2>/dev/null)
    printf '<p class="summary"><span class="badge %s">%d passed, %d failed</span> &nbsp; against %s; luz %s; %s; total %s.</p>\n' \
        "$([ $failed -eq 0 ] && echo PASS || echo FAIL)" $passed $failed "$src" "${rev:-?}" "$(date -u '+%Y-%m-%d %H:%M UTC')" "$total"
    echo '<p>Each row: POV-Ray (reference), luz, and the difference heat-map (black = identical; brighter = larger |difference|). Images are shown sRGB-encoded. Default thresholds: no channel off by more than 257/65535 (1/255) and at most 0.1% of pixels off by more than 2/65535.</p>'
    echo '<table class="idx"><tr><th>scene</th><th>result</th><th>metrics</th></tr>'
    for pass in FAIL PASS; do
        for n in $names; do
            R_status=FAIL R_metrics=
            [ -f "$OUT/$n.res" ] && . "./$OUT/$n.res"
            [ "$R_status" = $pass ] || continue
            printf '<tr><td><a href="#%s">%s</a></td><td><span class="badge %s">%s</span></td><td><code>%s</code></td></tr>\n' \
                "$n" "$n" "$R_status" "$R_status" "$(printf '%s' "$R_metrics" | xc_html_escape)"
        done
    done
    echo '</table><hr>'
    for pass in FAIL PASS; do
        for n in $names; do
            R_status=FAIL R_metrics= R_size=320x240 R_pov_ms=- R_luz_ms=- R_note= R_thr= R_reason= R_popts=-
            [ -f "$OUT/$n.res" ] && . "./$OUT/$n.res"
            [ "$R_status" = $pass ] || continue
            w=${R_size%x*} h=${R_size#*x}
            # Small scenes are shown at double size so single pixels are visible.
            dw=$w dh=$h
            [ "$w" -le 200 ] && dw=$((w * 2)) && dh=$((h * 2))
            printf '<div class="scene %s" id="%s"><h2><span class="badge %s">%s</span> %s <small>%s</small></h2>\n' \
                "$R_status" "$n" "$R_status" "$R_status" "$n" "$R_size"
            echo '<div class="imgs">'
            xc_img_cell "$n.pov.png" "POV-Ray ($(xc_fmt_ms "$R_pov_ms"))" $dw $dh
            xc_img_cell "$n.luz.png" "luz ($(xc_fmt_ms "$R_luz_ms"))" $dw $dh
            xc_img_cell "$n.diff.png" "difference" $dw $dh
            echo '</div>'
            printf '<p><code>%s</code><br>thresholds: %s%s; POV-Ray options: %s; scene: <a href="../../%s/%s.pov">%s.pov</a></p>\n' \
                "$(printf '%s' "${R_metrics:-no comparison}" | xc_html_escape)" "$R_thr" \
                "$([ -n "$R_reason" ] && printf ' (%s)' "$(printf '%s' "$R_reason" | xc_html_escape)")" \
                "$R_popts" "$SCENES" "$n" "$n"
            [ -n "$R_note" ] && printf '<pre>%s</pre>\n' "$(printf '%s' "$R_note" | xc_html_escape)"
            echo '</div>'
        done
    done
    echo '</body></html>'
} >"$html"

# A plain-text table of the per-scene figures (for notes and CI logs).
{
    printf '%-24s %-4s %-8s %-7s %-8s %-10s %-10s %s\n' scene result size max over2 luz pov note
    for n in $names; do
        R_status=FAIL R_metrics= R_size=- R_pov_ms=- R_luz_ms=- R_note=
        [ -f "$OUT/$n.res" ] && . "./$OUT/$n.res"
        mx=$(printf '%s\n' "$R_metrics" | sed -n 's/.* max=\([0-9]*\) .*/\1/p')
        o2=$(printf '%s\n' "$R_metrics" | sed -n 's/.* over2=\([0-9.]*%\).*/\1/p')
        printf '%-24s %-4s %-8s %-7s %-8s %-10s %-10s %s\n' "$n" "$R_status" "$R_size" "${mx:--}" "${o2:--}" \
            "$(xc_fmt_ms "$R_luz_ms")" "$(xc_fmt_ms "$R_pov_ms")" "$R_note"
    done
} >"$OUT/summary.txt"

echo "report: $html (total time $total; table in $OUT/summary.txt)"
[ -n "$failnames" ] && echo "failed:$failnames"
[ "$mode" = refs ] && echo "(compared against committed references, not a live POV-Ray)"
if [ $skipped -gt 0 ]; then
    echo "$passed passed, $failed failed, $skipped skipped"
else
    echo "$passed passed, $failed failed"
fi
[ $failed -eq 0 ]
