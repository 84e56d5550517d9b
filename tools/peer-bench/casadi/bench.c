/* CasADi side of the peer benchmark: times the C that generate.py wrote.
 *
 *   casadi_bench INPUTS.txt RESULTS.json TIMINGS.json [MEASURE_MS]
 *
 * Same input file, output formats and timing method as ../pinocchio/bench.cpp:
 * cycling through the samples, batches of ~2 ms after 300 ms of warm-up, the
 * median of the per-call means of the batches. Work arrays are allocated once.
 * PEER_BENCH_ONLY=name,name,... times only those functions (results: all).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "casadi_gen.h"

typedef int (*fun_t)(const casadi_real **, casadi_real **, casadi_int *, casadi_real *, int);
typedef int (*work_t)(casadi_int *, casadi_int *, casadi_int *, casadi_int *);

static volatile double sink;

struct Fn {
  const char *name;
  fun_t f;
  work_t work;
  int n_in;   /* inputs used: q, then qd, then qdd or tau */
  int third;  /* 0: qdd, 1: tau */
  int out_len[3];
  casadi_int *iw;
  casadi_real *w;
};

static double now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static void put(FILE *o, const double *v, int len) {
  fputc('[', o);
  for (int i = 0; i < len; i++) fprintf(o, "%s%.17g", i ? "," : "", v[i]);
  fputc(']', o);
}

