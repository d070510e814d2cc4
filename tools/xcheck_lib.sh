# SPDX-License-Identifier: MIT
# xcheck_lib.sh - shell functions shared by tools/crosscheck.sh and tools/povcheck.
#
# Sourced, not run. Renders one scene with POV-Ray and with luz using the command lines
# of povray-semantics.md ("Command lines": -A -D -GA +FP16 File_Gamma=1.0 +WT1; one
# thread keeps POV-Ray's shadow cache of section 6.3 reproducible), times both renders,
# compares them with build/tools/imgdiff and writes the HTML fragments of the reports.
# POSIX sh; the only non-POSIX bits used are `date +%N` (falls back to whole seconds).
#
# Overridable from the environment:
#   LUZ      the luz binary            (default build/luz)
#   IMGDIFF  the image comparison tool (default build/tools/imgdiff)
#   POVRAY   the POV-Ray binary        (default povray)
#   LUZ_THREADS  luz's -t value        (default 1: scenes already run in parallel)

: "${LUZ:=build/luz}"
: "${IMGDIFF:=build/tools/imgdiff}"
: "${POVRAY:=povray}"
: "${LUZ_THREADS:=1}"

# Milliseconds since the epoch (whole seconds * 1000 where %N is not supported).
xc_now_ms() {
    t=$(date +%s%N 2>/dev/null)
    case $t in
    *N*|'') echo $(( $(date +%s) * 1000 )) ;;
    *) echo $(( t / 1000000 )) ;;
    esac
}

# "1234" ms -> "1.23s"
xc_fmt_ms() {
    case $1 in
    ''|-) echo "-" ;;
    *[!0-9]*) echo "$1" ;;
    *) awk -v m="$1" 'BEGIN { printf "%.2fs", m / 1000 }' ;;
    esac
}

# True if POV-Ray can be run.
xc_have_povray() {
    command -v "$POVRAY" >/dev/null 2>&1
}

# The POV-Ray version string, e.g. "3.7.0.10.unofficial".
xc_povray_version() {
    "$POVRAY" --version 2>&1 | awk '/^POV-Ray [0-9]/ { print $2; exit }'
}

# xc_render_pov SCENE OUT W H OPTS LOG: POV-Ray's reference command line.
# OPTS is "-" or a comma-separated list of extra POV-Ray options (no spaces).
# Sets XC_MS to the wall-clock time in ms; returns POV-Ray's exit status.
xc_render_pov() {
    _sc=$1 _out=$2 _w=$3 _h=$4 _opts=$5 _log=$6
    _extra=
    if [ "$_opts" != "-" ] && [ -n "$_opts" ]; then
        _extra=$(echo "$_opts" | tr ',' ' ')
    fi
    _dir=$(dirname "$_sc")
    rm -f "$_out"
    _t0=$(xc_now_ms)
    # POV-Ray sometimes fails to start on a loaded machine ("Timed out waiting for worker
    # thread startup"): try up to three times, but never again after a scene error.
    for _try in 1 2 3; do
        # shellcheck disable=SC2086
        "$POVRAY" +I"$_sc" +O"$_out" +W"$_w" +H"$_h" -A -D -GA +FP16 File_Gamma=1.0 +WT1 \
            +L"$_dir" +L"$XC_MESHES" $_extra </dev/null >"$_log" 2>&1
        _st=$?
        [ $_st -eq 0 ] && break
        grep -q 'Timed out waiting for worker thread' "$_log" || break
    done
    _t1=$(xc_now_ms)
    XC_MS=$((_t1 - _t0))
    if [ $_st -eq 0 ] && [ ! -s "$_out" ]; then
        echo "povray wrote no image" >>"$_log"
        _st=1
    fi
    if [ $_st -ne 0 ]; then
        # -GA also silences the parser's message; run again with the streams on to get it.
        # shellcheck disable=SC2086
        "$POVRAY" +I"$_sc" +O"$_out.err.ppm" +W"$_w" +H"$_h" -A -D +GA +FP16 File_Gamma=1.0 +WT1 \
            +L"$_dir" +L"$XC_MESHES" $_extra </dev/null >>"$_log" 2>&1
        rm -f "$_out.err.ppm"
    fi
    return $_st
}

