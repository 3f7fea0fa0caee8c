// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/ddmm.py
// template: kernels.h.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:f5734392a366b7e05d33175087123fce42452d00b9baf3b07919cf4d8910c573
// content:  sha256:189f96f3417ea4b95c47f228ecff6f278c8d9a0c3e4c7b6d26e5ba77c9dfd572
/* Differential-drive mobile manipulator (DDMM), paper 001: C99 kernels (declarations).
 *
 * Calling convention (the C side of docs/kernels.md):
 *   - double precision; no allocation; the caller provides every output array;
 *   - arguments in the order of the kernel's `args` (see <kernel>_meta()), each a pointer to
 *     the entries of that vector, e.g. q[DDMM_NQ]; the parameter vector p is last, ordered
 *     as in manifest.json (m0, J0, m1, J1, m2, J2, l1, l2, lc1, lc2, l, b, r, d0);
 *   - outputs are written to `out`, matrices row-major;
 *   - <model>_<kernel>(args..., out): one state;
 *     <model>_<kernel>_packed(in, out): one state, the arguments concatenated in one buffer;
 *     <model>_<kernel>_batch(n, arg, arg_stride, ..., out): n states, state i of an argument
 *     at arg + i * arg_stride (in doubles; 0 broadcasts one vector), out of shape
 *     (n, out_size); vectorized across states (multiversioned where GNU ifunc exists).
 *   - ddmm_rk4_forward_dynamics*: fixed-step RK4 of x = [q, eta] with tau held per step.
 */
#ifndef NHGEN_DDMM_KERNELS_H
#define NHGEN_DDMM_KERNELS_H

#include <stddef.h>

#ifdef __cplusplus
#ifndef restrict
#define restrict __restrict
#endif
extern "C" {
#endif

/* Sizes */
#define DDMM_NQ 5
#define DDMM_NETA 4
#define DDMM_NTAU 4
#define DDMM_NP 14
#define DDMM_NX (DDMM_NQ + DDMM_NETA)
#define DDMM_N_KERNELS 27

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

const nhgen_model_meta *ddmm_model_meta(void);
/* Kernel i (0 <= i < DDMM_N_KERNELS) in the order of KERNELS in kernels.py; NULL past the end. */
const nhgen_kernel_meta *ddmm_kernel_meta(size_t i);

/* mass matrix M(q). Args: q[5], p[14]; out[25] (5 x 5, row-major). */
void ddmm_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void ddmm_mass_matrix_packed(const double *restrict in, double *restrict out);
void ddmm_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_mass_matrix_meta(void);

/* velocity terms V(q, q') (Christoffel form). Args: q[5], qd[5], p[14]; out[5]. */
void ddmm_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void ddmm_bias_packed(const double *restrict in, double *restrict out);
void ddmm_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_bias_meta(void);

/* input matrix E(q). Args: q[5], p[14]; out[20] (5 x 4, row-major). */
void ddmm_input_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void ddmm_input_matrix_packed(const double *restrict in, double *restrict out);
void ddmm_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_input_matrix_meta(void);

/* constraint matrix A(q). Args: q[5], p[14]; out[5] (1 x 5, row-major). */
void ddmm_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void ddmm_constraint_matrix_packed(const double *restrict in, double *restrict out);
void ddmm_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_constraint_matrix_meta(void);

/* constraint residual A(q) q'. Args: q[5], qd[5], p[14]; out[1]. */
void ddmm_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void ddmm_constraint_residual_packed(const double *restrict in, double *restrict out);
void ddmm_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_constraint_residual_meta(void);

/* null-space basis S(q), q' = S eta. Args: q[5], p[14]; out[20] (5 x 4, row-major). */
void ddmm_null_space(const double *restrict q, const double *restrict p, double *restrict out);
void ddmm_null_space_packed(const double *restrict in, double *restrict out);
void ddmm_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_null_space_meta(void);

/* reduced mass matrix S^T M S. Args: q[5], p[14]; out[16] (4 x 4, row-major). */
void ddmm_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void ddmm_reduced_mass_matrix_packed(const double *restrict in, double *restrict out);
void ddmm_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_reduced_mass_matrix_meta(void);

/* reduced velocity terms S^T M S' eta + S^T V. Args: q[5], eta[4], p[14]; out[4]. */
void ddmm_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_reduced_bias_packed(const double *restrict in, double *restrict out);
void ddmm_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_reduced_bias_meta(void);

/* kinetic energy 1/2 eta^T S^T M S eta. Args: q[5], eta[4], p[14]; out[1]. */
void ddmm_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_kinetic_energy_packed(const double *restrict in, double *restrict out);
void ddmm_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_kinetic_energy_meta(void);

/* [q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]. Args: q[5], eta[4], tau[4], p[14]; out[9]. */
void ddmm_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out);
void ddmm_forward_dynamics_packed(const double *restrict in, double *restrict out);
void ddmm_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_forward_dynamics_meta(void);

/* tau = S^T M S u + V' (paper 000 eq. 12). Args: q[5], eta[4], u[4], p[14]; out[4]. */
void ddmm_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out);
void ddmm_linearizing_torque_packed(const double *restrict in, double *restrict out);
void ddmm_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_linearizing_torque_meta(void);

