// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/mobile_ur5.py
// template: kernels.h.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:7d7ea78f1dc7c5f166622a2406b6bb2d5a4c387c82f9a0dbe94e2560edae63a9
// content:  sha256:fdc488fc6b53d8f5feb273dfb71caf50ed1e4624925e4c8670c7f8db6f8daf56
/* UR5 on a differential-drive base (URDF assembly): C99 kernels (declarations).
 *
 * Calling convention (the C side of docs/kernels.md):
 *   - double precision; no allocation; the caller provides every output array;
 *   - arguments in the order of the kernel's `args` (see <kernel>_meta()), each a pointer to
 *     the entries of that vector, e.g. q[MOBILE_UR5_NQ]; the parameter vector p is last, ordered
 *     as in manifest.json (m_wrist_3_link, g);
 *   - outputs are written to `out`, matrices row-major;
 *   - <model>_<kernel>(args..., out): one state;
 *     <model>_<kernel>_packed(in, out): one state, the arguments concatenated in one buffer;
 *     <model>_<kernel>_batch(n, arg, arg_stride, ..., out): n states, state i of an argument
 *     at arg + i * arg_stride (in doubles; 0 broadcasts one vector), out of shape
 *     (n, out_size); vectorized across states (multiversioned where GNU ifunc exists).
 *   - mobile_ur5_rk4_forward_dynamics*: fixed-step RK4 of x = [q, eta] with tau held per step.
 */
#ifndef NHGEN_MOBILE_UR5_KERNELS_H
#define NHGEN_MOBILE_UR5_KERNELS_H

#include <stddef.h>

#ifdef __cplusplus
#ifndef restrict
#define restrict __restrict
#endif
extern "C" {
#endif

/* Sizes */
#define MOBILE_UR5_NQ 11
#define MOBILE_UR5_NETA 8
#define MOBILE_UR5_NTAU 8
#define MOBILE_UR5_NP 2
#define MOBILE_UR5_NX (MOBILE_UR5_NQ + MOBILE_UR5_NETA)
#define MOBILE_UR5_N_KERNELS 20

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

const nhgen_model_meta *mobile_ur5_model_meta(void);
/* Kernel i (0 <= i < MOBILE_UR5_N_KERNELS) in the order of KERNELS in kernels.py; NULL past the end. */
const nhgen_kernel_meta *mobile_ur5_kernel_meta(size_t i);

/* mass matrix M(q). Args: q[11], p[2]; out[121] (11 x 11, row-major). */
void mobile_ur5_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_mass_matrix_packed(const double *restrict in, double *restrict out);
void mobile_ur5_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_mass_matrix_meta(void);

/* velocity terms V(q, q') (Christoffel form). Args: q[11], qd[11], p[2]; out[11]. */
void mobile_ur5_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void mobile_ur5_bias_packed(const double *restrict in, double *restrict out);
void mobile_ur5_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_bias_meta(void);

/* input matrix E(q). Args: q[11], p[2]; out[88] (11 x 8, row-major). */
void mobile_ur5_input_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_input_matrix_packed(const double *restrict in, double *restrict out);
void mobile_ur5_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_input_matrix_meta(void);

/* constraint matrix A(q). Args: q[11], p[2]; out[33] (3 x 11, row-major). */
void mobile_ur5_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_constraint_matrix_packed(const double *restrict in, double *restrict out);
void mobile_ur5_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_constraint_matrix_meta(void);

/* constraint residual A(q) q'. Args: q[11], qd[11], p[2]; out[3]. */
void mobile_ur5_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void mobile_ur5_constraint_residual_packed(const double *restrict in, double *restrict out);
void mobile_ur5_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_constraint_residual_meta(void);

/* null-space basis S(q), q' = S eta. Args: q[11], p[2]; out[88] (11 x 8, row-major). */
void mobile_ur5_null_space(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_null_space_packed(const double *restrict in, double *restrict out);
void mobile_ur5_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_null_space_meta(void);

/* reduced mass matrix S^T M S. Args: q[11], p[2]; out[64] (8 x 8, row-major). */
void mobile_ur5_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_reduced_mass_matrix_packed(const double *restrict in, double *restrict out);
void mobile_ur5_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_reduced_mass_matrix_meta(void);

/* reduced velocity terms S^T M S' eta + S^T V. Args: q[11], eta[8], p[2]; out[8]. */
void mobile_ur5_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void mobile_ur5_reduced_bias_packed(const double *restrict in, double *restrict out);
void mobile_ur5_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_reduced_bias_meta(void);

/* kinetic energy 1/2 eta^T S^T M S eta. Args: q[11], eta[8], p[2]; out[1]. */
void mobile_ur5_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void mobile_ur5_kinetic_energy_packed(const double *restrict in, double *restrict out);
void mobile_ur5_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_kinetic_energy_meta(void);

/* [q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]. Args: q[11], eta[8], tau[8], p[2]; out[19]. */
void mobile_ur5_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out);
void mobile_ur5_forward_dynamics_packed(const double *restrict in, double *restrict out);
void mobile_ur5_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_forward_dynamics_meta(void);

/* tau = S^T M S u + V' + G'. Args: q[11], eta[8], u[8], p[2]; out[8]. */
void mobile_ur5_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out);
void mobile_ur5_linearizing_torque_packed(const double *restrict in, double *restrict out);
void mobile_ur5_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_linearizing_torque_meta(void);

