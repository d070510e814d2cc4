/* SPDX-License-Identifier: MIT */
/*
 * pstate.h - the parser's internal state, shared by the parser's files.
 *
 * Pipeline: scan.c turns bytes into tokens (with file:line:col); directive.c
 * sits on top of it and executes #directives, conditionals, loops, includes
 * and macro calls while handing plain tokens to the grammar: expr.c
 * (numbers, vectors, colours), values.c (#declare values, strings, arrays),
 * texture.c, object.c, mesh.c, items.c (camera, lights) and parser.c (the
 * top level).  keywords.c and symtab.c hold the keyword and identifier
 * tables.
 * Like POV-Ray, directives are executed when the token stream reaches them,
 * and a macro call is a re-reading of the macro's body text.
 *
 * Memory: everything the parse needs (symbols, values, object prototypes)
 * lives in arenas that are freed in one go at the end, so an error can
 * leave by longjmp without leaking (see lz_pov_alloc_obj for the second one).  Only mesh arrays go straight into the
 * scene's lz_mesh (the scene owns them even when the parse fails).
 */
#ifndef LZ_PARSER_PSTATE_H
#define LZ_PARSER_PSTATE_H

#include <setjmp.h>
#include <stddef.h>
#include <stdint.h>

#include "parser/keywords.h"
#include "parser/parser.h"

/* ---- arena ---- */
typedef struct lz_pov_chunk {
    struct lz_pov_chunk *next;
    size_t used, size;
} lz_pov_chunk;

/* ---- tokens ---- */
enum {
    TK_EOF = 0,
    TK_NUM = 256, /* number literal: num */
    TK_STR,       /* string literal: s/len are the raw text between the quotes */
    TK_IDENT,     /* identifier that is not a keyword: s/len */
    TK_KW,        /* keyword: kw */
    TK_LE, TK_GE, TK_NE,
    TK_DIRECTIVE  /* internal: '#' + name (never returned by lz_pov_next) */
};

typedef struct lz_pov_tok {
    int type;
    int kw;
    const char *s;
    int len;
    const char *raw; /* first byte of the token in its buffer */
    double num;
    const char *file;
    int line, col;
} lz_pov_tok;

/* ---- values ---- */
typedef enum lz_pov_vtype {
    PV_NONE,
    PV_NUM,       /* n = 1 float, 2..4 vector, 5 colour (r g b f t) */
    PV_STRING,
    PV_PIGMENT,
    PV_FINISH,
    PV_TEXTURE,
    PV_INTERIOR,
    PV_OBJECT,
    PV_CAMERA,
    PV_TRANSFORM,
    PV_ARRAY,
    PV_MACRO,
    PV_MATERIAL,
    PV_FUNCTION   /* chapter branch (issue 5): ptr is a const lz_fn * (geom/iso.h) */
} lz_pov_vtype;

typedef struct lz_pov_value {
    lz_pov_vtype type;
    int n;
    double v[5];
    void *ptr; /* arena payload (immutable once stored in a symbol) */
} lz_pov_value;

typedef struct lz_pov_array {
    int ndims;
    int dims[5];
    size_t count;
    lz_pov_value *elems;
} lz_pov_array;

/* material { texture interior }: either may be NULL. */
typedef struct lz_pov_material {
    lz_texture *tex;
    lz_interior *interior;
} lz_pov_material;

/* Camera state before the final vectors are computed (section 1). */
typedef struct lz_pov_camera {
    lz_vec3 location, direction, right, up, sky;
} lz_pov_camera;

/* A parsed but not yet emitted object: a shape, a light or a flattened union. */
typedef enum lz_pov_okind { PO_SHAPE, PO_LIGHT, PO_GROUP } lz_pov_okind;

typedef struct lz_pov_obj {
    lz_pov_okind kind;
    lz_object o;      /* PO_SHAPE; o.texture / o.interior are arena copies or NULL */
    lz_light light;   /* PO_LIGHT */
    struct lz_pov_obj **kids; /* PO_GROUP: shapes and lights only (nested groups are flattened) */
    int nkids, capkids;
    lz_texture *tex;  /* PO_GROUP: the union's own texture, for children without one */
    lz_interior *interior;
    unsigned flags;
} lz_pov_obj;

