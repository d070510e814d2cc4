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
 * leave by longjmp without leaking (see pz_alloc_obj for the second one).  Only mesh arrays go straight into the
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
typedef struct pz_chunk {
    struct pz_chunk *next;
    size_t used, size;
} pz_chunk;

/* ---- tokens ---- */
enum {
    TK_EOF = 0,
    TK_NUM = 256, /* number literal: num */
    TK_STR,       /* string literal: s/len are the raw text between the quotes */
    TK_IDENT,     /* identifier that is not a keyword: s/len */
    TK_KW,        /* keyword: kw */
    TK_LE, TK_GE, TK_NE,
    TK_DIRECTIVE  /* internal: '#' + name (never returned by pz_next) */
};

typedef struct pz_tok {
    int type;
    int kw;
    const char *s;
    int len;
    const char *raw; /* first byte of the token in its buffer */
    double num;
    const char *file;
    int line, col;
} pz_tok;

/* ---- values ---- */
typedef enum pz_vtype {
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
} pz_vtype;

typedef struct pz_value {
    pz_vtype type;
    int n;
    double v[5];
    void *ptr; /* arena payload (immutable once stored in a symbol) */
} pz_value;

typedef struct pz_array {
    int ndims;
    int dims[5];
    size_t count;
    pz_value *elems;
} pz_array;

/* material { texture interior }: either may be NULL. */
typedef struct pz_material {
    lz_texture *tex;
    lz_interior *interior;
} pz_material;

/* Camera state before the final vectors are computed (section 1). */
typedef struct pz_camera {
    lz_vec3 location, direction, right, up, sky;
} pz_camera;

/* A parsed but not yet emitted object: a shape, a light or a flattened union. */
typedef enum pz_okind { PO_SHAPE, PO_LIGHT, PO_GROUP } pz_okind;

typedef struct pz_obj {
    pz_okind kind;
    lz_object o;      /* PO_SHAPE; o.texture / o.interior are arena copies or NULL */
    lz_light light;   /* PO_LIGHT */
    struct pz_obj **kids; /* PO_GROUP: shapes and lights only (nested groups are flattened) */
    int nkids, capkids;
    lz_texture *tex;  /* PO_GROUP: the union's own texture, for children without one */
    lz_interior *interior;
    unsigned flags;
} pz_obj;

typedef struct pz_macro {
    const char *name; int namelen;
    struct pz_src *src;
    const char *body;  /* first byte after the ')' of the parameter list */
    int line;
    const char *line_start;
    int nparams;
    const char *params[32];
    int paramlens[32];
} pz_macro;

/* ---- symbols ---- */
typedef struct pz_sym {
    struct pz_sym *next;
    const char *name;
    int len;
    pz_value val;
    struct pz_sym *ref; /* macro parameter passed as a bare identifier: the caller's */
} pz_sym;

#define PZ_SCOPE_BUCKETS 128
typedef struct pz_scope {
    pz_sym *b[PZ_SCOPE_BUCKETS];
    struct pz_scope *next_free;
} pz_scope;

#define PZ_GLOBAL_BUCKETS 2048

/* ---- source frames ---- */
typedef struct pz_src {
    struct pz_src *next;
    char *text;
    size_t len;
    const char *name; /* interned in the scene */
    char *dir;        /* folder of the file, "" for none */
    int mapped;       /* text is an mmap of the file */
} pz_src;

typedef enum pz_fkind { FR_FILE, FR_MACRO } pz_fkind;

typedef struct pz_frame {
    pz_src *src;
    const char *p, *end;
    int line;
    const char *line_start;
    pz_fkind kind;
    int scope_base;  /* nscopes to restore when the frame ends */
    int cond_base;   /* nconds at entry */
    const char *call_file; int call_line, call_col; /* macro: where it was called */
    const char *macro_name; int macro_len;
} pz_frame;

typedef enum pz_ckind { CK_IF, CK_ELSE, CK_SWITCH, CK_WHILE, CK_FOR, CK_MACRO } pz_ckind;

typedef struct pz_cond {
    pz_ckind kind;
    int frame;               /* index of the frame it belongs to */
    const char *file; int line, col; /* where it was opened */
    /* loops: where to resume */
    const char *rp; int rline; const char *rline_start;
    /* #switch */
    double value; int matched, taking;
    /* #for */
    const char *var; int varlen; double end, step;
    long iterations; /* loops: passes so far */
} pz_cond;

