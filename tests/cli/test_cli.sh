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

expect cli_layers_need_exr 2 "need an .exr output" -- --layers depth -o "$TMP/x.png"
expect cli_layers_unknown 2 "comma-separated list" -- --layers depth,colour -o "$TMP/x.exr"
expect cli_exr_compression 2 "zip, piz or none" -- --exr-compression lzma -o "$TMP/x.exr"
expect cli_watch_needs_window 2 "needs --window" -- --watch a.pov

# Bad scenes: a message with the position, exit 1, and no output file.
scene() { printf '%s' "$2" > "$TMP/$1.pov"; }
expect_scene() {
    name=$1; pat=$2
    rm -f "$TMP/$name.png"
    expect "$name" 1 "$pat" -- -q -W 8 -H 8 "$TMP/$name.pov" -o "$TMP/$name.png"
    if [ -e "$TMP/$name.png" ]; then bad "${name}_no_output" "$TMP/$name.png was written"; else ok "${name}_no_output"; fi
}
expect cli_missing_scene 1 "nonexistent.pov" -- -q "$TMP/nonexistent.pov" -o "$TMP/none.png"
scene syntax 'sphere { <0,0,0>, 1 pigment { rgb 1 } } }'
expect_scene syntax 'syntax.pov:1:41: error'
scene unterminated '#version 3.7;
sphere { <0,0,0>, 1
  pigment { rgb 1 }
'
expect_scene unterminated 'unterminated.pov:2:8: error'
scene unknown_ident 'sphere { <0,0,0>, Radius }'
expect_scene unknown_ident "unknown_ident.pov:1:19: error: unknown identifier 'Radius'"
scene unsupported 'media { scattering { 1, rgb 0.1 } }'
expect_scene unsupported "unsupported.pov:1:1: error: 'media' is not supported by luz"
scene nan 'sphere { <0, sqrt(-1), 0>, 1 }'
expect_scene nan 'nan.pov:1:'
scene wrong_type '#declare T = texture { pigment { rgb 1 } }
sphere { T, 1 }'
expect_scene wrong_type 'wrong_type.pov:2:10: error'
printf '#include "%s/loop_b.inc"\n' "$TMP" > "$TMP/loop_a.inc"
printf '#include "%s/loop_a.inc"\n' "$TMP" > "$TMP/loop_b.inc"
scene include_loop "#include \"$TMP/loop_a.inc\""
expect_scene include_loop 'include'

# An existing file survives a failed render.
printf 'keep' > "$TMP/keep.png"
expect cli_failed_render_keeps_file 1 "error" -- -q "$TMP/syntax.pov" -o "$TMP/keep.png"
if [ "$(cat "$TMP/keep.png")" = keep ]; then ok cli_existing_output_kept; else bad cli_existing_output_kept "keep.png was changed"; fi

# Degenerate triangles: POV-Ray warns and drops them; so does luz, with the position.
scene degenerate 'camera { location -5*z } light_source { <0,5,-5>, 1 }
triangle { <0,0,0>, <1,1,1>, <2,2,2> pigment { rgb 1 } }
sphere { 0, 1 pigment { rgb 1 } }'
expect cli_degenerate_triangle_warns 0 'degenerate.pov:2:1: warning' -- -q -W 8 -H 8 "$TMP/degenerate.pov" -o "$TMP/degenerate.png"

# Outputs: the default name, formats and their headers.
scene ok 'camera { location -5*z } light_source { <0,5,-5>, 1 } sphere { 0, 1 pigment { rgb <1,0.5,0.2> } }'
expect cli_default_output_name 0 '' -- -q -W 8 -H 6 "$TMP/ok.pov"
if [ -s "$TMP/ok.png" ]; then ok cli_default_output_written; else bad cli_default_output_written "no $TMP/ok.png"; fi
expect cli_ppm16 0 '' -- -q -W 8 -H 6 --bits 16 --linear "$TMP/ok.pov" -o "$TMP/ok.ppm"
if head -c 20 "$TMP/ok.ppm" | tr '\n' ' ' | grep -q '^P6 8 6 65535 '; then ok cli_ppm16_header; else bad cli_ppm16_header "$(head -c 20 "$TMP/ok.ppm" | od -c | head -2)"; fi
expect cli_pfm 0 '' -- -q -W 8 -H 6 "$TMP/ok.pov" -o "$TMP/ok.pfm"
if head -c 12 "$TMP/ok.pfm" | tr '\n' ' ' | grep -q '^PF 8 6 -1'; then ok cli_pfm_header; else bad cli_pfm_header "$(head -c 16 "$TMP/ok.pfm" | od -c | head -2)"; fi
expect cli_unknown_extension 1 "unknown image format" -- -q -W 8 -H 6 "$TMP/ok.pov" -o "$TMP/ok.tga"
if [ -e "$TMP/ok.tga" ]; then bad cli_unknown_extension_no_file "ok.tga written"; else ok cli_unknown_extension_no_file; fi
expect cli_explain 0 'primary ray' -- -W 8 -H 6 --explain 4,3 "$TMP/ok.pov"

# The image is the same for any thread count.
"$LUZ" -q -W 40 -H 30 -t 1 "$TMP/ok.pov" -o "$TMP/t1.ppm" && "$LUZ" -q -W 40 -H 30 -t 3 "$TMP/ok.pov" -o "$TMP/t3.ppm"
if cmp -s "$TMP/t1.ppm" "$TMP/t3.ppm"; then ok cli_threads_identical; else bad cli_threads_identical "1 and 3 threads differ"; fi

# Ctrl-C: the render stops and leaves no file.
printf 'camera { location -5*z } light_source { <0,5,-5>, 1 area_light 4*x, 4*y, 9, 9 }
#for (I, 0, 400) sphere { <mod(I,20)-10, int(I/20)-10, 3>, 0.45 pigment { rgbf <1,1,1,0.5> } } #end
plane { z, 10 pigment { checker rgb 1 rgb 0 } }' > "$TMP/slow.pov"
"$LUZ" -q -W 800 -H 600 -t 1 "$TMP/slow.pov" -o "$TMP/slow.png" > "$TMP/int.txt" 2>&1 &
pid=$!
sleep 1
kill -INT $pid 2>/dev/null
wait $pid
st=$?
if [ "$st" -eq 1 ] && [ ! -e "$TMP/slow.png" ] && grep -q interrupted "$TMP/int.txt"; then
    ok cli_interrupt_leaves_no_file
else
    bad cli_interrupt_leaves_no_file "exit $st, $(cat "$TMP/int.txt" | head -2)"
fi
if ls -a "$TMP" | grep -q '^\.slow\.png'; then bad cli_interrupt_no_temp "temporary file left"; else ok cli_interrupt_no_temp; fi

# Mesh files are framed automatically; bad ones give file:line errors.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n' > "$TMP/tet.obj"
expect cli_mesh_obj 0 '' -- -q -W 16 -H 12 "$TMP/tet.obj" -o "$TMP/tet.png"
if [ -s "$TMP/tet.png" ]; then ok cli_mesh_obj_written; else bad cli_mesh_obj_written "no tet.png"; fi
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' > "$TMP/badidx.obj"
expect cli_mesh_bad_index 1 'badidx.obj:4:' -- -q -W 16 -H 12 "$TMP/badidx.obj" -o "$TMP/badidx.png"
if [ -e "$TMP/badidx.png" ]; then bad cli_mesh_bad_index_no_output "written"; else ok cli_mesh_bad_index_no_output; fi

# image_width / image_height in the scene follow -W / -H.
printf '#version 3.7;\nglobal_settings { assumed_gamma 1 }\n#debug concat(str(image_width,0,0), "x", str(image_height,0,0), "\\n")\n' > "$TMP/iw.pov"
expect cli_image_width_follows_size 0 '^200x100$' -- -W 200 -H 100 "$TMP/iw.pov" -o "$TMP/iw.png"

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
