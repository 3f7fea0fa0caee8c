// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/clmm.py
// template: kernels.h.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:584eecbce2c1f7492be92826dc3af1ecbffc2e26720f429d92f7a60f85385615
// content:  sha256:86f576a9729843a1ea0eed6cc4cf52d2e0ad0034db1c5e33a1b99fca8e0d44c3
/* Car-like (tricycle) mobile manipulator (CLMM), paper 001: C99 kernels (declarations).
 *
 * Calling convention (the C side of docs/kernels.md):
 *   - double precision; no allocation; the caller provides every output array;
 *   - arguments in the order of the kernel's `args` (see <kernel>_meta()), each a pointer to
 *     the entries of that vector, e.g. q[CLMM_NQ]; the parameter vector p is last, ordered
 *     as in manifest.json (m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, r, d0);
 *   - outputs are written to `out`, matrices row-major;
 *   - <model>_<kernel>(args..., out): one state;
 *     <model>_<kernel>_packed(in, out): one state, the arguments concatenated in one buffer;
 *     <model>_<kernel>_batch(n, arg, arg_stride, ..., out): n states, state i of an argument
 *     at arg + i * arg_stride (in doubles; 0 broadcasts one vector), out of shape
 *     (n, out_size); vectorized across states (multiversioned where GNU ifunc exists).
 *   - clmm_rk4_forward_dynamics*: fixed-step RK4 of x = [q, eta] with tau held per step.
 */
#ifndef NHGEN_CLMM_KERNELS_H
#define NHGEN_CLMM_KERNELS_H

#include <stddef.h>

#ifdef __cplusplus
#ifndef restrict
#define restrict __restrict
#endif
extern "C" {
#endif

/* Sizes */
#define CLMM_NQ 5
#define CLMM_NETA 4
#define CLMM_NTAU 4
#define CLMM_NP 13
#define CLMM_NX (CLMM_NQ + CLMM_NETA)
#define CLMM_N_KERNELS 23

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

const nhgen_model_meta *clmm_model_meta(void);
/* Kernel i (0 <= i < CLMM_N_KERNELS) in the order of KERNELS in kernels.py; NULL past the end. */
const nhgen_kernel_meta *clmm_kernel_meta(size_t i);

/* mass matrix M(q). Args: q[5], p[13]; out[25] (5 x 5, row-major). */
void clmm_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void clmm_mass_matrix_packed(const double *restrict in, double *restrict out);
void clmm_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_mass_matrix_meta(void);

/* velocity terms V(q, q') (Christoffel form). Args: q[5], qd[5], p[13]; out[5]. */
void clmm_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void clmm_bias_packed(const double *restrict in, double *restrict out);
void clmm_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_bias_meta(void);

/* input matrix E(q). Args: q[5], p[13]; out[20] (5 x 4, row-major). */
void clmm_input_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void clmm_input_matrix_packed(const double *restrict in, double *restrict out);
void clmm_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_input_matrix_meta(void);

/* constraint matrix A(q). Args: q[5], p[13]; out[5] (1 x 5, row-major). */
void clmm_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void clmm_constraint_matrix_packed(const double *restrict in, double *restrict out);
void clmm_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_constraint_matrix_meta(void);

/* constraint residual A(q) q'. Args: q[5], qd[5], p[13]; out[1]. */
void clmm_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void clmm_constraint_residual_packed(const double *restrict in, double *restrict out);
void clmm_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_constraint_residual_meta(void);

/* null-space basis S(q), q' = S eta. Args: q[5], p[13]; out[20] (5 x 4, row-major). */
void clmm_null_space(const double *restrict q, const double *restrict p, double *restrict out);
void clmm_null_space_packed(const double *restrict in, double *restrict out);
void clmm_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_null_space_meta(void);

/* reduced mass matrix S^T M S. Args: q[5], p[13]; out[16] (4 x 4, row-major). */
void clmm_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void clmm_reduced_mass_matrix_packed(const double *restrict in, double *restrict out);
void clmm_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_reduced_mass_matrix_meta(void);

/* reduced velocity terms S^T M S' eta + S^T V. Args: q[5], eta[4], p[13]; out[4]. */
void clmm_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_reduced_bias_packed(const double *restrict in, double *restrict out);
void clmm_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_reduced_bias_meta(void);

/* kinetic energy 1/2 eta^T S^T M S eta. Args: q[5], eta[4], p[13]; out[1]. */
void clmm_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_kinetic_energy_packed(const double *restrict in, double *restrict out);
void clmm_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_kinetic_energy_meta(void);

/* [q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]. Args: q[5], eta[4], tau[4], p[13]; out[9]. */
void clmm_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out);
void clmm_forward_dynamics_packed(const double *restrict in, double *restrict out);
void clmm_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_forward_dynamics_meta(void);

