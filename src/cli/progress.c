/* SPDX-License-Identifier: MIT */
/* progress.c - the CLI progress bar (placeholder). */
typedef int lz_progress_placeholder;
#include "cli/progress.h"
