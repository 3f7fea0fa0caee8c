// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/rolling_disc.py
// template: kernels.h.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:a5796e793c6ee051b776586323c2c39c5dfc77deac99f1655147e4a2f329626c
// content:  sha256:e14eea027b8dba9248bb5c733fd3d3d90a568fc2e01d9256601f868db6073c7d
/* Thin disc rolling without slipping on a plane: C99 kernels (declarations).
 *
 * Calling convention (the C side of docs/kernels.md):
 *   - double precision; no allocation; the caller provides every output array;
 *   - arguments in the order of the kernel's `args` (see <kernel>_meta()), each a pointer to
 *     the entries of that vector, e.g. q[ROLLING_DISC_NQ]; the parameter vector p is last, ordered
 *     as in manifest.json (m, r, g);
 *   - outputs are written to `out`, matrices row-major;
 *   - <model>_<kernel>(args..., out): one state;
 *     <model>_<kernel>_packed(in, out): one state, the arguments concatenated in one buffer;
 *     <model>_<kernel>_batch(n, arg, arg_stride, ..., out): n states, state i of an argument
 *     at arg + i * arg_stride (in doubles; 0 broadcasts one vector), out of shape
 *     (n, out_size); vectorized across states (multiversioned where GNU ifunc exists).
 *   - rolling_disc_rk4_forward_dynamics*: fixed-step RK4 of x = [q, eta] with tau held per step.
 */
#ifndef NHGEN_ROLLING_DISC_KERNELS_H
#define NHGEN_ROLLING_DISC_KERNELS_H

#include <stddef.h>

#ifdef __cplusplus
#ifndef restrict
#define restrict __restrict
#endif
extern "C" {
#endif

/* Sizes */
#define ROLLING_DISC_NQ 5
#define ROLLING_DISC_NETA 3
#define ROLLING_DISC_NTAU 3
#define ROLLING_DISC_NP 3
#define ROLLING_DISC_NX (ROLLING_DISC_NQ + ROLLING_DISC_NETA)
#define ROLLING_DISC_N_KERNELS 15

/* nhgen-cdef-begin: the declarations below are also the cffi cdef (no preprocessor lines
   between the markers other than the include guards of the shared types). */
#ifndef NHGEN_KERNEL_META_DEFINED
#define NHGEN_KERNEL_META_DEFINED
/* Metadata of one kernel argument. */
typedef struct nhgen_arg_meta {
    const char *name;    /* argument name, e.g. "q" */
    int size;            /* number of entries */
    const char *entries; /* entry names in order, comma-separated */
    const char *meaning;
} nhgen_arg_meta;

/* Metadata of one kernel (cf. Drake common/symbolic/codegen.h). */
typedef struct nhgen_kernel_meta {
    const char *name;
    const char *meaning;
    int n_args;
    const nhgen_arg_meta *args;
    int ndim;      /* 0 scalar, 1 vector, 2 matrix (the NumPy result's trailing axes) */
    int shape[2];  /* rows, cols of the output (a vector has cols = 1, a scalar 1 x 1) */
    int out_size;  /* doubles written per state */
    int ops;       /* operation count after CSE */
} nhgen_kernel_meta;

/* Metadata of a model: sizes, comma-separated names, default parameters. */
typedef struct nhgen_model_meta {
    const char *name;
    int nq, neta, ntau, np, n_kernels;
    const char *coordinates;
    const char *speeds;
    const char *inputs;
    const char *params;
    const double *defaults;
} nhgen_model_meta;
#endif

const nhgen_model_meta *rolling_disc_model_meta(void);
/* Kernel i (0 <= i < ROLLING_DISC_N_KERNELS) in the order of KERNELS in kernels.py; NULL past the end. */
const nhgen_kernel_meta *rolling_disc_kernel_meta(size_t i);

/* mass matrix M(q). Args: q[5], p[3]; out[25] (5 x 5, row-major). */
void rolling_disc_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_mass_matrix_packed(const double *restrict in, double *restrict out);
void rolling_disc_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_mass_matrix_meta(void);

/* velocity terms V(q, q') (Christoffel form). Args: q[5], qd[5], p[3]; out[5]. */
void rolling_disc_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void rolling_disc_bias_packed(const double *restrict in, double *restrict out);
void rolling_disc_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_bias_meta(void);

/* input matrix E(q). Args: q[5], p[3]; out[15] (5 x 3, row-major). */
void rolling_disc_input_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_input_matrix_packed(const double *restrict in, double *restrict out);
void rolling_disc_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_input_matrix_meta(void);

/* constraint matrix A(q). Args: q[5], p[3]; out[10] (2 x 5, row-major). */
void rolling_disc_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_constraint_matrix_packed(const double *restrict in, double *restrict out);
void rolling_disc_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_constraint_matrix_meta(void);

/* constraint residual A(q) q'. Args: q[5], qd[5], p[3]; out[2]. */
void rolling_disc_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void rolling_disc_constraint_residual_packed(const double *restrict in, double *restrict out);
void rolling_disc_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_constraint_residual_meta(void);

/* null-space basis S(q), q' = S eta. Args: q[5], p[3]; out[15] (5 x 3, row-major). */
void rolling_disc_null_space(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_null_space_packed(const double *restrict in, double *restrict out);
void rolling_disc_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_null_space_meta(void);

/* reduced mass matrix S^T M S. Args: q[5], p[3]; out[9] (3 x 3, row-major). */
void rolling_disc_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_reduced_mass_matrix_packed(const double *restrict in, double *restrict out);
void rolling_disc_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_reduced_mass_matrix_meta(void);

/* reduced velocity terms S^T M S' eta + S^T V. Args: q[5], eta[3], p[3]; out[3]. */
void rolling_disc_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void rolling_disc_reduced_bias_packed(const double *restrict in, double *restrict out);
void rolling_disc_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_reduced_bias_meta(void);

/* kinetic energy 1/2 eta^T S^T M S eta. Args: q[5], eta[3], p[3]; out[1]. */
void rolling_disc_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void rolling_disc_kinetic_energy_packed(const double *restrict in, double *restrict out);
void rolling_disc_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_kinetic_energy_meta(void);

/* [q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]. Args: q[5], eta[3], tau[3], p[3]; out[8]. */
void rolling_disc_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out);
void rolling_disc_forward_dynamics_packed(const double *restrict in, double *restrict out);
void rolling_disc_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_forward_dynamics_meta(void);

/* tau = S^T M S u + V' + G'. Args: q[5], eta[3], u[3], p[3]; out[3]. */
void rolling_disc_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out);
void rolling_disc_linearizing_torque_packed(const double *restrict in, double *restrict out);
void rolling_disc_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_linearizing_torque_meta(void);

