/* SPDX-License-Identifier: MIT */
/* main.c - the luz command line (placeholder; uses only luz.h). */
#include <stdio.h>

#include "luz.h"

int main(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    printf("luz %s\n", luz_version_string());
    return 0;
}