# xc_render_luz SCENE OUT W H LOG [OPTS]: luz's equivalent command line (16-bit linear PPM).
# Sets XC_MS; returns luz's exit status (127 if the binary is missing).
# Meshes too big to commit, written from ../shared/models by tools/mesh2pov when the
# cross-check starts (xc_make_meshes); a scene that needs one says so in a comment line
# "// needs build/meshes/NAME.inc" and is skipped where the model is absent.
XC_MESHES=${XC_MESHES:-build/meshes}
XC_MODELS=${XC_MODELS:-../shared/models}
xc_make_meshes() {
    mkdir -p "$XC_MESHES"
    [ -x build/tools/mesh2pov ] || return 0
    if [ -f "$XC_MODELS/bun_zipper.ply" ] && [ ! -s "$XC_MESHES/bunny.inc" ]; then
        build/tools/mesh2pov -n Bunny -o "$XC_MESHES/bunny.inc" "$XC_MODELS/bun_zipper.ply" \
            >/dev/null 2>&1 || rm -f "$XC_MESHES/bunny.inc"
    fi
}
# xc_missing_mesh SCENE: prints the first generated include SCENE needs that is missing.
xc_missing_mesh() {
    for _m in $(sed -n 's|^// needs build/meshes/\([A-Za-z0-9_.-]*\).*|\1|p' "$1"); do
        [ -s "$XC_MESHES/$_m" ] || { echo "$_m"; return 0; }
    done
    return 1
}

xc_render_luz() {
    _sc=$1 _out=$2 _w=$3 _h=$4 _log=$5 _opts=${6:--}
    # The manifest's anti-aliasing options (+A[T], -A, +R N, +J/-J) mean the same to luz,
    # so they go to both renderers; the others are POV-Ray's alone.
    _extra=
    if [ "$_opts" != "-" ]; then
        for _o in $(echo "$_opts" | tr ',' ' '); do
            case $_o in +A* | -A | +R* | +J | -J) _extra="$_extra $_o" ;; esac
        done
    fi
    rm -f "$_out"
    if [ ! -x "$LUZ" ]; then
        echo "luz binary '$LUZ' not found (run make)" >"$_log"
        XC_MS=-
        return 127
    fi
    _t0=$(xc_now_ms)
    # shellcheck disable=SC2086
    "$LUZ" "$_sc" -o "$_out" -W "$_w" -H "$_h" --bits 16 --linear -q -t "$LUZ_THREADS" $_extra \
        -I "$XC_MESHES" \
        </dev/null >"$_log" 2>&1
    _st=$?
    _t1=$(xc_now_ms)
    XC_MS=$((_t1 - _t0))
    if [ $_st -eq 0 ] && [ ! -s "$_out" ]; then
        echo "luz wrote no image" >>"$_log"
        _st=1
    fi
    return $_st
}

# xc_strip_ppm IN OUT: copy a binary PPM without its '#' comment lines (POV-Ray puts the
# software name and the render date there), so committed references are reproducible.
xc_strip_ppm() {
    _hl=$(awk '/^#/ { next } { n += NF } n >= 4 { print NR; exit }' "$1" 2>/dev/null)
    [ -n "$_hl" ] || return 1
    { head -n "$_hl" "$1" | grep -v '^#'; tail -n +"$((_hl + 1))" "$1"; } >"$2"
}

# Escape text for HTML.
xc_html_escape() {
    sed -e 's/&/\&amp;/g' -e 's/</\&lt;/g' -e 's/>/\&gt;/g' -e 's/"/\&quot;/g'
}

# The telling lines of a log, for the report: error/warning lines (POV-Ray's banner is
# long), else the first lines.
xc_log_head() {
    [ -f "$1" ] || return 0
    if grep -q ' line [0-9]*:\|[Ee]rror[: ]\|Fatal error' "$1"; then
        grep -A2 ' line [0-9]*:\|[Ee]rror[: ]\|Fatal error' "$1" | grep -v '^[[:space:]]*$\|^--$' | head -n "${2:-6}"
    else
        grep -v '^[[:space:]]*$' "$1" | grep -iv 'rendered [0-9]* of' | head -n "${2:-6}"
    fi
}

