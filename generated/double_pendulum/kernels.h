// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/double_pendulum.py
// template: kernels.h.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:454b3e5b87829c2a4d638ebecf5c1db323d838da7266c2557bdee74c7daf8705
// content:  sha256:b086a567b71f3135bf07de99d1846f0d4099b69558d6918b3014a679fc745cfc
/* Double pendulum (example-robot-data URDF): C99 kernels (declarations).
 *
 * Calling convention (the C side of docs/kernels.md):
 *   - double precision; no allocation; the caller provides every output array;
 *   - arguments in the order of the kernel's `args` (see <kernel>_meta()), each a pointer to
 *     the entries of that vector, e.g. q[DOUBLE_PENDULUM_NQ]; the parameter vector p is last, ordered
 *     as in manifest.json (g);
 *   - outputs are written to `out`, matrices row-major;
 *   - <model>_<kernel>(args..., out): one state;
 *     <model>_<kernel>_packed(in, out): one state, the arguments concatenated in one buffer;
 *     <model>_<kernel>_batch(n, arg, arg_stride, ..., out): n states, state i of an argument
 *     at arg + i * arg_stride (in doubles; 0 broadcasts one vector), out of shape
 *     (n, out_size); vectorized across states (multiversioned where GNU ifunc exists).
 *   - double_pendulum_rk4_forward_dynamics*: fixed-step RK4 of x = [q, eta] with tau held per step.
 */
#ifndef NHGEN_DOUBLE_PENDULUM_KERNELS_H
#define NHGEN_DOUBLE_PENDULUM_KERNELS_H

#include <stddef.h>

#ifdef __cplusplus
#ifndef restrict
#define restrict __restrict
#endif
extern "C" {
#endif

/* Sizes */
#define DOUBLE_PENDULUM_NQ 2
#define DOUBLE_PENDULUM_NETA 2
#define DOUBLE_PENDULUM_NTAU 2
#define DOUBLE_PENDULUM_NP 1
#define DOUBLE_PENDULUM_NX (DOUBLE_PENDULUM_NQ + DOUBLE_PENDULUM_NETA)
#define DOUBLE_PENDULUM_N_KERNELS 13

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

const nhgen_model_meta *double_pendulum_model_meta(void);
/* Kernel i (0 <= i < DOUBLE_PENDULUM_N_KERNELS) in the order of KERNELS in kernels.py; NULL past the end. */
const nhgen_kernel_meta *double_pendulum_kernel_meta(size_t i);

/* mass matrix M(q). Args: q[2], p[1]; out[4] (2 x 2, row-major). */
void double_pendulum_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_mass_matrix_packed(const double *restrict in, double *restrict out);
void double_pendulum_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_mass_matrix_meta(void);

/* velocity terms V(q, q') (Christoffel form). Args: q[2], qd[2], p[1]; out[2]. */
void double_pendulum_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void double_pendulum_bias_packed(const double *restrict in, double *restrict out);
void double_pendulum_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_bias_meta(void);

/* input matrix E(q). Args: q[2], p[1]; out[4] (2 x 2, row-major). */
void double_pendulum_input_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_input_matrix_packed(const double *restrict in, double *restrict out);
void double_pendulum_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_input_matrix_meta(void);

/* null-space basis S(q), q' = S eta. Args: q[2], p[1]; out[4] (2 x 2, row-major). */
void double_pendulum_null_space(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_null_space_packed(const double *restrict in, double *restrict out);
void double_pendulum_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_null_space_meta(void);

/* reduced mass matrix S^T M S. Args: q[2], p[1]; out[4] (2 x 2, row-major). */
void double_pendulum_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_reduced_mass_matrix_packed(const double *restrict in, double *restrict out);
void double_pendulum_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_reduced_mass_matrix_meta(void);

/* reduced velocity terms S^T M S' eta + S^T V. Args: q[2], eta[2], p[1]; out[2]. */
void double_pendulum_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void double_pendulum_reduced_bias_packed(const double *restrict in, double *restrict out);
void double_pendulum_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_reduced_bias_meta(void);

/* kinetic energy 1/2 eta^T S^T M S eta. Args: q[2], eta[2], p[1]; out[1]. */
void double_pendulum_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void double_pendulum_kinetic_energy_packed(const double *restrict in, double *restrict out);
void double_pendulum_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_kinetic_energy_meta(void);

/* [q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]. Args: q[2], eta[2], tau[2], p[1]; out[4]. */
void double_pendulum_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out);
void double_pendulum_forward_dynamics_packed(const double *restrict in, double *restrict out);
void double_pendulum_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_forward_dynamics_meta(void);

/* tau = S^T M S u + V' + G'. Args: q[2], eta[2], u[2], p[1]; out[2]. */
void double_pendulum_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out);
void double_pendulum_linearizing_torque_packed(const double *restrict in, double *restrict out);
void double_pendulum_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_linearizing_torque_meta(void);

/* potential energy U(q) = -sum m g . p. Args: q[2], p[1]; out[1]. */
void double_pendulum_potential_energy(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_potential_energy_packed(const double *restrict in, double *restrict out);
void double_pendulum_potential_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_potential_energy_meta(void);

/* generalized gravity forces G(q) = dU/dq. Args: q[2], p[1]; out[2]. */
void double_pendulum_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_gravity_packed(const double *restrict in, double *restrict out);
void double_pendulum_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_gravity_meta(void);

/* reduced gravity forces G' = S^T G. Args: q[2], p[1]; out[2]. */
void double_pendulum_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_reduced_gravity_packed(const double *restrict in, double *restrict out);
void double_pendulum_reduced_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_reduced_gravity_meta(void);

/* posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks). Args: q[2], p[1]; out[12]. */
void double_pendulum_posture_links(const double *restrict q, const double *restrict p, double *restrict out);
void double_pendulum_posture_links_packed(const double *restrict in, double *restrict out);
void double_pendulum_posture_links_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *double_pendulum_posture_links_meta(void);

/* RK4 of x = [q, eta] from (q, eta) over nsteps steps of dt, tau of step k at
   tau + k * tau_step_stride (0: one tau held throughout); writes the state after each step,
   out[nsteps][DOUBLE_PENDULUM_NX]; stops at the first non-finite state and returns the number of
   steps written. */
size_t double_pendulum_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out);
/* The same for n states: x0 (n, DOUBLE_PENDULUM_NX) with stride x0_stride, tau of state i and step k
   at tau + i * tau_stride + k * tau_step_stride, p with stride p_stride; writes x_final
   (n, DOUBLE_PENDULUM_NX) and, unless traj is NULL, traj (n, nsteps, DOUBLE_PENDULUM_NX). */
void double_pendulum_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj);
/* nhgen-cdef-end */

#ifdef __cplusplus
}
#endif

#endif /* NHGEN_DOUBLE_PENDULUM_KERNELS_H */
