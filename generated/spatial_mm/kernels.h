// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/spatial_mm.py
// template: kernels.h.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:f59e3d6814c2c89f1b2813060f24b891dfe9f7fd5e83f0fa62890fe2c94d9c76
// content:  sha256:69f0d705882414b13776158e97b38b3604e46ddd2d590e5c5cc339012ccc1238
/* Spatial mobile manipulator: differential drive with a yaw-pitch-pitch arm: C99 kernels (declarations).
 *
 * Calling convention (the C side of docs/kernels.md):
 *   - double precision; no allocation; the caller provides every output array;
 *   - arguments in the order of the kernel's `args` (see <kernel>_meta()), each a pointer to
 *     the entries of that vector, e.g. q[SPATIAL_MM_NQ]; the parameter vector p is last, ordered
 *     as in manifest.json (m0, I0_xx, I0_yy, I0_zz, h0, mt, It_xx, It_yy, It_zz, ht, h, m1, I1_xx, I1_yy, I1_zz, I1_xy, I1_xz, I1_yz, l1, lc1, m2, I2_xx, I2_yy, I2_zz, I2_xy, I2_xz, I2_yz, l2, lc2, l, b, r, g);
 *   - outputs are written to `out`, matrices row-major;
 *   - <model>_<kernel>(args..., out): one state;
 *     <model>_<kernel>_packed(in, out): one state, the arguments concatenated in one buffer;
 *     <model>_<kernel>_batch(n, arg, arg_stride, ..., out): n states, state i of an argument
 *     at arg + i * arg_stride (in doubles; 0 broadcasts one vector), out of shape
 *     (n, out_size); vectorized across states (multiversioned where GNU ifunc exists).
 *   - spatial_mm_rk4_forward_dynamics*: fixed-step RK4 of x = [q, eta] with tau held per step.
 */
#ifndef NHGEN_SPATIAL_MM_KERNELS_H
#define NHGEN_SPATIAL_MM_KERNELS_H

#include <stddef.h>

#ifdef __cplusplus
#ifndef restrict
#define restrict __restrict
#endif
extern "C" {
#endif

/* Sizes */
#define SPATIAL_MM_NQ 6
#define SPATIAL_MM_NETA 5
#define SPATIAL_MM_NTAU 5
#define SPATIAL_MM_NP 33
#define SPATIAL_MM_NX (SPATIAL_MM_NQ + SPATIAL_MM_NETA)
#define SPATIAL_MM_N_KERNELS 38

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

const nhgen_model_meta *spatial_mm_model_meta(void);
/* Kernel i (0 <= i < SPATIAL_MM_N_KERNELS) in the order of KERNELS in kernels.py; NULL past the end. */
const nhgen_kernel_meta *spatial_mm_kernel_meta(size_t i);

/* mass matrix M(q). Args: q[6], p[33]; out[36] (6 x 6, row-major). */
void spatial_mm_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_mass_matrix_packed(const double *restrict in, double *restrict out);
void spatial_mm_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_mass_matrix_meta(void);

/* velocity terms V(q, q') (Christoffel form). Args: q[6], qd[6], p[33]; out[6]. */
void spatial_mm_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void spatial_mm_bias_packed(const double *restrict in, double *restrict out);
void spatial_mm_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_bias_meta(void);

/* input matrix E(q). Args: q[6], p[33]; out[30] (6 x 5, row-major). */
void spatial_mm_input_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_input_matrix_packed(const double *restrict in, double *restrict out);
void spatial_mm_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_input_matrix_meta(void);

/* constraint matrix A(q). Args: q[6], p[33]; out[6] (1 x 6, row-major). */
void spatial_mm_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_constraint_matrix_packed(const double *restrict in, double *restrict out);
void spatial_mm_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_constraint_matrix_meta(void);

/* constraint residual A(q) q'. Args: q[6], qd[6], p[33]; out[1]. */
void spatial_mm_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void spatial_mm_constraint_residual_packed(const double *restrict in, double *restrict out);
void spatial_mm_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_constraint_residual_meta(void);

/* null-space basis S(q), q' = S eta. Args: q[6], p[33]; out[30] (6 x 5, row-major). */
void spatial_mm_null_space(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_null_space_packed(const double *restrict in, double *restrict out);
void spatial_mm_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_null_space_meta(void);

/* reduced mass matrix S^T M S. Args: q[6], p[33]; out[25] (5 x 5, row-major). */
void spatial_mm_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_reduced_mass_matrix_packed(const double *restrict in, double *restrict out);
void spatial_mm_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_reduced_mass_matrix_meta(void);

/* reduced velocity terms S^T M S' eta + S^T V. Args: q[6], eta[5], p[33]; out[5]. */
void spatial_mm_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_reduced_bias_packed(const double *restrict in, double *restrict out);
void spatial_mm_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_reduced_bias_meta(void);

/* kinetic energy 1/2 eta^T S^T M S eta. Args: q[6], eta[5], p[33]; out[1]. */
void spatial_mm_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_kinetic_energy_packed(const double *restrict in, double *restrict out);
void spatial_mm_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_kinetic_energy_meta(void);

/* [q', eta'] = [S eta, (S^T M S)^-1 (S^T E tau - V' - G')]. Args: q[6], eta[5], tau[5], p[33]; out[11]. */
void spatial_mm_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out);
void spatial_mm_forward_dynamics_packed(const double *restrict in, double *restrict out);
void spatial_mm_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_forward_dynamics_meta(void);

/* tau = S^T M S u + V' + G'. Args: q[6], eta[5], u[5], p[33]; out[5]. */
void spatial_mm_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out);
void spatial_mm_linearizing_torque_packed(const double *restrict in, double *restrict out);
void spatial_mm_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_linearizing_torque_meta(void);

