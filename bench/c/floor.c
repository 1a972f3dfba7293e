/*
 * floor.c: the floor of the benchmarks — the PFC control update of the paper's
 * third-order model, with the full- or reduced-order observer, plain or offset-free,
 * written as bare C loops over plain arrays. It designs everything itself (no Rust):
 *
 *   model:    observable canonical realisation of A = 1 + a1 z^-1 + a2 z^-2 + a3 z^-3,
 *             B = b1 z^-1 + b2 z^-2 + b3 z^-3 (A_ss: -a in the first column, identity above
 *             the diagonal; B_ss = b; C = [1 0 0]); offset-free: the state [x; d] with
 *             x(k+1) = A x + B (u + d), d(k+1) = d.
 *   law:      P = C A^n1, H = sum_{i<n1} C A^i B, alpha^n1;
 *             u = clamp([r - (r - y) alpha^n1 - P x^] / H - d^, u_min, u_max)
 *   observer: every pole at p. Gains by Ackermann's formula L = (A - pI)^m O^-1 e_m
 *             (O the observability matrix), checked against the closed forms of the
 *             canonical form where they exist (plain model: full order L_i = c_i - a_i,
 *             reduced order K_i = d_i, with (z - p)^n = z^n + c_1 z^(n-1) + ... and
 *             (z - p)^(n-1) = z^(n-1) + d_1 z^(n-2) + ...).
 *             Full order:    x^(k+1) = (A - L C) x^ + L y + B u
 *             Reduced order: eta(k+1) = F eta + (F K + Aba - K Aaa) y + (Bb - K Ba) u,
 *                            F = Abb - K Aab, x^ = [y; eta + K y]
 *   paper:    a = [-1.932, 1.092, -0.1577], b = [0.001269, 0.0004517, -0.0003498],
 *             n1 = 8, alpha = 0.9, observer pole 0.5, limits -315 .. 315.
 *
 * It computes what pfc_core's PfcController::update computes (the finiteness checks, the
 * hold on NaN and the clamp included), so it is the cost of that arithmetic with nothing
 * around it. Usage:
 *
 *   floor [--batches B] [--steps N]   time each configuration; prints one JSON object per
 *                                     configuration (ns per update, medians of B batches)
 *   floor --trace [--steps N]         prints "CONFIG k u(k)" (%.17g) for the closed loop
 *                                     against the ARX plant, to compare with core_trace
 *
 * Timing: a batch is N closed-loop samples (plant output, update, plant advance); the
 * plant alone is timed with the same loop and a fixed gain in place of the controller,
 * and the difference is the update ("loop_minus_plant_ns"). A second driver feeds the
 * update a sawtooth position and a fixed setpoint without a plant, exactly as the
 * criterion bench core/benches/update.rs does ("sawtooth_ns"). Batches of all drivers
 * and configurations are interleaved, so drift on a shared machine hits them alike.
 *
 * Build: gcc -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror bench/c/floor.c -lm -o floor
 */
#define _POSIX_C_SOURCE 199309L

#include "bench_common.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ORDER 8
#define MAX_STATES (MAX_ORDER + 1)

typedef double Mat[MAX_STATES][MAX_STATES];

/* A designed controller and its running state. */
typedef struct {
    int n;           /* model order */
    int dim;         /* observer dimension: n (+1 offset-free), minus 1 for reduced order */
    int reduced;     /* reduced-order observer? */
    int offset_free; /* estimate and cancel an input disturbance? */
    double p[MAX_ORDER];
    double inv_h;
    double alpha_pow;
    double u_min, u_max;
    Mat m;                /* observer recursion matrix (dim x dim) */
    double g_y[MAX_STATES]; /* measurement input vector */
    double g_u[MAX_STATES]; /* control input vector */
    double k[MAX_STATES];   /* reduced order: x^b = eta + K y */
    double z[MAX_STATES];   /* running observer state (x^ or eta) */
    double x_hat[MAX_ORDER];
    double d_hat;
    double u;
} Floor;

typedef struct {
    const char *name;
    int reduced;
    int offset_free;
} Variant;

static const Variant VARIANTS[] = {
    {"reduced", 1, 0},
    {"full", 0, 0},
    {"reduced_offset_free", 1, 1},
    {"full_offset_free", 0, 1},
};
#define N_VARIANTS (sizeof VARIANTS / sizeof VARIANTS[0])