/* the model's observables and points (manifest observables), one flat vector. Args: q[5], eta[4], p[14]; out[20]. */
void ddmm_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_observables_packed(const double *restrict in, double *restrict out);
void ddmm_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_observables_meta(void);

/* platform map $[\dot x_F, \dot y_F]$ from the wheel rates: outputs and derivatives below r. Args: q[5], eta[4], p[14]; out[4]. */
void ddmm_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_platform_output_packed(const double *restrict in, double *restrict out);
void ddmm_platform_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_platform_output_meta(void);

/* decoupling matrix Phi (platform). Args: q[5], eta[4], p[14]; out[4] (2 x 2, row-major). */
void ddmm_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_platform_decoupling_packed(const double *restrict in, double *restrict out);
void ddmm_platform_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_platform_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (platform). Args: q[5], eta[4], p[14]; out[2]. */
void ddmm_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_platform_drift_packed(const double *restrict in, double *restrict out);
void ddmm_platform_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_platform_drift_meta(void);

/* det Phi (platform). Args: q[5], eta[4], p[14]; out[1]. */
void ddmm_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_platform_det_decoupling_packed(const double *restrict in, double *restrict out);
void ddmm_platform_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_platform_det_decoupling_meta(void);

/* factors of det Phi (platform), ordered as the manifest's singular_set. Args: q[5], eta[4], p[14]; out[3]. */
void ddmm_platform_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_platform_det_factors_packed(const double *restrict in, double *restrict out);
void ddmm_platform_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_platform_det_factors_meta(void);

/* Jacobian of the det Phi factors (platform) with respect to q. Args: q[5], eta[4], p[14]; out[15] (3 x 5, row-major). */
void ddmm_platform_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_platform_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void ddmm_platform_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_platform_det_factors_D_q_meta(void);

/* mount point $F$ and end effector $E$, $x = [x_F, y_F, x_E, y_E]$: outputs and derivatives below r. Args: q[5], eta[4], p[14]; out[8]. */
void ddmm_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_task_output_packed(const double *restrict in, double *restrict out);
void ddmm_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_output_meta(void);

/* decoupling matrix Phi (task). Args: q[5], eta[4], p[14]; out[16] (4 x 4, row-major). */
void ddmm_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_task_decoupling_packed(const double *restrict in, double *restrict out);
void ddmm_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (task). Args: q[5], eta[4], p[14]; out[4]. */
void ddmm_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_task_drift_packed(const double *restrict in, double *restrict out);
void ddmm_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_drift_meta(void);

/* det Phi (task). Args: q[5], eta[4], p[14]; out[1]. */
void ddmm_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_task_det_decoupling_packed(const double *restrict in, double *restrict out);
void ddmm_task_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_det_decoupling_meta(void);

/* factors of det Phi (task), ordered as the manifest's singular_set. Args: q[5], eta[4], p[14]; out[6]. */
void ddmm_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_task_det_factors_packed(const double *restrict in, double *restrict out);
void ddmm_task_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_det_factors_meta(void);

/* Jacobian of the det Phi factors (task) with respect to q. Args: q[5], eta[4], p[14]; out[30] (6 x 5, row-major). */
void ddmm_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_task_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void ddmm_task_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_det_factors_D_q_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (task). Args: q[5], eta[4], v[4], p[14]; out[4]. */
void ddmm_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out);
void ddmm_task_linearizing_torque_packed(const double *restrict in, double *restrict out);
void ddmm_task_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_linearizing_torque_meta(void);

/* Mbar = J^-T M' J^-1 (task, eq. 24). Args: q[5], p[14]; out[16] (4 x 4, row-major). */
void ddmm_task_operational_mass(const double *restrict q, const double *restrict p, double *restrict out);
void ddmm_task_operational_mass_packed(const double *restrict in, double *restrict out);
void ddmm_task_operational_mass_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_operational_mass_meta(void);

/* Vbar = J^-T V' - Mbar J' eta (task, eq. 24). Args: q[5], eta[4], p[14]; out[4]. */
void ddmm_task_operational_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void ddmm_task_operational_bias_packed(const double *restrict in, double *restrict out);
void ddmm_task_operational_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *ddmm_task_operational_bias_meta(void);

/* RK4 of x = [q, eta] from (q, eta) over nsteps steps of dt, tau of step k at
   tau + k * tau_step_stride (0: one tau held throughout); writes the state after each step,
   out[nsteps][DDMM_NX]; stops at the first non-finite state and returns the number of
   steps written. */
size_t ddmm_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out);
/* The same for n states: x0 (n, DDMM_NX) with stride x0_stride, tau of state i and step k
   at tau + i * tau_stride + k * tau_step_stride, p with stride p_stride; writes x_final
   (n, DDMM_NX) and, unless traj is NULL, traj (n, nsteps, DDMM_NX). */
void ddmm_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj);
/* nhgen-cdef-end */

#ifdef __cplusplus
}
#endif

#endif /* NHGEN_DDMM_KERNELS_H */
