/* Writes the MAT files of the hostile-input corpus (tests/data/bad/) and the MAT fuzz seeds
 * (fuzz/corpus/run_mat/) with libmatio directly, so that they hold what the project's own writer
 * never produces (0x0 and complex variables, integer classes, a truncated file).
 *
 * Build and run from the repository root (the outputs are committed; rerun only to change them):
 *   cc -O1 -o /tmp/make_mat_inputs tests/data/tools/make_mat_inputs.c $(pkg-config --cflags --libs matio)
 *   /tmp/make_mat_inputs tests/data/bad fuzz/corpus/run_mat
 */
#include <matio.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char path_buf[4096];

static const char *join(const char *dir, const char *name)
{
    snprintf(path_buf, sizeof path_buf, "%s/%s", dir, name);
    return path_buf;
}

static void put_double(mat_t *mat, const char *name, size_t rows, size_t cols, const double *data,
                       enum matio_compression compression)
{
    size_t dims[2] = {rows, cols};
    matvar_t *v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, (void *)data, 0);
    Mat_VarWrite(mat, v, compression);
    Mat_VarFree(v);
}

static void put_text(mat_t *mat, const char *name, const char *text)
{
    size_t dims[2] = {1, strlen(text)};
    matvar_t *v = Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, (void *)text, 0);
    Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
}

enum { N = 8 };
static double t[N], casing[N], ring[N], edges_c[N], edges_r[N];

static void fill(void)
{
    for (int i = 0; i < N; ++i) {
        t[i] = 0.001 * i;
        casing[i] = 1e-3 * (i % 3) - 1e-3;
        ring[i] = 2e-3 * (i % 2) - 1e-3;
        edges_c[i] = 0.0005 + 0.001 * i;
        edges_r[i] = 0.0007 + 0.001 * i;
    }
}

static void put_meta(mat_t *mat)
{
    const char *fields[2] = {"ring", "pulses_per_rev_casing"};
    size_t one[2] = {1, 1};
    matvar_t *meta = Mat_VarCreateStruct("meta", 2, one, fields, 2);
    size_t dims[2] = {1, 7};
    Mat_VarSetStructFieldByName(meta, "ring", 0,
                                Mat_VarCreate(NULL, MAT_C_CHAR, MAT_T_UTF8, 2, dims,
                                              (void *)"No.02-S", 0));
    static double sixty = 60.0;
    Mat_VarSetStructFieldByName(meta, "pulses_per_rev_casing", 0,
                                Mat_VarCreate(NULL, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &sixty,
                                              0));
    Mat_VarWrite(mat, meta, MAT_COMPRESSION_NONE);
    Mat_VarFree(meta);
}

static mat_t *create(const char *path, enum mat_ft version)
{
    mat_t *mat = Mat_CreateVer(path, NULL, version);
    if (!mat) {
        fprintf(stderr, "cannot create %s\n", path);
        exit(1);
    }
    return mat;
}

static void good_sampled(const char *path, enum matio_compression compression)
{
    mat_t *mat = create(path, MAT_FT_MAT5);
    put_double(mat, "time_s", 1, N, t, compression);
    put_double(mat, "casing_rad", 1, N, casing, compression);
    put_double(mat, "ring_rad", N, 1, ring, compression);
    put_meta(mat);
    put_text(mat, "fluid", "No.02");
    Mat_Close(mat);
}

static void good_pulses(const char *path)
{
    mat_t *mat = create(path, MAT_FT_MAT5);
    put_double(mat, "casing_edge_s", 1, N, edges_c, MAT_COMPRESSION_NONE);
    /* an integer class (counter ticks would be stored so): converted to double by the reader */
    int ticks[N];
    for (int i = 0; i < N; ++i)
        ticks[i] = 7 + 10 * i;
    size_t dims[2] = {1, N};
    matvar_t *v = Mat_VarCreate("ring_edge_s", MAT_C_INT32, MAT_T_INT32, 2, dims, ticks, 0);
    Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
    Mat_Close(mat);
}

static void zero_by_zero(const char *path)
{
    mat_t *mat = create(path, MAT_FT_MAT5);
    put_double(mat, "time_s", 1, N, t, MAT_COMPRESSION_NONE);
    size_t dims[2] = {0, 0};
    matvar_t *v = Mat_VarCreate("casing_rad", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, NULL, 0);
    Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
    Mat_Close(mat);
}

static void complex_variable(const char *path)
{
    mat_t *mat = create(path, MAT_FT_MAT5);
    put_double(mat, "time_s", 1, N, t, MAT_COMPRESSION_NONE);
    mat_complex_split_t z = {casing, ring};
    size_t dims[2] = {1, N};
    matvar_t *v =
        Mat_VarCreate("casing_rad", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &z, MAT_F_COMPLEX);
    Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
    Mat_Close(mat);
}

static void nan_variable(const char *path)
{
    double bad[N];
    memcpy(bad, casing, sizeof bad);
    bad[3] = 0.0 / 0.0;
    mat_t *mat = create(path, MAT_FT_MAT5);
    put_double(mat, "time_s", 1, N, t, MAT_COMPRESSION_NONE);
    put_double(mat, "casing_rad", 1, N, bad, MAT_COMPRESSION_NONE);
    Mat_Close(mat);
}

static void truncate_copy(const char *from, const char *to, double fraction)
{
    FILE *in = fopen(from, "rb");
    if (!in)
        exit(1);
    static unsigned char buf[1 << 16];
    const size_t n = fread(buf, 1, sizeof buf, in);
    fclose(in);
    FILE *out = fopen(to, "wb");
    if (!out)
        exit(1);
    fwrite(buf, 1, (size_t)(n * fraction), out);
    fclose(out);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: %s BAD_DIR SEED_DIR\n", argv[0]);
        return 2;
    }
    const char *bad = argv[1];
    const char *seeds = argv[2];
    fill();
    good_sampled(join(seeds, "sampled_v5.mat"), MAT_COMPRESSION_NONE);
    good_sampled(join(seeds, "sampled_v5_zlib.mat"), MAT_COMPRESSION_ZLIB);
    good_pulses(join(seeds, "pulses_v5.mat"));
    zero_by_zero(join(bad, "mat_zero_by_zero.mat"));
    complex_variable(join(bad, "mat_complex.mat"));
    nan_variable(join(bad, "mat_nan.mat"));
    char full[4096];
    snprintf(full, sizeof full, "%s/sampled_v5.mat", seeds);
    truncate_copy(full, join(bad, "mat_truncated.mat"), 0.6);
    return 0;
}