typedef struct lz_pov_macro {
    const char *name; int namelen;
    struct lz_pov_src *src;
    const char *body;  /* first byte after the ')' of the parameter list */
    int line;
    const char *line_start;
    int nparams;
    const char *params[32];
    int paramlens[32];
} lz_pov_macro;

/* ---- symbols ---- */
typedef struct lz_pov_sym {
    struct lz_pov_sym *next;
    const char *name;
    int len;
    lz_pov_value val;
    struct lz_pov_sym *ref; /* macro parameter passed as a bare identifier: the caller's */
} lz_pov_sym;

#define LZ_POV_SCOPE_BUCKETS 128
typedef struct lz_pov_scope {
    lz_pov_sym *b[LZ_POV_SCOPE_BUCKETS];
    struct lz_pov_scope *next_free;
} lz_pov_scope;

#define LZ_POV_GLOBAL_BUCKETS 2048

/* ---- source frames ---- */
typedef struct lz_pov_src {
    struct lz_pov_src *next;
    char *text;
    size_t len;
    const char *name; /* interned in the scene */
    char *dir;        /* folder of the file, "" for none */
    int mapped;       /* text is an mmap of the file */
} lz_pov_src;

typedef enum lz_pov_fkind { FR_FILE, FR_MACRO } lz_pov_fkind;

typedef struct lz_pov_frame {
    lz_pov_src *src;
    const char *p, *end;
    int line;
    const char *line_start;
    lz_pov_fkind kind;
    int scope_base;  /* nscopes to restore when the frame ends */
    int cond_base;   /* nconds at entry */
    const char *call_file; int call_line, call_col; /* macro: where it was called */
    const char *macro_name; int macro_len;
} lz_pov_frame;

typedef enum lz_pov_ckind { CK_IF, CK_ELSE, CK_SWITCH, CK_WHILE, CK_FOR, CK_MACRO } lz_pov_ckind;

typedef struct lz_pov_cond {
    lz_pov_ckind kind;
    int frame;               /* index of the frame it belongs to */
    const char *file; int line, col; /* where it was opened */
    /* loops: where to resume */
    const char *rp; int rline; const char *rline_start;
    /* #switch */
    double value; int matched, taking;
    /* #for */
    const char *var; int varlen; double end, step;
    long iterations; /* loops: passes so far */
} lz_pov_cond;

#define LZ_POV_MAX_FRAMES 64
#define LZ_POV_MAX_CONDS 256
#define LZ_POV_MAX_SCOPES 128
#define LZ_POV_MAX_ERRORS 20

typedef struct lz_pov {
    lz_scene *scene;
    lz_diag_list *diag;
    lz_parse_opts opt;
    jmp_buf fail;
    int nerrors;

    lz_pov_chunk *arena;
    lz_pov_chunk *tmp_arena; /* objects of the current top-level statement (see lz_pov_alloc_obj) */
    int temp;            /* 1: lz_pov_alloc_obj uses tmp_arena */
    lz_pov_src *srcs;
    const char *main_dir;

    lz_pov_frame frames[LZ_POV_MAX_FRAMES];
    int nframes;
    lz_pov_cond conds[LZ_POV_MAX_CONDS];
    int nconds;

    lz_pov_sym **global;   /* LZ_POV_GLOBAL_BUCKETS buckets */
    lz_pov_scope *scopes[LZ_POV_MAX_SCOPES]; /* local scopes (macros, include files) */
    int nscopes;
    lz_pov_scope *free_scopes;
    lz_pov_sym *free_syms;

    lz_pov_tok cur;        /* last token taken */
    lz_pov_tok fast_at;    /* position of the last vector the fast path read */
    lz_texture *last_tex;       /* pool texture of the previous object (shared if equal) */
    lz_texture last_tex_value;
    lz_pov_tok back[4];    /* pushed-back tokens (a stack) */
    int nback;
    int no_expand;     /* next identifier must not be expanded as a macro */
    int hold_frame;    /* directives of this frame come back as tokens (see fetch) */
    int hold_macro_frame; /* macro names of this frame are not called yet (see fetch) */
    int depth;         /* grammar recursion depth, against stack overflow */

    double version;
    char debug_line[1024]; /* #debug text until its newline (POV-Ray prints a stream) */
    size_t debug_len;
    lz_pov_tok debug_at;
    int gamma_set;         /* global_settings had assumed_gamma */
    lz_texture deftex; /* POV-Ray's default texture, changed by #default */
    int deftex_set;
    uint32_t *streams;  /* seed() / rand() streams */
    int nstreams, capstreams;
    int camera_seen;
    kw_table kwt;
} lz_pov;

