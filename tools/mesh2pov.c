/* SPDX-License-Identifier: MIT */
/* mesh2pov.c - placeholder, written in step 4. */
int main(void) { return 0; }