/* potential energy U(q) = -sum m g . p. Args: q[6], p[33]; out[1]. */
void spatial_mm_potential_energy(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_potential_energy_packed(const double *restrict in, double *restrict out);
void spatial_mm_potential_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_potential_energy_meta(void);

/* generalized gravity forces G(q) = dU/dq. Args: q[6], p[33]; out[6]. */
void spatial_mm_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_gravity_packed(const double *restrict in, double *restrict out);
void spatial_mm_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_gravity_meta(void);

/* reduced gravity forces G' = S^T G. Args: q[6], p[33]; out[5]. */
void spatial_mm_reduced_gravity(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_reduced_gravity_packed(const double *restrict in, double *restrict out);
void spatial_mm_reduced_gravity_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_reduced_gravity_meta(void);

/* the model's observables and points (manifest observables), one flat vector. Args: q[6], eta[5], p[33]; out[23]. */
void spatial_mm_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_observables_packed(const double *restrict in, double *restrict out);
void spatial_mm_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_observables_meta(void);

/* posture figure: links as segments between joint origins, world points (x, y, z) per line (manifest blocks). Args: q[6], p[33]; out[18]. */
void spatial_mm_posture_links(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_posture_links_packed(const double *restrict in, double *restrict out);
void spatial_mm_posture_links_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_posture_links_meta(void);

/* posture figure: closed outlines of the base and its wheels, world points (x, y, z) per line (manifest blocks). Args: q[6], p[33]; out[93]. */
void spatial_mm_posture_base(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_posture_base_packed(const double *restrict in, double *restrict out);
void spatial_mm_posture_base_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_posture_base_meta(void);

/* platform map $[\dot x_F, \dot y_F]$ from the wheel rates: outputs and derivatives below r. Args: q[6], eta[5], p[33]; out[4]. */
void spatial_mm_platform_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_platform_output_packed(const double *restrict in, double *restrict out);
void spatial_mm_platform_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_platform_output_meta(void);

/* decoupling matrix Phi (platform). Args: q[6], eta[5], p[33]; out[4] (2 x 2, row-major). */
void spatial_mm_platform_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_platform_decoupling_packed(const double *restrict in, double *restrict out);
void spatial_mm_platform_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_platform_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (platform). Args: q[6], eta[5], p[33]; out[2]. */
void spatial_mm_platform_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_platform_drift_packed(const double *restrict in, double *restrict out);
void spatial_mm_platform_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_platform_drift_meta(void);

/* det Phi (platform). Args: q[6], eta[5], p[33]; out[1]. */
void spatial_mm_platform_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_platform_det_decoupling_packed(const double *restrict in, double *restrict out);
void spatial_mm_platform_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_platform_det_decoupling_meta(void);

/* factors of det Phi (platform), ordered as the manifest's singular_set. Args: q[6], eta[5], p[33]; out[3]. */
void spatial_mm_platform_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_platform_det_factors_packed(const double *restrict in, double *restrict out);
void spatial_mm_platform_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_platform_det_factors_meta(void);

/* Jacobian of the det Phi factors (platform) with respect to q. Args: q[6], eta[5], p[33]; out[18] (3 x 6, row-major). */
void spatial_mm_platform_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_platform_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void spatial_mm_platform_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_platform_det_factors_D_q_meta(void);

/* tip $E$ from the joint rates (the fixed-base arm Jacobian): outputs and derivatives below r. Args: q[6], eta[5], p[33]; out[6]. */
void spatial_mm_arm_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_arm_output_packed(const double *restrict in, double *restrict out);
void spatial_mm_arm_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_arm_output_meta(void);

/* decoupling matrix Phi (arm). Args: q[6], eta[5], p[33]; out[9] (3 x 3, row-major). */
void spatial_mm_arm_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_arm_decoupling_packed(const double *restrict in, double *restrict out);
void spatial_mm_arm_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_arm_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (arm). Args: q[6], eta[5], p[33]; out[3]. */
void spatial_mm_arm_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_arm_drift_packed(const double *restrict in, double *restrict out);
void spatial_mm_arm_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_arm_drift_meta(void);

/* det Phi (arm). Args: q[6], eta[5], p[33]; out[1]. */
void spatial_mm_arm_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_arm_det_decoupling_packed(const double *restrict in, double *restrict out);
void spatial_mm_arm_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_arm_det_decoupling_meta(void);

/* factors of det Phi (arm), ordered as the manifest's singular_set. Args: q[6], eta[5], p[33]; out[4]. */
void spatial_mm_arm_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_arm_det_factors_packed(const double *restrict in, double *restrict out);
void spatial_mm_arm_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_arm_det_factors_meta(void);

/* Jacobian of the det Phi factors (arm) with respect to q. Args: q[6], eta[5], p[33]; out[24] (4 x 6, row-major). */
void spatial_mm_arm_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_arm_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void spatial_mm_arm_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_arm_det_factors_D_q_meta(void);

/* mount point $F$ and tip $E$, $x = [x_F, y_F, x_E, y_E, z_E]$: outputs and derivatives below r. Args: q[6], eta[5], p[33]; out[10]. */
void spatial_mm_task_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_task_output_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_output_meta(void);

/* decoupling matrix Phi (task). Args: q[6], eta[5], p[33]; out[25] (5 x 5, row-major). */
void spatial_mm_task_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_task_decoupling_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (task). Args: q[6], eta[5], p[33]; out[5]. */
void spatial_mm_task_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_task_drift_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_drift_meta(void);

/* det Phi (task). Args: q[6], eta[5], p[33]; out[1]. */
void spatial_mm_task_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_task_det_decoupling_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_det_decoupling_meta(void);

/* factors of det Phi (task), ordered as the manifest's singular_set. Args: q[6], eta[5], p[33]; out[7]. */
void spatial_mm_task_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_task_det_factors_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_det_factors_meta(void);

/* Jacobian of the det Phi factors (task) with respect to q. Args: q[6], eta[5], p[33]; out[42] (7 x 6, row-major). */
void spatial_mm_task_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_task_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_det_factors_D_q_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' + G' (task). Args: q[6], eta[5], v[5], p[33]; out[5]. */
void spatial_mm_task_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out);
void spatial_mm_task_linearizing_torque_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_linearizing_torque_meta(void);

/* Mbar = J^-T M' J^-1 (task, eq. 24). Args: q[6], p[33]; out[25] (5 x 5, row-major). */
void spatial_mm_task_operational_mass(const double *restrict q, const double *restrict p, double *restrict out);
void spatial_mm_task_operational_mass_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_operational_mass_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_operational_mass_meta(void);

/* Vbar = J^-T V' - Mbar J' eta (task, eq. 24). Args: q[6], eta[5], p[33]; out[5]. */
void spatial_mm_task_operational_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void spatial_mm_task_operational_bias_packed(const double *restrict in, double *restrict out);
void spatial_mm_task_operational_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *spatial_mm_task_operational_bias_meta(void);

/* RK4 of x = [q, eta] from (q, eta) over nsteps steps of dt, tau of step k at
   tau + k * tau_step_stride (0: one tau held throughout); writes the state after each step,
   out[nsteps][SPATIAL_MM_NX]; stops at the first non-finite state and returns the number of
   steps written. */
size_t spatial_mm_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out);
/* The same for n states: x0 (n, SPATIAL_MM_NX) with stride x0_stride, tau of state i and step k
   at tau + i * tau_stride + k * tau_step_stride, p with stride p_stride; writes x_final
   (n, SPATIAL_MM_NX) and, unless traj is NULL, traj (n, nsteps, SPATIAL_MM_NX). */
void spatial_mm_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj);
/* nhgen-cdef-end */

#ifdef __cplusplus
}
#endif

#endif /* NHGEN_SPATIAL_MM_KERNELS_H */