/* tau = S^T M S u + V' (paper 000 eq. 12). Args: q[5], eta[4], u[4], p[13]; out[4]. */
void clmm_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out);
void clmm_linearizing_torque_packed(const double *restrict in, double *restrict out);
void clmm_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_linearizing_torque_meta(void);

/* the model's observables and points (manifest observables), one flat vector. Args: q[5], eta[4], p[13]; out[19]. */
void clmm_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_observables_packed(const double *restrict in, double *restrict out);
void clmm_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_observables_meta(void);

/* platform map $[\dot x_F, \dot y_F] = R(\phi)\,[u_1, u_2]$: outputs and derivatives below r. Args: q[5], eta[4], p[13]; out[4]. */
void clmm_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_platform_output_packed(const double *restrict in, double *restrict out);
void clmm_platform_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_platform_output_meta(void);

/* decoupling matrix Phi (platform). Args: q[5], eta[4], p[13]; out[4] (2 x 2, row-major). */
void clmm_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_platform_decoupling_packed(const double *restrict in, double *restrict out);
void clmm_platform_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_platform_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (platform). Args: q[5], eta[4], p[13]; out[2]. */
void clmm_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_platform_drift_packed(const double *restrict in, double *restrict out);
void clmm_platform_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_platform_drift_meta(void);

/* det Phi (platform). Args: q[5], eta[4], p[13]; out[1]. */
void clmm_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_platform_det_decoupling_packed(const double *restrict in, double *restrict out);
void clmm_platform_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_platform_det_decoupling_meta(void);

/* mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r. Args: q[5], eta[4], p[13]; out[8]. */
void clmm_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_task_output_packed(const double *restrict in, double *restrict out);
void clmm_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_task_output_meta(void);

/* decoupling matrix Phi (task). Args: q[5], eta[4], p[13]; out[16] (4 x 4, row-major). */
void clmm_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_task_decoupling_packed(const double *restrict in, double *restrict out);
void clmm_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_task_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (task). Args: q[5], eta[4], p[13]; out[4]. */
void clmm_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_task_drift_packed(const double *restrict in, double *restrict out);
void clmm_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_task_drift_meta(void);

/* det Phi (task). Args: q[5], eta[4], p[13]; out[1]. */
void clmm_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_task_det_decoupling_packed(const double *restrict in, double *restrict out);
void clmm_task_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_task_det_decoupling_meta(void);

/* factors of det Phi (task), ordered as the manifest's singular_set. Args: q[5], eta[4], p[13]; out[3]. */
void clmm_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_task_det_factors_packed(const double *restrict in, double *restrict out);
void clmm_task_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_task_det_factors_meta(void);

/* Jacobian of the det Phi factors (task) with respect to q. Args: q[5], eta[4], p[13]; out[15] (3 x 5, row-major). */
void clmm_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void clmm_task_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void clmm_task_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_task_det_factors_D_q_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task). Args: q[5], eta[4], v[4], p[13]; out[4]. */
void clmm_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out);
void clmm_task_linearizing_torque_packed(const double *restrict in, double *restrict out);
void clmm_task_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *clmm_task_linearizing_torque_meta(void);

/* RK4 of x = [q, eta] from (q, eta) over nsteps steps of dt, tau of step k at
   tau + k * tau_step_stride (0: one tau held throughout); writes the state after each step,
   out[nsteps][CLMM_NX]; stops at the first non-finite state and returns the number of
   steps written. */
size_t clmm_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out);
/* The same for n states: x0 (n, CLMM_NX) with stride x0_stride, tau of state i and step k
   at tau + i * tau_stride + k * tau_step_stride, p with stride p_stride; writes x_final
   (n, CLMM_NX) and, unless traj is NULL, traj (n, nsteps, CLMM_NX). */
void clmm_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj);
/* nhgen-cdef-end */

#ifdef __cplusplus
}
#endif

#endif /* NHGEN_CLMM_KERNELS_H */
