#version 3.7;
global_settings { assumed_gamma 1.0 }
// aa_whitted: POV-Ray's anti-aliasing method 1 (section 8) on the Whitted scene, with the
// manifest's +A0.3 +R3 -J given to both renderers: with jitter off luz must match exactly
// (same 32x32 blocks, same neighbour comparisons in AA gamma 2.5, same sub-sample offsets).
#include "whitted.pov"