/* Read through volatile so the compiler cannot specialise the update for order 3: the
 * Rust core does not know the order at compile time either. */
static volatile int model_order = BENCH_PLANT_ORDER;

/* ---------------------------------------------------------------- linear algebra */

static void mat_mul(int m, Mat a, Mat b, Mat out) {
    Mat t;
    int i, j, l;
    for (i = 0; i < m; i++) {
        for (j = 0; j < m; j++) {
            double s = 0.0;
            for (l = 0; l < m; l++) {
                s += a[i][l] * b[l][j];
            }
            t[i][j] = s;
        }
    }
    memcpy(out, t, sizeof t);
}

/* Solves o w = rhs (m x m) by Gaussian elimination with partial pivoting. */
static int solve(int m, Mat o, const double *rhs, double *w) {
    Mat a;
    double b[MAX_STATES];
    int i, j, col;
    memcpy(a, o, sizeof a);
    memcpy(b, rhs, sizeof b);
    for (col = 0; col < m; col++) {
        int piv = col;
        double best = fabs(a[col][col]);
        for (i = col + 1; i < m; i++) {
            if (fabs(a[i][col]) > best) {
                best = fabs(a[i][col]);
                piv = i;
            }
        }
        if (!(best > 1e-300)) {
            return -1;
        }
        if (piv != col) {
            double tb = b[col];
            for (j = 0; j < m; j++) {
                double t = a[col][j];
                a[col][j] = a[piv][j];
                a[piv][j] = t;
            }
            b[col] = b[piv];
            b[piv] = tb;
        }
        for (i = col + 1; i < m; i++) {
            double f = a[i][col] / a[col][col];
            for (j = col; j < m; j++) {
                a[i][j] -= f * a[col][j];
            }
            b[i] -= f * b[col];
        }
    }
    for (i = m - 1; i >= 0; i--) {
        double s = b[i];
        for (j = i + 1; j < m; j++) {
            s -= a[i][j] * w[j];
        }
        w[i] = s / a[i][i];
    }
    return 0;
}

/* Ackermann: the gain l (m entries) that puts every eigenvalue of a - l c^T at pole. */
static int place(int m, Mat a, const double *c, double pole, double *l) {
    Mat o, shifted, phi;
    double e[MAX_STATES] = {0.0};
    double w[MAX_STATES] = {0.0};
    double row[MAX_STATES], next[MAX_STATES];
    int i, j, r;
    memset(o, 0, sizeof o);
    memcpy(row, c, sizeof row);
    for (r = 0; r < m; r++) { /* o row r = c^T a^r */
        for (j = 0; j < m; j++) {
            o[r][j] = row[j];
        }
        for (j = 0; j < m; j++) {
            double s = 0.0;
            for (i = 0; i < m; i++) {
                s += row[i] * a[i][j];
            }
            next[j] = s;
        }
        memcpy(row, next, sizeof row);
    }
    e[m - 1] = 1.0;
    if (solve(m, o, e, w) != 0) {
        return -1;
    }
    memset(phi, 0, sizeof phi);
    memset(shifted, 0, sizeof shifted);
    for (i = 0; i < m; i++) {
        phi[i][i] = 1.0;
        for (j = 0; j < m; j++) {
            shifted[i][j] = a[i][j] - (i == j ? pole : 0.0);
        }
    }
    for (r = 0; r < m; r++) {
        mat_mul(m, shifted, phi, phi);
    }
    for (i = 0; i < m; i++) {
        double s = 0.0;
        for (j = 0; j < m; j++) {
            s += phi[i][j] * w[j];
        }
        l[i] = s;
    }
    return 0;
}

/* Coefficients c[1..m] of (z - p)^m = z^m + c1 z^(m-1) + ... + cm (c[0] = 1). */
static void repeated_root_poly(double p, int m, double *c) {
    int i, j;
    c[0] = 1.0;
    for (i = 1; i <= m; i++) {
        c[i] = 0.0;
    }
    for (i = 0; i < m; i++) { /* multiply by (z - p) */
        for (j = i + 1; j >= 1; j--) {
            c[j] -= p * c[j - 1];
        }
    }
}

