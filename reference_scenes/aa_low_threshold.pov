#version 3.7;
global_settings { assumed_gamma 1.0 }
// aa_low_threshold: anti-aliasing with a low threshold and depth 2 (+A0.05 +R2 -J) on the
// tilted-sky scene, so most edge pixels are supersampled.  (Scenes where two surfaces meet
// at the same ray distance are avoided: which one a sub-sample sees is a floating-point tie.)
#include "camera_sky.pov"
