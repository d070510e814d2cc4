/* SPDX-License-Identifier: MIT */
/*
 * scan.c - bytes to tokens.  A hand-written scanner over whole files read in
 * one go: comments (// and nested block comments, as POV-Ray 3.7 nests
 * them), numbers (a fast exact decimal path, strtod otherwise), strings,
 * identifiers and keywords, punctuation, and '#' directives.  No allocation
 * per token: identifiers and strings point into the file's buffer, which
 * lives until the end of the parse.
 *
 * Also here: skipping text for false conditionals, the fast path that
 * mesh2's long vector lists take, and the diagnostics helpers.
 */
#include "parser/pstate.h"

#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- diagnostics ---- */

static void vadd(lz_pov *P, luz_severity sev, const lz_pov_tok *t, const char *fmt, va_list ap)
{
    if (!t)
        t = &P->cur;
    lz_diag_addv(P->diag, sev, t->file, t->line, t->col, fmt, ap);
}

/* After an error inside macros: where each of them was called from. */
static void macro_context(lz_pov *P)
{
    for (int i = P->nframes - 1; i > 0; i--) {
        const lz_pov_frame *f = &P->frames[i];
        if (f->kind == FR_MACRO)
            lz_diag_add(P->diag, LUZ_SEVERITY_NOTE, f->call_file, f->call_line, f->call_col,
                        "in macro '%.*s' called here", f->macro_len, f->macro_name);
    }
}

void lz_pov_fatal_at(lz_pov *P, const lz_pov_tok *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vadd(P, LUZ_SEVERITY_ERROR, t, fmt, ap);
    va_end(ap);
    macro_context(P);
    P->nerrors++;
    longjmp(P->fail, 1);
}

void lz_pov_error_at(lz_pov *P, const lz_pov_tok *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vadd(P, LUZ_SEVERITY_ERROR, t, fmt, ap);
    va_end(ap);
    macro_context(P);
    if (++P->nerrors >= LZ_POV_MAX_ERRORS)
        lz_pov_fatal_at(P, t, "too many errors, giving up");
}

void lz_pov_warn_at(lz_pov *P, const lz_pov_tok *t, luz_severity sev, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vadd(P, sev, t, fmt, ap);
    va_end(ap);
}

const char *lz_pov_tok_desc(lz_pov *P, const lz_pov_tok *t, char *buf, size_t size)
{
    (void)P;
    switch (t->type) {
    case TK_EOF: snprintf(buf, size, "end of file"); break;
    case TK_NUM: snprintf(buf, size, "number %.*s", t->len > 30 ? 30 : t->len, t->s); break;
    case TK_STR: snprintf(buf, size, "string \"%.*s\"", t->len > 30 ? 30 : t->len, t->s); break;
    case TK_IDENT:
    case TK_KW:
    case TK_DIRECTIVE:
        snprintf(buf, size, "'%s%.*s'", t->type == TK_DIRECTIVE ? "#" : "",
                 t->len > 40 ? 40 : t->len, t->s);
        break;
    case TK_LE: snprintf(buf, size, "'<='"); break;
    case TK_GE: snprintf(buf, size, "'>='"); break;
    case TK_NE: snprintf(buf, size, "'!='"); break;
    default: snprintf(buf, size, "'%c'", (char)t->type); break;
    }
    return buf;
}

/* ---- sources ---- */

static lz_pov_src *new_src(lz_pov *P, char *text, size_t len, const char *name)
{
    lz_pov_src *s = lz_pov_alloc(P, sizeof *s);
    s->text = text;
    s->len = len;
    s->name = lz_scene_intern(P->scene, name);
    if (!s->name)
        s->name = "?";
    const char *slash = strrchr(name, '/');
    s->dir = slash ? lz_pov_strndup(P, name, (size_t)(slash - name + 1)) : lz_pov_strndup(P, "", 0);
    s->next = P->srcs;
    P->srcs = s;
    return s;
}

/*
 * Reads a whole file in one go: mapped when the system allows it (no copy,
 * which matters for a 40 MB mesh2), else read into one buffer of the file's
 * size.  The scanner never needs a terminating NUL.  NULL if the file cannot
 * be opened (errno kept).
 */