#define PZ_MAX_FRAMES 64
#define PZ_MAX_CONDS 256
#define PZ_MAX_SCOPES 128
#define PZ_MAX_ERRORS 20

typedef struct pz {
    lz_scene *scene;
    lz_diag_list *diag;
    lz_parse_opts opt;
    jmp_buf fail;
    int nerrors;

    pz_chunk *arena;
    pz_chunk *tmp_arena; /* objects of the current top-level statement (see pz_alloc_obj) */
    int temp;            /* 1: pz_alloc_obj uses tmp_arena */
    pz_src *srcs;
    const char *main_dir;

    pz_frame frames[PZ_MAX_FRAMES];
    int nframes;
    pz_cond conds[PZ_MAX_CONDS];
    int nconds;

    pz_sym **global;   /* PZ_GLOBAL_BUCKETS buckets */
    pz_scope *scopes[PZ_MAX_SCOPES]; /* local scopes (macros, include files) */
    int nscopes;
    pz_scope *free_scopes;
    pz_sym *free_syms;

    pz_tok cur;        /* last token taken */
    pz_tok fast_at;    /* position of the last vector the fast path read */
    lz_texture *last_tex;       /* pool texture of the previous object (shared if equal) */
    lz_texture last_tex_value;
    pz_tok back[4];    /* pushed-back tokens (a stack) */
    int nback;
    int no_expand;     /* next identifier must not be expanded as a macro */
    int hold_frame;    /* directives of this frame come back as tokens (see fetch) */
    int hold_macro_frame; /* macro names of this frame are not called yet (see fetch) */
    int depth;         /* grammar recursion depth, against stack overflow */

    double version;
    char debug_line[1024]; /* #debug text until its newline (POV-Ray prints a stream) */
    size_t debug_len;
    pz_tok debug_at;
    int gamma_set;         /* global_settings had assumed_gamma */
    lz_texture deftex; /* POV-Ray's default texture, changed by #default */
    int deftex_set;
    uint32_t *streams;  /* seed() / rand() streams */
    int nstreams, capstreams;
    int camera_seen;
    kw_table kwt;
} pz;

/* ---- arena.c / symtab.c ---- */
void *pz_alloc(pz *P, size_t size);
/*
 * For object prototypes, textures, interiors and cameras: from the
 * statement arena while a top-level statement is parsed (P->temp), which is
 * reset once the statement's objects are in the scene, so a #for loop that
 * places a million spheres does not keep a million prototypes.  Anything
 * that can outlive the statement (#declare values, macro arguments) is
 * parsed with P->temp = 0.
 */
void *pz_alloc_obj(pz *P, size_t size);
void pz_temp_reset(pz *P);
char *pz_strndup(pz *P, const char *s, size_t n);
void pz_arena_free(pz *P);
pz_sym *pz_lookup(pz *P, const char *name, int len);
/* local: 1 for #local (innermost scope), 0 for #declare (global). */
pz_sym *pz_define(pz *P, const char *name, int len, int local);
void pz_undef(pz *P, const char *name, int len);
void pz_push_scope(pz *P);
void pz_pop_scope(pz *P);
void pz_symtab_init(pz *P);

/* ---- diagnostics (scan.c) ---- */
/* Fatal: adds the error and leaves the parse (longjmp). */
void pz_fatal_at(pz *P, const pz_tok *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4), noreturn))
#endif
    ;
