/* SPDX-License-Identifier: MIT */
#include "harness/test.h"
#include "geom/geom.h"
TEST(geom_placeholder) { CHECK(1); }