int main(int argc, char **argv) {
  if (argc < 4) {
    fprintf(stderr, "usage: casadi_bench INPUTS.txt RESULTS.json TIMINGS.json [MEASURE_MS]\n");
    return 2;
  }
  double measure_ms = argc > 4 ? atof(argv[4]) : 1500.0;
  FILE *in = fopen(argv[1], "r");
  if (!in) { fprintf(stderr, "error: cannot read %s\n", argv[1]); return 2; }
  int count, n;
  char ee[256];
  if (fscanf(in, "%d %d %255s", &count, &n, ee) != 3) { fprintf(stderr, "error: bad header\n"); return 2; }
  char (*names)[256] = malloc(sizeof(*names) * n);
  for (int i = 0; i < n; i++) if (fscanf(in, "%255s", names[i]) != 1) return 2;
  double *data = malloc(sizeof(double) * count * 4 * n);
  for (int i = 0; i < count * 4 * n; i++) {
    char tok[64];
    if (fscanf(in, "%63s", tok) != 1) { fprintf(stderr, "error: truncated inputs\n"); return 2; }
    data[i] = strtod(tok, NULL);
  }
  fclose(in);
#define Q(k) (data + ((k) * 4 + 0) * n)
#define QD(k) (data + ((k) * 4 + 1) * n)
#define QDD(k) (data + ((k) * 4 + 2) * n)
#define TAU(k) (data + ((k) * 4 + 3) * n)

  struct Fn fns[] = {
    {"fk", fk, fk_work, 1, 0, {3, 9, 0}},
    {"jacobian", jacobian, jacobian_work, 1, 0, {6 * n, 0, 0}},
    {"fk_jacobian", fk_jacobian, fk_jacobian_work, 1, 0, {3, 9, 6 * n}},
    {"jdot_qd", jdot_qd, jdot_qd_work, 2, 0, {6, 0, 0}},
    {"mass_matrix", mass_matrix, mass_matrix_work, 1, 0, {n * n, 0, 0}},
    {"coriolis", coriolis, coriolis_work, 2, 0, {n * n, 0, 0}},
    {"gravity", gravity, gravity_work, 1, 0, {n, 0, 0}},
    {"inverse_dynamics", inverse_dynamics, inverse_dynamics_work, 3, 0, {n, 0, 0}},
    {"nonlinear_effects", nonlinear_effects, nonlinear_effects_work, 2, 0, {n, 0, 0}},
    {"forward_dynamics", forward_dynamics, forward_dynamics_work, 3, 1, {n, 0, 0}},
    {"gravity_derivatives", gravity_derivatives, gravity_derivatives_work, 1, 0, {n * n, 0, 0}},
    {"inverse_dynamics_derivatives", inverse_dynamics_derivatives, inverse_dynamics_derivatives_work,
     3, 0, {n * n, n * n, 0}},
    {"inverse_mass_matrix", inverse_mass_matrix, inverse_mass_matrix_work, 1, 0, {n * n, 0, 0}},
    {"forward_dynamics_derivatives", forward_dynamics_derivatives, forward_dynamics_derivatives_work,
     3, 1, {n * n, n * n, n * n}},
  };
  const int nf = sizeof fns / sizeof fns[0];
  double out[3][512];
  casadi_real *res[3] = {out[0], out[1], out[2]};
  for (int f = 0; f < nf; f++) {
    casadi_int sz_arg, sz_res, sz_iw, sz_w;
    fns[f].work(&sz_arg, &sz_res, &sz_iw, &sz_w);
    fns[f].iw = malloc(sizeof(casadi_int) * (sz_iw + 1));
    fns[f].w = malloc(sizeof(casadi_real) * (sz_w + 1));
  }
#define CALL(fn, k)                                                              \
  do {                                                                           \
    const casadi_real *arg[3] = {Q(k), QD(k), (fn)->third ? TAU(k) : QDD(k)};   \
    (fn)->f(arg, res, (fn)->iw, (fn)->w, 0);                                     \
  } while (0)

  /* results, kinodyn order (generate.py already maps it) */
  FILE *o = fopen(argv[2], "w");
  fprintf(o, "{\"joint_names\":[");
  for (int i = 0; i < n; i++) fprintf(o, "%s\"%s\"", i ? "," : "", names[i]);
  fprintf(o, "],\"samples\":[");
  const char *keys[] = {"ee_pos", "ee_rot", "jacobian", "jdot_qd", "H", "C", "g", "tau", "nle", "fd_qdd",
                        "dg_dq", "dtau_dq", "dtau_dqd", "Minv", "dqdd_dq", "dqdd_dqd", "dqdd_dtau"};
  /* function of each key, and which of its outputs */
  const int which[] = {0, 0, 1, 3, 4, 5, 6, 7, 8, 9, 10, 11, 11, 12, 13, 13, 13};
  const int slot[] = {0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 2};
  const int n_keys = sizeof keys / sizeof keys[0];
  for (int k = 0; k < count; k++) {
    fprintf(o, "%s{", k ? "," : "");
    for (int e = 0; e < n_keys; e++) {
      struct Fn *fn = &fns[which[e]];
      CALL(fn, k);
      fprintf(o, "%s\"%s\":", e ? "," : "", keys[e]);
      put(o, out[slot[e]], fn->out_len[slot[e]]);
    }
    fprintf(o, "}");
  }
  fprintf(o, "]}\n");
  fclose(o);

  if (strcmp(argv[3], "-") == 0) return 0; /* results only */
  o = fopen(argv[3], "w");
  fprintf(o, "{");
  const char *only = getenv("PEER_BENCH_ONLY");
  int written = 0;
  for (int f = 0; f < nf; f++) {
    struct Fn *fn = &fns[f];
    if (only && *only) {
      char key[300];
      snprintf(key, sizeof key, ",%s,", fn->name);
      size_t len = strlen(only) + 3;
      char *list = malloc(len);
      snprintf(list, len, ",%s,", only);
      int wanted = strstr(list, key) != NULL;
      free(list);
      if (!wanted) continue;
    }
    int k = 0;
    long batch = 16;
    for (;;) {
      double t0 = now_ns();
      for (long c = 0; c < batch; c++) { k = (k + 1) % count; CALL(fn, k); sink = sink + out[0][0]; }
      if (now_ns() - t0 > 2e6) break;
      batch *= 2;
    }
    double warm_end = now_ns() + 300e6;
    while (now_ns() < warm_end)
      for (long c = 0; c < batch; c++) { k = (k + 1) % count; CALL(fn, k); sink = sink + out[0][0]; }
    int cap = 100000, m = 0;
    double *per_call = malloc(sizeof(double) * cap);
    double end = now_ns() + measure_ms * 1e6;
    while ((now_ns() < end || m < 20) && m < cap) {
      double t0 = now_ns();
      for (long c = 0; c < batch; c++) { k = (k + 1) % count; CALL(fn, k); sink = sink + out[0][0]; }
      per_call[m++] = (now_ns() - t0) / batch;
    }
    qsort(per_call, m, sizeof(double), cmp);
    fprintf(o, "%s\"%s\":{\"median_ns\":%g,\"min_ns\":%g,\"batches\":%d,\"calls_per_batch\":%ld}",
            written++ ? "," : "", fn->name, per_call[m / 2], per_call[0], m, batch);
    fprintf(stderr, "  %-28s %10.1f ns\n", fn->name, per_call[m / 2]);
    free(per_call);
  }
  fprintf(o, "}\n");
  fclose(o);
  return 0;
}