static int close_to(const double *x, const double *y, int n, double tol) {
    int i;
    for (i = 0; i < n; i++) {
        if (fabs(x[i] - y[i]) > tol * (1.0 + fabs(y[i]))) {
            return 0;
        }
    }
    return 1;
}

/* ---------------------------------------------------------------- design */

static int floor_design(Floor *f, const double *a_coef, const double *b_coef, int n,
                        double alpha, int n1, int reduced, int offset_free, double pole,
                        double u_min, double u_max) {
    Mat a, ao;
    double b[MAX_STATES] = {0.0}, bo[MAX_STATES] = {0.0}, c[MAX_STATES] = {0.0};
    double row[MAX_STATES], next[MAX_STATES], poly[MAX_STATES + 1];
    double h = 0.0;
    int i, j, step, m;

    memset(f, 0, sizeof *f);
    memset(a, 0, sizeof a);
    memset(ao, 0, sizeof ao);
    for (i = 0; i < n; i++) {
        a[i][0] = -a_coef[i];
        if (i + 1 < n) {
            a[i][i + 1] = 1.0;
        }
        b[i] = b_coef[i];
    }
    c[0] = 1.0;

    /* The law: row = C A^i, accumulated for i < n1; then row = C A^n1 = P. */
    memcpy(row, c, sizeof row);
    for (step = 0; step < n1; step++) {
        double s = 0.0;
        for (i = 0; i < n; i++) {
            s += row[i] * b[i];
        }
        h += s;
        for (j = 0; j < n; j++) {
            double t = 0.0;
            for (i = 0; i < n; i++) {
                t += row[i] * a[i][j];
            }
            next[j] = t;
        }
        memcpy(row, next, sizeof row);
    }
    if (h == 0.0 || !isfinite(h)) {
        return -1;
    }
    f->n = n;
    f->reduced = reduced;
    f->offset_free = offset_free;
    for (i = 0; i < n; i++) {
        f->p[i] = row[i];
    }
    f->inv_h = 1.0 / h;
    f->alpha_pow = pow(alpha, n1);
    f->u_min = u_min;
    f->u_max = u_max;

    /* The observed system: the model, or the model with the input disturbance. */
    m = offset_free ? n + 1 : n;
    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            ao[i][j] = a[i][j];
        }
        bo[i] = b[i];
        if (offset_free) {
            ao[i][n] = b[i];
        }
    }
    if (offset_free) {
        ao[n][n] = 1.0;
    }

    if (!reduced) {
        double l[MAX_STATES] = {0.0};
        if (place(m, ao, c, pole, l) != 0) {
            return -1;
        }
        if (!offset_free) { /* closed form of the canonical form: L_i = c_i - a_i */
            double closed[MAX_STATES];
            repeated_root_poly(pole, n, poly);
            for (i = 0; i < n; i++) {
                closed[i] = poly[i + 1] - a_coef[i];
            }
            if (!close_to(l, closed, n, 1e-9)) {
                fprintf(stderr, "floor: Ackermann's L differs from the closed form\n");
                return -1;
            }
        }
        f->dim = m;
        for (i = 0; i < m; i++) {
            for (j = 0; j < m; j++) {
                f->m[i][j] = ao[i][j] - (j == 0 ? l[i] : 0.0);
            }
            f->g_y[i] = l[i];
            f->g_u[i] = bo[i];
        }
    } else {
        /* Partition x = [xa; xb] with xa = y. */
        int d = m - 1;
        Mat abb, fm;
        double aab[MAX_STATES] = {0.0}, aba[MAX_STATES] = {0.0}, bb[MAX_STATES] = {0.0};
        double k[MAX_STATES] = {0.0};
        double aaa = ao[0][0], ba = bo[0];
        memset(abb, 0, sizeof abb);
        for (i = 0; i < d; i++) {
            aab[i] = ao[0][i + 1];
            aba[i] = ao[i + 1][0];
            bb[i] = bo[i + 1];
            for (j = 0; j < d; j++) {
                abb[i][j] = ao[i + 1][j + 1];
            }
        }
        if (place(d, abb, aab, pole, k) != 0) {
            return -1;
        }
        if (!offset_free) { /* closed form of the canonical form: K_i = d_i */
            repeated_root_poly(pole, d, poly);
            if (!close_to(k, poly + 1, d, 1e-9)) {
                fprintf(stderr, "floor: Ackermann's K differs from the closed form\n");
                return -1;
            }
        }
        f->dim = d;
        for (i = 0; i < d; i++) {
            for (j = 0; j < d; j++) {
                fm[i][j] = abb[i][j] - k[i] * aab[j];
            }
        }
        for (i = 0; i < d; i++) {
            double s = 0.0;
            for (j = 0; j < d; j++) {
                s += fm[i][j] * k[j];
            }
            f->g_y[i] = s + aba[i] - k[i] * aaa;
            f->g_u[i] = bb[i] - k[i] * ba;
            f->k[i] = k[i];
            for (j = 0; j < d; j++) {
                f->m[i][j] = fm[i][j];
            }
        }
    }
    return 0;
}

