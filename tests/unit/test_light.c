/* SPDX-License-Identifier: MIT */
#include "harness/test.h"