lz_pov_src *lz_pov_load_file(lz_pov *P, const char *path, const lz_pov_tok *where)
{
    int fd = open(path, O_RDONLY);
    if (fd < 0)
        return NULL;
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        errno = EISDIR; /* reported as "cannot open" by the caller */
        return NULL;
    }
    size_t size = (size_t)st.st_size;
    if (size > 0) {
        void *map = mmap(NULL, size, PROT_READ, MAP_PRIVATE, fd, 0);
        if (map != MAP_FAILED) {
            close(fd);
            lz_pov_src *s = new_src(P, map, size, path);
            s->mapped = 1;
            lz_scene_add_file(P->scene, path); /* for --watch */
            return s;
        }
    }
    char *buf = malloc(size + 1);
    if (!buf) {
        close(fd);
        lz_pov_fatal_at(P, where, "out of memory reading '%s'", path);
    }
    size_t len = 0;
    while (len < size) {
        ssize_t n = read(fd, buf + len, size - len);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        len += (size_t)n;
    }
    close(fd);
    buf[len] = '\0';
    lz_scene_add_file(P->scene, path); /* for --watch */
    return new_src(P, buf, len, path);
}

lz_pov_src *lz_pov_add_text(lz_pov *P, const char *text, const char *name)
{
    size_t len = strlen(text);
    char *buf = malloc(len + 1);
    if (!buf)
        lz_pov_fatal_at(P, NULL, "out of memory");
    memcpy(buf, text, len + 1);
    return new_src(P, buf, len, name);
}

void lz_pov_push_frame(lz_pov *P, lz_pov_src *src, const char *p, int line, const char *line_start,
                   lz_pov_fkind kind)
{
    if (P->nframes >= LZ_POV_MAX_FRAMES)
        lz_pov_fatal_at(P, NULL, "%s nested too deeply (more than %d levels)",
                    kind == FR_FILE ? "includes" : "macro calls", LZ_POV_MAX_FRAMES);
    lz_pov_frame *f = &P->frames[P->nframes++];
    f->src = src;
    f->p = p;
    f->end = src->text + src->len;
    f->line = line;
    f->line_start = line_start;
    f->kind = kind;
    f->scope_base = P->nscopes;
    f->cond_base = P->nconds;
}

/* ---- character classes ---- */

