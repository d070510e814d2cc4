/* SPDX-License-Identifier: MIT */
/*
 * main.c - the luz command line.  A client of luz.h only: it parses the
 * arguments, loads the scene, renders it with a progress bar and writes the
 * image.  Exit status: 0 success, 1 failure, 2 bad usage.
 */
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/progress.h"
#include "luz.h"

enum { EXIT_OK = 0, EXIT_FAIL = 1, EXIT_USAGE = 2 };
enum { MAX_INCLUDE_DIRS = 64 };

typedef struct cli_options {
    const char *scene;  /* NULL: the built-in default scene */
    const char *output; /* NULL: derived from the scene's name */
    int width, height, threads;
    int bits, bits_given, linear, quiet;
    int explain, explain_x, explain_y;
    int antialias, aa_depth, jitter;
    int preview_gl, window, watch;
    int exr_float, exr_compression;
    int z_up;
    unsigned layers;
    double aa_threshold;
    const char *include_dirs[MAX_INCLUDE_DIRS];
    size_t ninclude;
} cli_options;

static void usage(FILE *f)
{
    fputs("usage: luz [options] [scene.pov | model.ply | model.obj]\n"
          "\n"
          "Renders a scene written in POV-Ray 3.7's scene language (the subset luz\n"
          "supports; see README.md).  Without a scene, renders luz's built-in default scene.\n"
          "A mesh file (OBJ or PLY) is framed automatically with a camera, lights and a floor.\n"
          "Options may come before or after the scene.\n"
          "\n"
          "Output:\n"
          "  -o FILE          output image; the format comes from the extension:\n"
          "                   .png, .ppm (binary), .pfm (linear float)\n"
          "                   default: the scene's name with .png (luz.png for the default scene)\n"
          "  --bits N         8 (default) or 16 bits a channel, PNG and PPM only\n"
          "  --linear         write linear values (POV-Ray's File_Gamma=1.0) instead of sRGB\n"
          "  .exr output (builds with OpenEXR): linear half floats, unclamped;\n"
          "  --float          32-bit floats instead of half\n"
          "  --exr-compression zip|piz|none   (default zip)\n"
          "  --layers LIST    extra EXR layers, comma-separated: depth, normal, albedo,\n"
          "                   illuminance, object\n"
          "\n"
          "Image:\n"
          "  -W N, -H N       width and height in pixels (default 640x480; +W640 +H480 also work)\n"
          "  +A[T], -A        anti-aliasing on (threshold T, default 0.3) / off (default)\n"
          "  +R N             anti-aliasing depth (default 3)\n"
          "  +J, -J           jitter the anti-aliasing samples (default on) / off\n"
          "\n"
          "Scene:\n"
          "  -I DIR           add an include folder (POV-Ray's +LDIR also works)\n"
          "  --z-up           a mesh file is z-up (as San Miguel): stand it up\n"
          "\n"
          "Running:\n"
          "  -t N             threads (0 or absent: all cores); the image is the same for any N\n"
          "  -q               quiet: no progress or information (errors and warnings still shown)\n"
          "  --explain X,Y    print the ray tree of pixel X,Y (0-based from the top-left) and exit\n"
          "\n"
          "OpenGL (optional; see luz --version for what this build has):\n"
          "  --preview-gl     rasterise the scene with OpenGL (OSMesa, offscreen) instead of\n"
          "                   ray tracing: local lighting with Gouraud shading only, so no\n"
          "                   shadows, reflection or refraction\n"
          "  --window         show the render in a window as it fills in; R re-render,\n"
          "                   S save to the output file, Q/Esc quit, drag to orbit the camera\n"
          "  --watch          with --window: re-render when the scene file or an include changes\n"
          "  --help           this text\n"
          "  --version        the version\n"
          "\n"
          "Exit status: 0 success, 1 failure, 2 bad usage.\n",
          f);
}

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "luz: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\nTry 'luz --help' for more information.\n");
    return EXIT_USAGE;
}

/* Parses a whole decimal integer in [lo, hi]. */
static int parse_int(const char *s, int lo, int hi, int *out)
{
    if (!s || !*s)
        return 0;
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (*end || errno || v < lo || v > hi)
        return 0;
    *out = (int)v;
    return 1;
}

static int parse_double(const char *s, double *out)
{
    if (!s || !*s)
        return 0;
    char *end;
    errno = 0;
    double v = strtod(s, &end);
    if (*end || errno || !(v >= 0) || v > 1e6)
        return 0;
    *out = v;
    return 1;
}

static int ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    if (n < m)
        return 0;
    for (size_t i = 0; i < m; i++) {
        char a = s[n - m + i], b = suffix[i];
        if (a >= 'A' && a <= 'Z')
            a = (char)(a - 'A' + 'a');
        if (a != b)
            return 0;
    }
    return 1;
}