/* ---------------------------------------------------------------- the update */

/* One control update with setpoint r and measured position y; 0 and *u_out on success,
 * -1 (nothing changed) for a non-finite input. */
static inline int floor_update(Floor *f, double r, double y, double *u_out) {
    /* Whole fixed-size arrays (zero past the dimensions) are copied back below: moves
     * of known length, no call to memcpy. */
    double x[MAX_STATES] = {0.0};
    double next[MAX_STATES] = {0.0};
    double px = 0.0, d = 0.0, raw, u;
    int i, j;
    const int dim = f->dim;
    const int n = f->n;
    if (!isfinite(r) || !isfinite(y)) {
        return -1;
    }
    if (f->reduced) {
        x[0] = y;
        for (i = 0; i < dim; i++) {
            x[i + 1] = f->z[i] + f->k[i] * y;
        }
    } else { /* z is zero past dim */
        for (i = 0; i < MAX_STATES; i++) {
            x[i] = f->z[i];
        }
    }
    if (f->offset_free) {
        d = x[n];
    }
    for (i = 0; i < n; i++) {
        px += f->p[i] * x[i];
    }
    raw = (r - (r - y) * f->alpha_pow - px) * f->inv_h - d;
    if (isnan(raw)) {
        u = f->u;
    } else {
        u = raw < f->u_min ? f->u_min : (raw > f->u_max ? f->u_max : raw);
    }
    for (i = 0; i < dim; i++) {
        double acc = f->g_y[i] * y + f->g_u[i] * u;
        for (j = 0; j < dim; j++) {
            acc += f->m[i][j] * f->z[j];
        }
        next[i] = acc;
    }
    for (i = 0; i < MAX_STATES; i++) {
        f->z[i] = next[i];
    }
    for (i = 0; i < MAX_ORDER; i++) {
        f->x_hat[i] = x[i];
    }
    f->d_hat = d;
    f->u = u;
    *u_out = u;
    return 0;
}

/* ---------------------------------------------------------------- drivers */


static void design_variant(Floor *f, const Variant *v) {
    int n = model_order;
    if (floor_design(f, BENCH_PAPER_A, BENCH_PAPER_B, n, 0.9, 8, v->reduced, v->offset_free,
                     0.5, -315.0, 315.0) != 0) {
        fprintf(stderr, "floor: design of %s failed\n", v->name);
        exit(1);
    }
}

/* ns per sample of `steps` closed-loop samples (plant + update). */
static double time_loop(Floor *f, long steps) {
    BenchPlant plant;
    double sum = 0.0, t0, t1;
    int failures = 0;
    long k;
    bench_plant_init(&plant);
    t0 = bench_now_ns();
    for (k = 0; k < steps; k++) {
        double y = bench_plant_output(&plant);
        double u = 0.0;
        failures += floor_update(f, bench_setpoint(k), y, &u);
        sum += u;
        bench_plant_advance(&plant, u);
    }
    t1 = bench_now_ns();
    if (failures != 0) {
        fprintf(stderr, "floor: %d updates refused\n", -failures);
        exit(1);
    }
    bench_sink = sum;
    return (t1 - t0) / (double)steps;
}


/* ns per update with the sawtooth position of core/benches/update.rs. */
static double time_sawtooth(Floor *f, long steps) {
    double sum = 0.0, position = 0.0, t0, t1;
    int failures = 0;
    long k;
    t0 = bench_now_ns();
    for (k = 0; k < steps; k++) {
        double u = 0.0;
        position += 0.37;
        if (position >= 100.0) {
            position -= 100.0;
        }
        failures += floor_update(f, 100.0, position, &u);
        sum += u;
    }
    t1 = bench_now_ns();
    if (failures != 0) {
        fprintf(stderr, "floor: %d updates refused\n", -failures);
        exit(1);
    }
    bench_sink = sum;
    return (t1 - t0) / (double)steps;
}