static int is_alpha(int c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
static int is_digit(int c) { return c >= '0' && c <= '9'; }
static int is_alnum(int c) { return is_alpha(c) || is_digit(c); }

static void set_pos(const lz_pov_frame *f, lz_pov_tok *t, const char *p)
{
    t->file = f->src->name;
    t->line = f->line;
    t->col = (int)(p - f->line_start) + 1;
}

/* Skips white space and comments; fatal on an unterminated comment. */
static void skip_space(lz_pov *P, lz_pov_frame *f)
{
    const char *p = f->p, *e = f->end;
    for (;;) {
        while (p < e && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\f' || *p == '\v'))
            p++;
        if (p >= e)
            break;
        if (*p == '\n') {
            p++;
            f->line++;
            f->line_start = p;
            continue;
        }
        if (*p == '/' && p + 1 < e && p[1] == '/') {
            while (p < e && *p != '\n')
                p++;
            continue;
        }
        if (*p == '/' && p + 1 < e && p[1] == '*') {
            lz_pov_tok at;
            set_pos(f, &at, p);
            int depth = 1;
            p += 2;
            while (p < e && depth > 0) {
                if (*p == '\n') {
                    f->line++;
                    f->line_start = p + 1;
                    p++;
                } else if (*p == '*' && p + 1 < e && p[1] == '/') {
                    depth--;
                    p += 2;
                } else if (*p == '/' && p + 1 < e && p[1] == '*') {
                    depth++;
                    p += 2;
                } else {
                    p++;
                }
            }
            if (depth > 0) {
                f->p = p;
                lz_pov_fatal_at(P, &at, "unterminated comment ('/*' without '*/')");
            }
            continue;
        }
        break;
    }
    f->p = p;
}

static const double pow10_tab[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10,
                                    1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19,
                                    1e20, 1e21, 1e22 };

/*
 * Number literal at p (a digit, or '.' then a digit).  The common case (at
 * most 15 significant digits, small exponent) is exact in double arithmetic,
 * so it gives the same double as strtod; anything else goes to strtod.
 */
static const char *scan_number(const char *p, const char *e, double *out)
{
    const char *s = p;
    unsigned long long m = 0;
    int nd = 0, exp10 = 0, exact = 1;
    while (p < e && *p == '0')
        p++;
    while (p < e && is_digit(*p)) {
        if (nd < 19)
            m = m * 10 + (unsigned)(*p - '0');
        else
            exact = 0;
        nd++;
        p++;
    }
    if (p < e && *p == '.') {
        p++;
        if (nd == 0)
            while (p < e && *p == '0') {
                p++;
                exp10--;
            }
        while (p < e && is_digit(*p)) {
            if (nd < 19) {
                m = m * 10 + (unsigned)(*p - '0');
                exp10--;
            } else {
                exact = 0;
            }
            nd++;
            p++;
        }
    }
    if (p < e && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        int sign = 1, ev = 0;
        if (q < e && (*q == '+' || *q == '-'))
            sign = *q++ == '-' ? -1 : 1;
        if (q < e && is_digit(*q)) {
            while (q < e && is_digit(*q)) {
                if (ev < 100000)
                    ev = ev * 10 + (*q - '0');
                q++;
            }
            exp10 += sign * ev;
            p = q;
        }
    }
    if (exact && nd <= 15 && exp10 >= -22 && exp10 <= 22) {
        double v = (double)m;
        *out = exp10 < 0 ? v / pow10_tab[-exp10] : v * pow10_tab[exp10];
        return p;
    }
    char buf[128];
    size_t n = (size_t)(p - s);
    if (n >= sizeof buf) {
        char *big = malloc(n + 1);
        if (!big) {
            *out = 0;
            return p;
        }
        memcpy(big, s, n);
        big[n] = '\0';
        *out = strtod(big, NULL);
        free(big);
        return p;
    }
    memcpy(buf, s, n);
    buf[n] = '\0';
    *out = strtod(buf, NULL);
    return p;
}

void lz_pov_scan(lz_pov *P, lz_pov_tok *t)
{
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    skip_space(P, f);
    const char *p = f->p, *e = f->end;
    set_pos(f, t, p);
    t->s = p;
    t->raw = p;
    t->len = 0;
    t->kw = KW_NONE;
    if (p >= e) {
        t->type = TK_EOF;
        return;
    }
    int c = (unsigned char)*p;
    if (is_alpha(c)) {
        const char *q = p;
        while (q < e && is_alnum(*q))
            q++;
        t->len = (int)(q - p);
        t->kw = lz_pov_kw_lookup(&P->kwt, p, t->len);
        t->type = t->kw ? TK_KW : TK_IDENT;
        f->p = q;
        return;
    }
    if (is_digit(c) || (c == '.' && p + 1 < e && is_digit(p[1]))) {
        const char *q = scan_number(p, e, &t->num);
        t->type = TK_NUM;
        t->len = (int)(q - p);
        f->p = q;
        return;
    }
    if (c == '"') {
        const char *q = p + 1;
        while (q < e && *q != '"') {
            if (*q == '\\' && q + 1 < e)
                q++;
            if (*q == '\n') {
                f->line++;
                f->line_start = q + 1;
            }
            q++;
        }
        if (q >= e) {
            f->p = q;
            lz_pov_fatal_at(P, t, "unterminated string (no closing '\"')");
        }
        t->type = TK_STR;
        t->s = p + 1;
        t->len = (int)(q - p - 1);
        f->p = q + 1;
        return;
    }
    if (c == '#') {
        const char *q = p + 1;
        while (q < e && (*q == ' ' || *q == '\t'))
            q++;
        const char *n = q;
        while (q < e && is_alnum(*q))
            q++;
        if (q == n) {
            f->p = p + 1;
            lz_pov_fatal_at(P, t, "expected a directive name after '#'");
        }
        t->type = TK_DIRECTIVE;
        t->s = n;
        t->len = (int)(q - n);
        t->kw = lz_pov_kw_lookup(&P->kwt, n, t->len);
        f->p = q;
        return;
    }
    f->p = p + 1;
    t->len = 1;
    if ((c == '<' || c == '>' || c == '!') && p + 1 < e && p[1] == '=') {
        t->type = c == '<' ? TK_LE : c == '>' ? TK_GE : TK_NE;
        t->len = 2;
        f->p = p + 2;
        return;
    }
    /* ^: the power operator of functions (chapter branch, isosurface) */
    if (strchr("{}()[]<>,;.+-*/!=?:&|^", c) && c) {
        t->type = c;
        return;
    }
    if (c < 32 || c > 126)
        lz_pov_fatal_at(P, t, "unexpected character (byte 0x%02x)", (unsigned)c);
    lz_pov_fatal_at(P, t, "unexpected character '%c'", c);
}

/* ---- skipping (false #if branches, #macro bodies, finished loops) ---- */

static int opens_block(int kw)
{
    return kw == KW_if || kw == KW_ifdef || kw == KW_ifndef || kw == KW_switch ||
           kw == KW_while || kw == KW_for || kw == KW_macro;
}

/*
 * Skips to the next directive at depth 0 that is #end or, when `stops` is
 * true, one of #else #elseif #case #range #break.  Leaves the position just
 * after the directive's name, stores the directive in P->cur and returns its
 * keyword.  An end of text first is fatal, reported at `opened`.
 */
int lz_pov_skip_to(lz_pov *P, const lz_pov_tok *opened, const char *what, int stops)
{
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    int depth = 0;
    for (;;) {
        skip_space(P, f);
        const char *p = f->p, *e = f->end;
        if (p >= e)
            lz_pov_fatal_at(P, opened, "%s has no matching #end", what);
        int c = (unsigned char)*p;
        if (c == '#') {
            lz_pov_tok t;
            lz_pov_scan(P, &t);
            if (opens_block(t.kw)) {
                depth++;
            } else if (t.kw == KW_end) {
                if (depth == 0) {
                    P->cur = t;
                    return KW_end;
                }
                depth--;
            } else if (depth == 0 && stops &&
                       (t.kw == KW_else || t.kw == KW_elseif || t.kw == KW_case ||
                        t.kw == KW_range || t.kw == KW_break)) {
                P->cur = t;
                return t.kw;
            }
            continue;
        }
        if (c == '"') {
            lz_pov_tok t;
            lz_pov_scan(P, &t);
            continue;
        }
        if (is_alnum(c) || c == '.') {
            const char *q = p;
            while (q < e && (is_alnum(*q) || *q == '.'))
                q++;
            f->p = q;
            continue;
        }
        f->p = p + 1;
    }
}

/* ---- the mesh2 fast path ---- */

/* White space only (a comment or anything else makes the fast path give up). */
static const char *fast_ws(lz_pov_frame *f, const char *p)
{
    const char *e = f->end;
    while (p < e) {
        if (*p == '\n') {
            f->line++;
            f->line_start = p + 1;
        } else if (*p != ' ' && *p != '\t' && *p != '\r') {
            break;
        }
        p++;
    }
    return p;
}

static const char *fast_num(const char *p, const char *e, double *out)
{
    int neg = 0;
    if (p < e && (*p == '-' || *p == '+')) {
        neg = *p == '-';
        p++;
    }
    if (!(p < e && (is_digit(*p) || (*p == '.' && p + 1 < e && is_digit(p[1])))))
        return NULL;
    p = scan_number(p, e, out);
    if (p < e && (is_alpha(*p) || *p == '.'))
        return NULL;
    if (neg)
        *out = -*out;
    return p;
}

int lz_pov_fast_vector(lz_pov *P, double *out, int maxn)
{
    if (P->nback)
        return 0;
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    const char *save = f->p, *save_ls = f->line_start;
    int save_line = f->line;
    const char *p = fast_ws(f, f->p), *e = f->end;
    int n = 0;
    if (p >= e || *p != '<')
        goto fail;
    set_pos(f, &P->fast_at, p);
    p++;
    for (;;) {
        p = fast_ws(f, p);
        if (n >= maxn)
            goto fail;
        p = fast_num(p, e, &out[n]);
        if (!p)
            goto fail;
        n++;
        p = fast_ws(f, p);
        if (p < e && *p == ',') {
            p++;
            continue;
        }
        if (p < e && *p == '>') {
            p++;
            break;
        }
        goto fail;
    }
    f->p = p;
    return n;
fail:
    f->p = save;
    f->line = save_line;
    f->line_start = save_ls;
    return 0;
}

int lz_pov_fast_comma(lz_pov *P)
{
    if (P->nback)
        return 0;
    lz_pov_frame *f = &P->frames[P->nframes - 1];
    const char *save = f->p, *save_ls = f->line_start;
    int save_line = f->line;
    const char *p = fast_ws(f, f->p);
    if (p < f->end && *p == ',') {
        f->p = p + 1;
        return 1;
    }
    f->p = save;
    f->line = save_line;
    f->line_start = save_ls;
    return 0;
}
