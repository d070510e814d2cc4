/* SPDX-License-Identifier: MIT */
/* imgdiff.c - PLACEHOLDER until the image tools land. */
#include <stdio.h>
int main(void)
{
    fprintf(stderr, "imgdiff: not written yet\n");
    return 2;
}
