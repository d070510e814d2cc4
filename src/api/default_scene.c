/* SPDX-License-Identifier: MIT */
/*
 * default_scene.c - the scene `luz` renders when given none: mirror and
 * glass spheres over a checker floor, lit by a spotlight, a point light and
 * an area light.  It is ordinary scene text, so it also renders in POV-Ray.
 */
#include "luz.h"

static const char DEFAULT_SCENE[] =
    "// luz's built-in default scene\n"
    "#version 3.7;\n"
    "global_settings { assumed_gamma 1.0 max_trace_level 8 }\n"
    "camera { location <0, 2.2, -7> look_at <0, 0.9, 0> right x*4/3 angle 50 }\n"
    "background { color rgb <0.55, 0.7, 0.95> }\n"
    "light_source { <-6, 9, -6> color rgb 0.45\n"
    "  area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 1 circular orient }\n"
    "light_source { <5, 6, -3> color rgb 0.2 }\n"
    "light_source { <2, 8, -4> color rgb <1.0, 0.85, 0.6>\n"
    "  spotlight point_at <0.9, 0, 0.2> radius 9 falloff 16 tightness 10 }\n"
    "plane { y, 0\n"
    "  texture { pigment { checker color rgb <0.8, 0.8, 0.76> color rgb <0.1, 0.12, 0.18> }\n"
    "            finish { ambient 0.08 diffuse 0.8 reflection 0.08 } } }\n"
    "sphere { <-1.6, 1, 0.6>, 1\n"
    "  texture { pigment { color rgb <0.9, 0.92, 0.95> }\n"
    "            finish { ambient 0 diffuse 0.05 reflection 0.9 phong 0.8 phong_size 120 } } }\n"
    "sphere { <0.75, 0.85, -0.6>, 0.85\n"
    "  texture { pigment { color rgbf <0.97, 0.99, 1.0, 0.92> }\n"
    "            finish { ambient 0 diffuse 0.05 specular 0.8 roughness 0.004\n"
    "                     reflection { 0.04, 1 fresnel on } conserve_energy } }\n"
    "  interior { ior 1.5 } }\n"
    "sphere { <2.3, 0.55, 1.2>, 0.55\n"
    "  texture { pigment { color rgb <0.85, 0.25, 0.12> }\n"
    "            finish { ambient 0.1 diffuse 0.7 specular 0.5 roughness 0.02 } } }\n"
    "box { <-0.4, 0, 1.6>, <0.4, 0.8, 2.4> rotate y*30\n"
    "  texture { pigment { color rgb <0.2, 0.55, 0.3> }\n"
    "            finish { diffuse 0.7 phong 0.4 } } }\n";

const char *luz_default_scene_text(void) { return DEFAULT_SCENE; }

luz_status luz_scene_load_default(luz_scene *scene)
{
    return luz_scene_load_pov_string(scene, DEFAULT_SCENE, "<default scene>", NULL);
}
