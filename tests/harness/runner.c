/* SPDX-License-Identifier: MIT */
/*
 * runner.c - runs the registered unit tests, each in a forked child.
 * Usage: unit [--list] [--run NAME] [PREFIX]
 * Ends with the line "N passed, N failed"; exit 1 if anything failed.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "harness/test.h"

typedef struct { const char *name; void (*fn)(void); } lz_test_entry;
extern const lz_test_entry lz_tests[];

int lz_test_failures;

void lz_test_fail(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "    %s:%d: ", file, line);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    lz_test_failures++;
}

static int run_one(const lz_test_entry *t)
{
    fflush(stdout);
    fflush(stderr);
    pid_t pid = fork();
    if (pid < 0) {
        perror("fork");
        return 0;
    }
    if (pid == 0) {
        lz_test_failures = 0;
        t->fn();
        fflush(stdout);
        _exit(lz_test_failures ? 1 : 0);
    }
    int st = 0;
    if (waitpid(pid, &st, 0) < 0)
        return 0;
    if (WIFSIGNALED(st)) {
        fprintf(stderr, "    crashed with signal %d\n", WTERMSIG(st));
        return 0;
    }
    return WIFEXITED(st) && WEXITSTATUS(st) == 0;
}

int main(int argc, char **argv)
{
    const char *prefix = NULL, *exact = NULL;
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--list") == 0) {
            for (const lz_test_entry *t = lz_tests; t->name; t++)
                printf("%s\n", t->name);
            return 0;
        } else if (strcmp(argv[i], "--run") == 0 && i + 1 < argc) {
            exact = argv[++i];
        } else if (argv[i][0]) {
            prefix = argv[i];
        }
    }
    int passed = 0, failed = 0;
    for (const lz_test_entry *t = lz_tests; t->name; t++) {
        if (exact && strcmp(exact, t->name) != 0)
            continue;
        if (prefix && strncmp(prefix, t->name, strlen(prefix)) != 0)
            continue;
        int ok = run_one(t);
        printf("%s %s\n", ok ? "PASS" : "FAIL", t->name);
        if (ok)
            passed++;
        else
            failed++;
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