/* "depth,normal" -> layer bits; 0 on an unknown name. */
static int parse_layers(const char *list, unsigned *mask)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", list);
    *mask = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        int found = 0;
        for (int k = 0; k < LUZ_LAYER_COUNT; k++) {
            if (strcmp(tok, luz_layer_name((luz_layer)k)) == 0) {
                *mask |= 1u << k;
                found = 1;
            }
        }
        if (!found)
            return 0;
    }
    return *mask != 0;
}

/* Returns -1 to go on, else an exit status. */
static int parse_args(int argc, char **argv, cli_options *o)
{
    memset(o, 0, sizeof *o);
    o->width = 640;
    o->height = 480;
    o->bits = 8;
    o->aa_threshold = 0.3;
    o->aa_depth = 3;
    o->jitter = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
#define NEED_ARG()                                                          \
    do {                                                                    \
        if (!next)                                                          \
            return usage_error("option '%s' needs an argument", a);         \
        i++;                                                                \
    } while (0)
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            return EXIT_OK;
        } else if (strcmp(a, "--version") == 0) {
            printf("luz %s\n", luz_version_string());
            printf("optional features: openexr %s, osmesa %s, glfw %s\n",
                   luz_has_feature("openexr") ? "yes" : "no",
                   luz_has_feature("osmesa") ? "yes" : "no",
                   luz_has_feature("glfw") ? "yes" : "no");
            return EXIT_OK;
        } else if (strcmp(a, "--z-up") == 0) {
            o->z_up = 1;
        } else if (strcmp(a, "--float") == 0) {
            o->exr_float = 1;
        } else if (strcmp(a, "--exr-compression") == 0) {
            NEED_ARG();
            if (strcmp(next, "zip") == 0)
                o->exr_compression = LUZ_EXR_ZIP;
            else if (strcmp(next, "piz") == 0)
                o->exr_compression = LUZ_EXR_PIZ;
            else if (strcmp(next, "none") == 0)
                o->exr_compression = LUZ_EXR_NONE;
            else
                return usage_error("--exr-compression takes zip, piz or none, not '%s'", next);
        } else if (strcmp(a, "--layers") == 0) {
            NEED_ARG();
            if (!parse_layers(next, &o->layers))
                return usage_error("--layers takes a comma-separated list of depth, normal, "
                                   "albedo, illuminance, object, not '%s'", next);
        } else if (strcmp(a, "--preview-gl") == 0) {
            o->preview_gl = 1;
        } else if (strcmp(a, "--window") == 0) {
            o->window = 1;
        } else if (strcmp(a, "--watch") == 0) {
            o->watch = 1;
        } else if (strcmp(a, "-o") == 0) {
            NEED_ARG();
            o->output = next;
        } else if (strcmp(a, "-W") == 0 || strcmp(a, "-H") == 0) {
            NEED_ARG();
            int *dst = a[1] == 'W' ? &o->width : &o->height;
            if (!parse_int(next, 1, 65535, dst))
                return usage_error("invalid image size '%s' (1 to 65535)", next);
        } else if ((a[0] == '+' && (a[1] == 'W' || a[1] == 'H')) && a[2]) {
            int *dst = a[1] == 'W' ? &o->width : &o->height;
            if (!parse_int(a + 2, 1, 65535, dst))
                return usage_error("invalid image size in '%s' (1 to 65535)", a);
        } else if (strcmp(a, "-t") == 0) {
            NEED_ARG();
            if (!parse_int(next, 0, 1024, &o->threads))
                return usage_error("invalid thread count '%s'", next);
        } else if (strcmp(a, "-I") == 0 || (a[0] == '+' && a[1] == 'L' && a[2])) {
            const char *dir = a[1] == 'I' ? next : a + 2;
            if (a[1] == 'I')
                NEED_ARG();
            if (o->ninclude == MAX_INCLUDE_DIRS)
                return usage_error("too many include folders (at '%s')", dir);
            o->include_dirs[o->ninclude++] = dir;
        } else if (strcmp(a, "-q") == 0) {
            o->quiet = 1;
        } else if (strcmp(a, "--linear") == 0) {
            o->linear = 1;
        } else if (strcmp(a, "--bits") == 0) {
            NEED_ARG();
            if (!parse_int(next, 8, 16, &o->bits) || (o->bits != 8 && o->bits != 16))
                return usage_error("--bits takes 8 or 16, not '%s'", next);
            o->bits_given = 1;
        } else if (strcmp(a, "--explain") == 0) {
            NEED_ARG();
            char buf[64];
            snprintf(buf, sizeof buf, "%s", next);
            char *comma = strchr(buf, ',');
            if (!comma)
                return usage_error("--explain takes X,Y, not '%s'", next);
            *comma = 0;
            if (!parse_int(buf, 0, 65534, &o->explain_x) ||
                !parse_int(comma + 1, 0, 65534, &o->explain_y))
                return usage_error("--explain takes X,Y, not '%s'", next);
            o->explain = 1;
        } else if (strcmp(a, "-A") == 0) {
            o->antialias = 0;
        } else if (a[0] == '+' && a[1] == 'A') {
            o->antialias = 1;
            if (a[2] && !parse_double(a + 2, &o->aa_threshold))
                return usage_error("invalid anti-aliasing threshold in '%s'", a);
        } else if (a[0] == '+' && a[1] == 'R' && a[2]) {
            if (!parse_int(a + 2, 1, 9, &o->aa_depth))
                return usage_error("invalid anti-aliasing depth in '%s' (1 to 9)", a);
        } else if (strcmp(a, "+J") == 0) {
            o->jitter = 1;
        } else if (strcmp(a, "-J") == 0) {
            o->jitter = 0;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (a[0] == '+' && a[1]) {
            return usage_error("unknown POV-Ray option '%s'", a);
        } else {
            if (o->scene)
                return usage_error("only one scene can be rendered at a time (got '%s' too)", a);
            o->scene = a;
        }
#undef NEED_ARG
    }
    if (o->width < 1 || o->height < 1)
        return usage_error("%s", "invalid image size");
    if (o->explain && (o->explain_x >= o->width || o->explain_y >= o->height)) {
        fprintf(stderr, "luz: --explain %d,%d is outside the %dx%d image\n", o->explain_x,
                o->explain_y, o->width, o->height);
        return EXIT_USAGE;
    }
    int exr = o->output && ends_with(o->output, ".exr");
    if ((o->layers || o->exr_float || o->exr_compression) && !exr)
        return usage_error("%s", "--layers, --float and --exr-compression need an .exr output (-o FILE.exr)");
    if (exr && o->bits_given && o->bits == 8)
        return usage_error("%s", "EXR stores half or float values: --bits 8 does not apply");
    if (o->layers && o->preview_gl)
        return usage_error("%s", "--layers needs a ray-traced render, not --preview-gl");
    if (o->watch && !o->window)
        return usage_error("%s", "--watch needs --window");
    if (o->window && (o->preview_gl || o->explain))
        return usage_error("%s", "--window cannot be combined with --preview-gl or --explain");
    if (o->watch && !o->scene)
        return usage_error("%s", "--watch needs a scene file");
    if (o->output && o->bits_given && ends_with(o->output, ".pfm"))
        return usage_error("--bits does not apply to '%s': PFM is always 32-bit float",
                           o->output);
    return -1;
}