/* ---- arena.c / symtab.c ---- */
void *lz_pov_alloc(lz_pov *P, size_t size);
/*
 * For object prototypes, textures, interiors and cameras: from the
 * statement arena while a top-level statement is parsed (P->temp), which is
 * reset once the statement's objects are in the scene, so a #for loop that
 * places a million spheres does not keep a million prototypes.  Anything
 * that can outlive the statement (#declare values, macro arguments) is
 * parsed with P->temp = 0.
 */
void *lz_pov_alloc_obj(lz_pov *P, size_t size);
void lz_pov_temp_reset(lz_pov *P);
char *lz_pov_strndup(lz_pov *P, const char *s, size_t n);
void lz_pov_arena_free(lz_pov *P);
lz_pov_sym *lz_pov_lookup(lz_pov *P, const char *name, int len);
/* local: 1 for #local (innermost scope), 0 for #declare (global). */
lz_pov_sym *lz_pov_define(lz_pov *P, const char *name, int len, int local);
void lz_pov_undef(lz_pov *P, const char *name, int len);
void lz_pov_push_scope(lz_pov *P);
void lz_pov_pop_scope(lz_pov *P);
void lz_pov_symtab_init(lz_pov *P);

/* ---- diagnostics (scan.c) ---- */
/* Fatal: adds the error and leaves the parse (longjmp). */
void lz_pov_fatal_at(lz_pov *P, const lz_pov_tok *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4), noreturn))
#endif
    ;
