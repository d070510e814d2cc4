/* SPDX-License-Identifier: MIT */
/* glfw.c - placeholder, the window lands next. */
#if LUZ_HAVE_GLFW
#include <stdio.h>
#include "preview/preview.h"
int lz_preview_have_window(void) { return 0; }
luz_status lz_preview_window(const lz_scene *s, const lz_window_opts *o, char *err,
                             size_t errsize)
{
    (void)s, (void)o;
    if (err && errsize)
        snprintf(err, errsize, "not yet");
    return LUZ_ERR_UNSUPPORTED;
}
#else
typedef int lz_glfw_absent;
#endif