/* The scene's name with .png: "dir/a.pov" -> "dir/a.png" (kept beside the scene, as POV-Ray). */
static char *default_output(const char *scene)
{
    if (!scene) {
        char *r = malloc(8);
        if (r)
            memcpy(r, "luz.png", 8);
        return r;
    }
    size_t n = strlen(scene);
    const char *slash = strrchr(scene, '/');
    const char *dot = strrchr(scene, '.');
    if (dot && (!slash || dot > slash + 1))
        n = (size_t)(dot - scene);
    char *r = malloc(n + 5);
    if (!r)
        return NULL;
    memcpy(r, scene, n);
    memcpy(r + n, ".png", 5);
    return r;
}

static void print_diagnostics(const luz_scene *s, int quiet)
{
    size_t n = luz_scene_diagnostic_count(s);
    for (size_t i = 0; i < n; i++) {
        luz_diagnostic d;
        if (luz_scene_diagnostic(s, i, &d) != LUZ_OK)
            continue;
        if (d.severity == LUZ_SEVERITY_NOTE && quiet)
            continue;
        if (d.severity == LUZ_SEVERITY_NOTE)
            fprintf(stderr, "%s\n", d.message); /* #debug text, as POV-Ray prints it */
        else
            fprintf(stderr, "%s\n", d.text);
    }
}

static void write_stdout(void *user, const char *text)
{
    (void)user;
    fputs(text, stdout);
}

static volatile sig_atomic_t interrupted;

static void on_signal(int sig)
{
    (void)sig;
    interrupted = 1;
}

static int on_progress(void *user, int rows_done, int rows_total)
{
    lz_progress_update((lz_progress *)user, rows_done, rows_total);
    return interrupted != 0;
}

static int cancel_only(void *user, int rows_done, int rows_total)
{
    (void)user;
    (void)rows_done;
    (void)rows_total;
    return interrupted != 0;
}

