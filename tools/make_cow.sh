#!/bin/sh
# SPDX-License-Identifier: MIT
# make_cow.sh - regenerate reference_scenes/spot_cow.inc (Spot the cow as a smooth mesh2)
# from ../shared/models/spot_triangulated.obj. Spot is by Keenan Crane, released into the
# public domain. Usage: sh tools/make_cow.sh [model.obj]  (run from the top of the tree)
obj=${1:-../shared/models/spot_triangulated.obj}
out=reference_scenes/spot_cow.inc
if [ ! -f "$obj" ]; then
    echo "make_cow: $obj not found" >&2
    exit 1
fi
{
    echo "// spot_cow.inc: Spot the cow by Keenan Crane (public domain), as a mesh2 with smooth"
    echo "// vertex normals, for reference_scenes/spot_cow.pov and spot_cow_glass.pov."
    awk -v name=Spot_Mesh -f "$(dirname "$0")/obj2mesh2.awk" "$obj"
} >"$out.tmp" && mv "$out.tmp" "$out" && echo "wrote $out ($(wc -c <"$out" | tr -d ' ') bytes)"