/* potential energy U(q) = -sum m g . p. Args: q[5], p[3]; out[1]. */
void rolling_disc_potential_energy(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_potential_energy_packed(const double *restrict in, double *restrict out);
void rolling_disc_potential_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_potential_energy_meta(void);

/* generalized gravity forces G(q) = dU/dq. Args: q[5], p[3]; out[5]. */
void rolling_disc_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_gravity_packed(const double *restrict in, double *restrict out);
void rolling_disc_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_gravity_meta(void);

/* reduced gravity forces G' = S^T G. Args: q[5], p[3]; out[3]. */
void rolling_disc_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void rolling_disc_reduced_gravity_packed(const double *restrict in, double *restrict out);
void rolling_disc_reduced_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_reduced_gravity_meta(void);

/* the model's observables and points (manifest observables), one flat vector. Args: q[5], eta[3], p[3]; out[4]. */
void rolling_disc_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void rolling_disc_observables_packed(const double *restrict in, double *restrict out);
void rolling_disc_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *rolling_disc_observables_meta(void);

/* RK4 of x = [q, eta] from (q, eta) over nsteps steps of dt, tau of step k at
   tau + k * tau_step_stride (0: one tau held throughout); writes the state after each step,
   out[nsteps][ROLLING_DISC_NX]; stops at the first non-finite state and returns the number of
   steps written. */
size_t rolling_disc_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out);
/* The same for n states: x0 (n, ROLLING_DISC_NX) with stride x0_stride, tau of state i and step k
   at tau + i * tau_stride + k * tau_step_stride, p with stride p_stride; writes x_final
   (n, ROLLING_DISC_NX) and, unless traj is NULL, traj (n, nsteps, ROLLING_DISC_NX). */
void rolling_disc_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj);
/* nhgen-cdef-end */

#ifdef __cplusplus
}
#endif

#endif /* NHGEN_ROLLING_DISC_KERNELS_H */