int main(int argc, char **argv)
{
    cli_options o;
    int st = parse_args(argc, argv, &o);
    if (st >= 0)
        return st;

    char *out = o.output ? NULL : default_output(o.scene);
    const char *output = o.output ? o.output : out;
    if (!output) {
        fprintf(stderr, "luz: out of memory\n");
        return EXIT_FAIL;
    }

    int rc = EXIT_FAIL;
    luz_image *img = NULL;
    luz_scene *scene = luz_scene_create();
    if (!scene) {
        fprintf(stderr, "luz: out of memory\n");
        goto done;
    }
    luz_parse_options popt;
    luz_parse_options_init(&popt);
    popt.include_dirs = o.include_dirs;
    popt.include_dir_count = o.ninclude;
    popt.image_width = o.width;
    popt.image_height = o.height;
    luz_status ls;
    if (!o.scene)
        ls = luz_scene_load_default(scene);
    else if (ends_with(o.scene, ".ply") || ends_with(o.scene, ".obj"))
        ls = luz_scene_load_mesh_framed(scene, o.scene, (double)o.width / o.height,
                                        o.z_up ? LUZ_MESH_Z_UP : 0u);
    else
        ls = luz_scene_load_pov_file(scene, o.scene, &popt);
    print_diagnostics(scene, o.quiet);
    if (ls != LUZ_OK) {
        if (luz_scene_diagnostic_count(scene) == 0)
            fprintf(stderr, "luz: %s\n", luz_scene_last_error(scene));
        goto done;
    }
    if ((ls = luz_scene_commit(scene)) != LUZ_OK) {
        fprintf(stderr, "luz: %s\n", luz_scene_last_error(scene));
        goto done;
    }

    luz_render_options ropt;
    luz_render_options_init(&ropt);
    ropt.width = o.width;
    ropt.height = o.height;
    ropt.threads = o.threads;
    ropt.antialias = o.antialias;
    ropt.aa_threshold = o.aa_threshold;
    ropt.aa_depth = o.aa_depth;
    ropt.jitter = o.jitter;
    ropt.layers = o.layers;

    if (o.explain) {
        ls = luz_scene_explain_pixel(scene, &ropt, o.explain_x, o.explain_y, write_stdout, NULL);
        if (ls != LUZ_OK)
            fprintf(stderr, "luz: %s\n", luz_scene_last_error(scene));
        else
            rc = EXIT_OK;
        goto done;
    }

    if (o.window) {
        luz_window_options wo;
        luz_window_options_init(&wo);
        wo.render = ropt;
        wo.title = o.scene ? o.scene : "luz (default scene)";
        wo.save_path = output;
        wo.save_bits = o.bits_given ? o.bits : 0;
        wo.save_linear = o.linear;
        wo.watch_path = o.watch ? o.scene : NULL;
        wo.watch_parse = &popt;
        ls = luz_window_run(scene, &wo);
        if (ls != LUZ_OK)
            fprintf(stderr, "luz: %s\n", luz_scene_last_error(scene));
        else
            rc = EXIT_OK;
        goto done;
    }

    img = luz_image_create(o.width, o.height);
    if (!img) {
        fprintf(stderr, "luz: out of memory for a %dx%d image\n", o.width, o.height);
        goto done;
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    lz_progress bar;
    lz_progress_init(&bar, o.width, !o.quiet);
    ropt.progress = bar.enabled ? on_progress : cancel_only;
    ropt.progress_user = &bar;
    ls = o.preview_gl ? luz_render_preview_gl(scene, &ropt, img) : luz_render(scene, &ropt, img);
    lz_progress_finish(&bar, ls == LUZ_OK);
    if (ls == LUZ_ERR_CANCELLED || interrupted) {
        fprintf(stderr, "luz: interrupted; %s was not written\n", output);
        goto done;
    }
    if (ls != LUZ_OK) {
        fprintf(stderr, "luz: %s\n", luz_scene_last_error(scene));
        goto done;
    }
    luz_write_options wopt;
    luz_write_options_init(&wopt);
    wopt.bits = o.bits_given ? o.bits : 0; /* 0: the format's default */
    if (o.exr_float)
        wopt.bits = 32;
    wopt.linear = o.linear;
    wopt.exr_compression = (luz_exr_compression)o.exr_compression;
    wopt.exr_layers = o.layers;
    ls = luz_image_write(img, output, &wopt);
    if (ls != LUZ_OK) {
        fprintf(stderr, "luz: %s\n", luz_image_last_error(img));
        goto done;
    }
    if (!o.quiet)
        fprintf(stderr, "luz: wrote %s (%dx%d)\n", output, o.width, o.height);
    rc = EXIT_OK;
done:
    luz_image_destroy(img);
    luz_scene_destroy(scene);
    free(out);
    return rc;
}
