/* SPDX-License-Identifier: MIT */
/* render.c - PLACEHOLDER until the tracer lands. */
#include "trace/trace.h"

#include <string.h>

lz_ray lz_camera_ray(const lz_camera *c, int width, int height, double x, double y)
{
    lz_ray r;
    double x0 = (x + 0.5) / width - 0.5, y0 = 0.5 - (y + 0.5) / height;
    r.o = c->location;
    r.d = v3_norm(v3_add(c->direction, v3_add(v3_scale(c->right, x0), v3_scale(c->up, y0))));
    return r;
}
luz_status lz_render(const lz_scene *s, const lz_render_params *p, float *rgb)
{
    (void)s;
    memset(rgb, 0, sizeof(float) * 3 * (size_t)p->width * (size_t)p->height);
    return LUZ_OK;
}
lz_rgb lz_trace_primary(const lz_scene *s, const lz_ray *r) { (void)s; (void)r; return rgb(0, 0, 0); }
luz_status lz_explain_pixel(const lz_scene *s, const lz_render_params *p, int x, int y,
                            void (*write)(void *user, const char *text), void *user)
{
    (void)s; (void)p; (void)x; (void)y;
    write(user, "explain: not written yet\n");
    return LUZ_ERR_UNSUPPORTED;
}
