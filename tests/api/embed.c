/* SPDX-License-Identifier: MIT */
/* embed.c - embedding example using only luz.h (placeholder). */
#include <stdio.h>

#include "luz.h"

int main(void)
{
    luz_scene *s = luz_scene_create();
    if (!s)
        return 1;
    luz_scene_destroy(s);
    printf("embed: ok\n");
    return 0;
}