/* potential energy U(q) = -sum m g . p. Args: q[11], p[2]; out[1]. */
void mobile_ur5_potential_energy(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_potential_energy_packed(const double *restrict in, double *restrict out);
void mobile_ur5_potential_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_potential_energy_meta(void);

/* generalized gravity forces G(q) = dU/dq. Args: q[11], p[2]; out[11]. */
void mobile_ur5_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_gravity_packed(const double *restrict in, double *restrict out);
void mobile_ur5_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_gravity_meta(void);

/* reduced gravity forces G' = S^T G. Args: q[11], p[2]; out[8]. */
void mobile_ur5_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_reduced_gravity_packed(const double *restrict in, double *restrict out);
void mobile_ur5_reduced_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_reduced_gravity_meta(void);

/* the model's observables and points (manifest observables), one flat vector. Args: q[11], eta[8], p[2]; out[3]. */
void mobile_ur5_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void mobile_ur5_observables_packed(const double *restrict in, double *restrict out);
void mobile_ur5_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_observables_meta(void);

/* posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks). Args: q[11], p[2]; out[78]. */
void mobile_ur5_posture_links(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_posture_links_packed(const double *restrict in, double *restrict out);
void mobile_ur5_posture_links_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_posture_links_meta(void);

/* posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks). Args: q[11], p[2]; out[93]. */
void mobile_ur5_posture_base(const double *restrict q, const double *restrict p, double *restrict out);
void mobile_ur5_posture_base_packed(const double *restrict in, double *restrict out);
void mobile_ur5_posture_base_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_posture_base_meta(void);

/* task: the base point (link arm_mount), the tool point (link tool0) (declared by link names, derive/mechanics/task.py): outputs and derivatives below r. Args: q[11], eta[8], p[2]; out[10]. */
void mobile_ur5_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void mobile_ur5_task_output_packed(const double *restrict in, double *restrict out);
void mobile_ur5_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_task_output_meta(void);

/* decoupling matrix Phi (task). Args: q[11], eta[8], p[2]; out[40] (5 x 8, row-major). */
void mobile_ur5_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void mobile_ur5_task_decoupling_packed(const double *restrict in, double *restrict out);
void mobile_ur5_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_task_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (task). Args: q[11], eta[8], p[2]; out[5]. */
void mobile_ur5_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void mobile_ur5_task_drift_packed(const double *restrict in, double *restrict out);
void mobile_ur5_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *mobile_ur5_task_drift_meta(void);

/* RK4 of x = [q, eta] from (q, eta) over nsteps steps of dt, tau of step k at
   tau + k * tau_step_stride (0: one tau held throughout); writes the state after each step,
   out[nsteps][MOBILE_UR5_NX]; stops at the first non-finite state and returns the number of
   steps written. */
size_t mobile_ur5_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out);
/* The same for n states: x0 (n, MOBILE_UR5_NX) with stride x0_stride, tau of state i and step k
   at tau + i * tau_stride + k * tau_step_stride, p with stride p_stride; writes x_final
   (n, MOBILE_UR5_NX) and, unless traj is NULL, traj (n, nsteps, MOBILE_UR5_NX). */
void mobile_ur5_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj);
/* nhgen-cdef-end */

#ifdef __cplusplus
}
#endif

#endif /* NHGEN_MOBILE_UR5_KERNELS_H */
