/* SPDX-License-Identifier: MIT */
#ifndef LZ_CLI_PROGRESS_H
#define LZ_CLI_PROGRESS_H
#endif