/* Adds an error and goes on; too many errors end the parse. */
void lz_pov_error_at(lz_pov *P, const lz_pov_tok *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void lz_pov_warn_at(lz_pov *P, const lz_pov_tok *t, luz_severity sev, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Printable description of a token, for "found ..." */
const char *lz_pov_tok_desc(lz_pov *P, const lz_pov_tok *t, char *buf, size_t size);

/* ---- scan.c ---- */
lz_pov_src *lz_pov_load_file(lz_pov *P, const char *path, const lz_pov_tok *where);
lz_pov_src *lz_pov_add_text(lz_pov *P, const char *text, const char *name);
void lz_pov_push_frame(lz_pov *P, lz_pov_src *src, const char *p, int line, const char *line_start,
                   lz_pov_fkind kind);
/* Raw token from the current frame (directives come back as TK_DIRECTIVE). */
void lz_pov_scan(lz_pov *P, lz_pov_tok *t);
/*
 * Skips raw text (false branches, macro bodies, finished loops) to the #end
 * at nesting depth 0, or with stop_at_else also to #else #elseif #case
 * #range #break; returns that directive's keyword.  End of text: fatal,
 * reported at `opened` ("<what> has no matching #end").
 */
int lz_pov_skip_to(lz_pov *P, const lz_pov_tok *opened, const char *what, int stop_at_else);
/*
 * Fast path for mesh2 lists: reads "<n, n, n>" of plain number literals
 * straight from the buffer (position in P->fast_at) and returns the number of
 * components; 0 (nothing consumed) when the text is anything else or a token
 * is pushed back.  lz_pov_fast_comma takes a ',' the same way (1 if it did).
 */
int lz_pov_fast_vector(lz_pov *P, double *out, int maxn);
int lz_pov_fast_comma(lz_pov *P);

/* ---- directive.c: the token stream the grammar reads ---- */
const lz_pov_tok *lz_pov_next(lz_pov *P);
const lz_pov_tok *lz_pov_peek(lz_pov *P);
void lz_pov_unget(lz_pov *P);
void lz_pov_push_token(lz_pov *P, const lz_pov_tok *t);
int lz_pov_accept(lz_pov *P, int type);          /* takes the token if it is `type` */
int lz_pov_accept_kw(lz_pov *P, int kw);
const lz_pov_tok *lz_pov_expect(lz_pov *P, int type, const char *context);
void lz_pov_expect_kw(lz_pov *P, int kw, const char *context);
/* After a '{' at *open: expects '}' (an end of file is reported at the '{'). */
void lz_pov_close(lz_pov *P, const lz_pov_tok *open, const char *what);
/* Skips a balanced { ... } block after an unsupported keyword (the '{' is next). */
void lz_pov_skip_block(lz_pov *P);
void lz_pov_unsupported(lz_pov *P, const lz_pov_tok *t);
/* Emits the #debug text not yet ended by a newline. */
void lz_pov_debug_flush(lz_pov *P);

/* ---- expr.c ---- */
double lz_pov_float(lz_pov *P);
double lz_pov_float_component(lz_pov *P);    /* additive level: '>' ends it (lists inside < >) */
lz_vec3 lz_pov_vector(lz_pov *P);            /* floats promote to <f,f,f> */
void lz_pov_vector_n(lz_pov *P, double *v, int n);
lz_colour lz_pov_colour(lz_pov *P);          /* with optional color/colour keyword */
lz_pov_value lz_pov_expression(lz_pov *P);       /* numeric value (n 1..5) */
int lz_pov_starts_float(lz_pov *P);          /* next token can start a numeric expression */
int lz_pov_starts_colour(lz_pov *P);
lz_colour lz_pov_colour_of(const lz_pov_value *v);

/* ---- values.c ---- */
lz_pov_value lz_pov_rvalue(lz_pov *P);           /* anything #declare accepts */
char *lz_pov_string(lz_pov *P);              /* a string expression (arena) */
/* After an identifier token: its value, array indices included; NULL if unknown. */
const lz_pov_value *lz_pov_ident_lookup(lz_pov *P, const lz_pov_tok *name);
/* Type of an identifier's value as the grammar sees it (arrays: their first element's). */
lz_pov_vtype lz_pov_ident_type(lz_pov *P, const lz_pov_tok *name);

/* ---- texture.c ---- */
void lz_pov_parse_pigment_body(lz_pov *P, lz_pigment *pg);
void lz_pov_parse_finish_body(lz_pov *P, lz_finish *f);
void lz_pov_parse_texture_body(lz_pov *P, lz_texture *t);
void lz_pov_parse_interior_body(lz_pov *P, lz_interior *in);
lz_texture *lz_pov_texture_block(lz_pov *P);   /* after the keyword: { ... } */
lz_interior *lz_pov_interior_block(lz_pov *P);
lz_pov_material *lz_pov_material_block(lz_pov *P);
void lz_pov_pigment_block(lz_pov *P, lz_pigment *pg);
void lz_pov_finish_block(lz_pov *P, lz_finish *f);
lz_colour lz_pov_round_colour(lz_colour c);
lz_rgb lz_pov_round_rgb(lz_colour c);
/* Transform keywords (translate, rotate, scale, matrix, transform); 1 if one was taken. */
int lz_pov_parse_transform_item(lz_pov *P, const lz_pov_tok *kw, lz_xform *out);
lz_xform lz_pov_transform_block(lz_pov *P);
void lz_pov_texture_transform(lz_texture *t, const lz_xform *x);

/* ---- object.c / mesh.c ---- */
int lz_pov_is_object_kw(int kw);
lz_pov_obj *lz_pov_parse_object(lz_pov *P, const lz_pov_tok *kw); /* kw: the shape keyword just taken */
lz_pov_obj *lz_pov_obj_copy(lz_pov *P, const lz_pov_obj *o);
void lz_pov_emit(lz_pov *P, lz_pov_obj *o);
lz_pov_obj *lz_pov_new_obj(lz_pov *P, lz_pov_okind kind, const lz_pov_tok *at);
void lz_pov_parse_mesh(lz_pov *P, lz_pov_obj *ob);
void lz_pov_parse_mesh2(lz_pov *P, lz_pov_obj *ob);
void lz_pov_object_mods(lz_pov *P, lz_pov_obj *ob);
void lz_pov_apply_xform(lz_pov_obj *ob, const lz_xform *x);
lz_pov_obj *lz_pov_parse_light(lz_pov *P, const lz_pov_tok *kw);

/* ---- items.c ---- */
lz_pov_camera *lz_pov_parse_camera(lz_pov *P, const lz_pov_camera *base);
void lz_pov_camera_store(lz_pov *P, const lz_pov_camera *c);

#endif