static void trace(long steps) {
    size_t v;
    for (v = 0; v < N_VARIANTS; v++) {
        Floor f;
        BenchPlant plant;
        long k;
        design_variant(&f, &VARIANTS[v]);
        bench_plant_init(&plant);
        for (k = 0; k < steps; k++) {
            double y = bench_plant_output(&plant);
            double u = 0.0;
            if (floor_update(&f, bench_setpoint(k), y, &u) != 0) {
                fprintf(stderr, "floor: update refused\n");
                exit(1);
            }
            printf("%s %ld %.17g\n", VARIANTS[v].name, k, u);
            bench_plant_advance(&plant, u);
        }
    }
}

#define MAX_BATCHES 101

int main(int argc, char **argv) {
    long steps = 0;
    int batches = 15, do_trace = 0, i, b;
    size_t v;
    const char *only = NULL;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--trace") == 0) {
            do_trace = 1;
        } else if (strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
            only = argv[++i];
        } else if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
            steps = strtol(argv[++i], NULL, 10);
        } else if (strcmp(argv[i], "--batches") == 0 && i + 1 < argc) {
            batches = (int)strtol(argv[++i], NULL, 10);
        } else {
            fprintf(stderr, "usage: %s [--trace] [--steps N] [--batches B] [--only VARIANT]\n",
                    argv[0]);
            return 2;
        }
    }
    if (do_trace) {
        trace(steps > 0 ? steps : 2000);
        return 0;
    }
    if (steps <= 0) {
        steps = 1000000;
    }
    /* --only: one untimed-in-effect run of `steps` sawtooth updates of one variant, for
     * counting instructions (tests/c/instructions.sh). */
    if (only != NULL) {
        for (v = 0; v < N_VARIANTS; v++) {
            if (strcmp(VARIANTS[v].name, only) == 0) {
                Floor f;
                design_variant(&f, &VARIANTS[v]);
                printf("%.3f\n", time_sawtooth(&f, steps));
                return 0;
            }
        }
        fprintf(stderr, "floor: unknown variant %s\n", only);
        return 2;
    }
    if (batches < 1 || batches > MAX_BATCHES) {
        fprintf(stderr, "floor: --batches must be 1 .. %d\n", MAX_BATCHES);
        return 2;
    }
    {
        static double loop_ns[N_VARIANTS][MAX_BATCHES], saw_ns[N_VARIANTS][MAX_BATCHES];
        static double plant_ns[MAX_BATCHES], diff_ns[N_VARIANTS][MAX_BATCHES];
        Floor floors[N_VARIANTS];
        for (v = 0; v < N_VARIANTS; v++) {
            design_variant(&floors[v], &VARIANTS[v]);
        }
        /* warm-up */
        bench_time_plant(steps / 10 + 1);
        for (v = 0; v < N_VARIANTS; v++) {
            time_loop(&floors[v], steps / 10 + 1);
            time_sawtooth(&floors[v], steps / 10 + 1);
        }
        for (b = 0; b < batches; b++) {
            plant_ns[b] = bench_time_plant(steps);
            for (v = 0; v < N_VARIANTS; v++) {
                loop_ns[v][b] = time_loop(&floors[v], steps);
                saw_ns[v][b] = time_sawtooth(&floors[v], steps);
                diff_ns[v][b] = loop_ns[v][b] - plant_ns[b];
            }
        }
        {
            double plant = bench_median(plant_ns, (size_t)batches);
            for (v = 0; v < N_VARIANTS; v++) {
                printf("{\"variant\": \"%s\", \"loop_minus_plant_ns\": %.4f, \"loop_ns\": %.4f, "
                       "\"plant_ns\": %.4f, \"sawtooth_ns\": %.4f, \"steps\": %ld, "
                       "\"batches\": %d}\n",
                       VARIANTS[v].name, bench_median(diff_ns[v], (size_t)batches),
                       bench_median(loop_ns[v], (size_t)batches), plant,
                       bench_median(saw_ns[v], (size_t)batches), steps, batches);
            }
        }
    }
    return 0;
}