/* Adds an error and goes on; too many errors end the parse. */
void pz_error_at(pz *P, const pz_tok *t, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void pz_warn_at(pz *P, const pz_tok *t, luz_severity sev, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Printable description of a token, for "found ..." */
const char *pz_tok_desc(pz *P, const pz_tok *t, char *buf, size_t size);

/* ---- scan.c ---- */
pz_src *pz_load_file(pz *P, const char *path, const pz_tok *where);
pz_src *pz_add_text(pz *P, const char *text, const char *name);
void pz_push_frame(pz *P, pz_src *src, const char *p, int line, const char *line_start,
                   pz_fkind kind);
/* Raw token from the current frame (directives come back as TK_DIRECTIVE). */
void pz_scan(pz *P, pz_tok *t);
/*
 * Skips raw text (false branches, macro bodies, finished loops) to the #end
 * at nesting depth 0, or with stop_at_else also to #else #elseif #case
 * #range #break; returns that directive's keyword.  End of text: fatal,
 * reported at `opened` ("<what> has no matching #end").
 */
int pz_skip_to(pz *P, const pz_tok *opened, const char *what, int stop_at_else);
/*
 * Fast path for mesh2 lists: reads "<n, n, n>" of plain number literals
 * straight from the buffer (position in P->fast_at) and returns the number of
 * components; 0 (nothing consumed) when the text is anything else or a token
 * is pushed back.  pz_fast_comma takes a ',' the same way (1 if it did).
 */
int pz_fast_vector(pz *P, double *out, int maxn);
int pz_fast_comma(pz *P);

/* ---- directive.c: the token stream the grammar reads ---- */
const pz_tok *pz_next(pz *P);
const pz_tok *pz_peek(pz *P);
void pz_unget(pz *P);
void pz_push_token(pz *P, const pz_tok *t);
int pz_accept(pz *P, int type);          /* takes the token if it is `type` */
int pz_accept_kw(pz *P, int kw);
const pz_tok *pz_expect(pz *P, int type, const char *context);
void pz_expect_kw(pz *P, int kw, const char *context);
/* After a '{' at *open: expects '}' (an end of file is reported at the '{'). */
void pz_close(pz *P, const pz_tok *open, const char *what);
/* Skips a balanced { ... } block after an unsupported keyword (the '{' is next). */
void pz_skip_block(pz *P);
void pz_unsupported(pz *P, const pz_tok *t);
/* Emits the #debug text not yet ended by a newline. */
void pz_debug_flush(pz *P);

/* ---- expr.c ---- */
double pz_float(pz *P);
double pz_float_component(pz *P);    /* additive level: '>' ends it (lists inside < >) */
lz_vec3 pz_vector(pz *P);            /* floats promote to <f,f,f> */
void pz_vector_n(pz *P, double *v, int n);
lz_colour pz_colour(pz *P);          /* with optional color/colour keyword */
pz_value pz_expression(pz *P);       /* numeric value (n 1..5) */
int pz_starts_float(pz *P);          /* next token can start a numeric expression */
int pz_starts_colour(pz *P);
lz_colour pz_colour_of(const pz_value *v);

/* ---- values.c ---- */
pz_value pz_rvalue(pz *P);           /* anything #declare accepts */
char *pz_string(pz *P);              /* a string expression (arena) */
/* After an identifier token: its value, array indices included; NULL if unknown. */
const pz_value *pz_ident_lookup(pz *P, const pz_tok *name);
/* Type of an identifier's value as the grammar sees it (arrays: their first element's). */
pz_vtype pz_ident_type(pz *P, const pz_tok *name);

/* ---- texture.c ---- */
void pz_parse_pigment_body(pz *P, lz_pigment *pg);
void pz_parse_finish_body(pz *P, lz_finish *f);
void pz_parse_texture_body(pz *P, lz_texture *t);
void pz_parse_interior_body(pz *P, lz_interior *in);
lz_texture *pz_texture_block(pz *P);   /* after the keyword: { ... } */
lz_interior *pz_interior_block(pz *P);
pz_material *pz_material_block(pz *P);
void pz_pigment_block(pz *P, lz_pigment *pg);
void pz_finish_block(pz *P, lz_finish *f);
lz_colour pz_round_colour(lz_colour c);
lz_rgb pz_round_rgb(lz_colour c);
/* Transform keywords (translate, rotate, scale, matrix, transform); 1 if one was taken. */
int pz_parse_transform_item(pz *P, const pz_tok *kw, lz_xform *out);
lz_xform pz_transform_block(pz *P);
void pz_texture_transform(lz_texture *t, const lz_xform *x);

/* ---- object.c / mesh.c ---- */
int pz_is_object_kw(int kw);
pz_obj *pz_parse_object(pz *P, const pz_tok *kw); /* kw: the shape keyword just taken */
pz_obj *pz_obj_copy(pz *P, const pz_obj *o);
void pz_emit(pz *P, pz_obj *o);
pz_obj *pz_new_obj(pz *P, pz_okind kind, const pz_tok *at);
void pz_parse_mesh(pz *P, pz_obj *ob);
void pz_parse_mesh2(pz *P, pz_obj *ob);
void pz_object_mods(pz *P, pz_obj *ob);
void pz_apply_xform(pz_obj *ob, const lz_xform *x);
pz_obj *pz_parse_light(pz *P, const pz_tok *kw);

/* ---- items.c ---- */
pz_camera *pz_parse_camera(pz *P, const pz_camera *base);
void pz_camera_store(pz *P, const pz_camera *c);

#endif
