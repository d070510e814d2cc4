/* SPDX-License-Identifier: MIT */
#include "harness/test.h"
#include "image/image.h"
TEST(image_placeholder) { CHECK(1); }