# Shared CSS of the HTML reports.
xc_html_style() {
    cat <<'EOF'
<style>
body { font-family: sans-serif; margin: 1em; background: #fafafa; color: #222; }
h1 { font-size: 1.4em; }
.summary { font-size: 1.1em; margin-bottom: 1em; }
.scene { border: 2px solid #ccc; border-radius: 6px; margin: 0 0 1em 0; padding: 0.5em 0.8em; background: #fff; }
.scene.FAIL { border-color: #d33; background: #fff4f4; }
.scene.PASS { border-color: #6b6; }
.badge { display: inline-block; padding: 0.1em 0.5em; border-radius: 4px; color: #fff; font-weight: bold; }
.badge.PASS { background: #393; } .badge.FAIL { background: #c22; }
.imgs { display: flex; flex-wrap: wrap; gap: 8px; }
figure { margin: 0; } figcaption { font-size: 0.85em; color: #555; text-align: center; }
img { image-rendering: pixelated; border: 1px solid #999; background: #000; }
code, pre { font-size: 0.85em; } pre { white-space: pre-wrap; background: #f0f0f0; padding: 0.3em; }
table.idx td { padding: 0 0.6em; } a { color: #036; }
</style>
EOF
}

# xc_img_cell FILE CAPTION W H: one image (or a placeholder when the file is missing).
xc_img_cell() {
    if [ -f "$_xc_dir/$1" ]; then
        printf '<figure><a href="%s"><img src="%s" width="%s" height="%s" alt="%s"></a><figcaption>%s</figcaption></figure>\n' \
            "$1" "$1" "$3" "$4" "$2" "$2"
    else
        printf '<figure><div style="width:%spx;height:%spx;border:1px dashed #c22;display:flex;align-items:center;justify-content:center">no image</div><figcaption>%s</figcaption></figure>\n' \
            "$3" "$4" "$2"
    fi
}

# ---- pixel-level checks (for the shadow-cache exemption, see crosscheck.sh) ----

# xc_pixel FILE W H X Y: the 16-bit RGB of one pixel of a binary 16-bit PPM ("r g b").
# The pixel data is the last W*H*6 bytes, whatever the header's comment lines.
xc_pixel() {
    _sz=$(wc -c <"$1" | tr -d ' ')
    _off=$((_sz - $2 * $3 * 6 + ($5 * $2 + $4) * 6))
    od -An -v -tu1 -j "$_off" -N 6 "$1" | awk '{ print $1 * 256 + $2, $3 * 256 + $4, $5 * 256 + $6 }'
}

# xc_diff_pixels A B W H THR: "x y d" for every pixel whose largest channel difference d
# exceeds THR (16-bit PPMs of the same size).
xc_diff_pixels() {
    _n=$(($3 * $4 * 6))
    tail -c "$_n" "$1" | od -An -v -tu1 >"$1.od"
    tail -c "$_n" "$2" | od -An -v -tu1 >"$2.od"
    paste -d' ' "$1.od" "$2.od" | awk -v w="$3" -v thr="$5" '
    BEGIN { pos = 0; m = 0 }
    {
        h = NF / 2
        for (k = 1; k <= h; k++) {
            i = pos + k - 1
            c = int(i / 2) % 3; hi = (i % 2 == 0)
            if (hi) { va = $k * 256; vb = $(k + h) * 256 }
            else {
                va += $k; vb += $(k + h); d = va - vb; if (d < 0) d = -d
                if (d > m) m = d
                if (c == 2) { if (m > thr) { p = int(i / 6); print p % w, int(p / w), m }; m = 0 }
            }
        }
        pos += h
    }'
    rm -f "$1.od" "$2.od"
}

# xc_render_pov_pixel SCENE OUT W H X Y OPTS LOG: render only pixel (X,Y) (0-based) with
# POV-Ray, so its shadow cache (povray-semantics.md 6.3) starts empty for that pixel.
# POV-Ray reads a start/end value of 0..1 as a fraction, so column or row 1 is asked for
# as the range 0.0 (the first) to 2: the wanted pixel is still the first one traced.
xc_render_pov_pixel() {
    _sc=$(($5 + 1)) _ec=$(($5 + 1)) _sr=$(($6 + 1)) _er=$(($6 + 1))
    [ $_sc -eq 1 ] && _sc=0.0 _ec=2
    [ $_sr -eq 1 ] && _sr=0.0 _er=2
    xc_render_pov "$1" "$2" "$3" "$4" "$(
        [ "$7" = - ] || printf '%s,' "$7"
    )+SC$_sc,+EC$_ec,+SR$_sr,+ER$_er" "$8"
}

# xc_copy_pixel SRC DST W H X Y: copies pixel (X,Y) of 16-bit PPM SRC into DST in place
# (both W x H; their headers may differ).
xc_copy_pixel() {
    _ss=$(wc -c <"$1" | tr -d ' ') _ds=$(wc -c <"$2" | tr -d ' ')
    _so=$((_ss - $3 * $4 * 6 + ($6 * $3 + $5) * 6))
    _do=$((_ds - $3 * $4 * 6 + ($6 * $3 + $5) * 6))
    dd if="$1" bs=1 skip="$_so" count=6 2>/dev/null | dd of="$2" bs=1 seek="$_do" conv=notrunc 2>/dev/null
}

# xc_cache_patch SCENE POV LUZ PATCHED W H OPTS LIST JOBS: the shadow-cache check.
# POV-Ray's shadow cache (povray-semantics.md 6.3) makes a pixel depend on the pixels
# rendered before it; rendered alone, the cache starts empty.  Every pixel of LIST
# ("x y d" lines) is rendered alone by POV-Ray (JOBS at a time); each must agree with
# luz within 2/65535, and PATCHED becomes POV with those pixels replaced by their lone
# renders, for a plain comparison against luz afterwards.  Sets XC_CACHE_BAD to the
# pixels that do not agree ("" if none) and returns 1 if there are any.
xc_cache_patch() {
    _sc=$1 _pov=$2 _luz=$3 _pat=$4 _w=$5 _h=$6 _op=$7 _list=$8 _jobs=${9:-1}
    cp "$_pov" "$_pat"
    _tmp=$_pat.d
    rm -rf "$_tmp" && mkdir -p "$_tmp"
    _i=0
    while read -r _x _y _d; do
        (
            xc_render_pov_pixel "$_sc" "$_tmp/$_i.ppm" "$_w" "$_h" "$_x" "$_y" "$_op" "$_tmp/$_i.log" ||
                { echo "$_x,$_y(povray failed)" >"$_tmp/$_i.bad"; exit 0; }
            _a=$(xc_pixel "$_tmp/$_i.ppm" "$_w" "$_h" "$_x" "$_y")
            _b=$(xc_pixel "$_luz" "$_w" "$_h" "$_x" "$_y")
            if ! echo "$_a $_b" | awk '{ for (c = 1; c <= 3; c++) { d = $c - $(c + 3); if (d < 0) d = -d; if (d > 2) exit 1 } }'; then
                echo "$_x,$_y(pov alone $_a, luz $_b)" >"$_tmp/$_i.bad"
            fi
        ) &
        _i=$((_i + 1))
        [ $((_i % _jobs)) -eq 0 ] && wait
    done <"$_list"
    wait
    _i=0
    while read -r _x _y _d; do
        [ -s "$_tmp/$_i.ppm" ] && [ ! -f "$_tmp/$_i.bad" ] && xc_copy_pixel "$_tmp/$_i.ppm" "$_pat" "$_w" "$_h" "$_x" "$_y"
        _i=$((_i + 1))
    done <"$_list"
    XC_CACHE_BAD=$(cat "$_tmp"/*.bad 2>/dev/null | tr '\n' ' ' | sed 's/ $//')
    rm -rf "$_tmp"
    [ -z "$XC_CACHE_BAD" ]
}
