// GENERATED FILE - DO NOT EDIT. Regenerate with `make derive`.
// model:    derive/models/wmr.py
// template: kernels.h.jinja
// tools:    sympy 1.14.0, jinja2 3.1.6, derive 0.1.0
// inputs:   sha256:173d3c8f099a94a7c89ef990137f570bf35d8457c397c26c49ef4b853e2e1c0e
// content:  sha256:b44d69044f18b8401166b3346b9dbcfd082780f3da040c42a618278260852b6e
/* Differential-drive platform (Sarkar-Yun-Kumar), paper 000: C99 kernels (declarations).
 *
 * Calling convention (the C side of docs/kernels.md):
 *   - double precision; no allocation; the caller provides every output array;
 *   - arguments in the order of the kernel's `args` (see <kernel>_meta()), each a pointer to
 *     the entries of that vector, e.g. q[WMR_NQ]; the parameter vector p is last, ordered
 *     as in manifest.json (m_c, m_w, I_c, I_w, I_m, d, b, r, L);
 *   - outputs are written to `out`, matrices row-major;
 *   - <model>_<kernel>(args..., out): one state;
 *     <model>_<kernel>_packed(in, out): one state, the arguments concatenated in one buffer;
 *     <model>_<kernel>_batch(n, arg, arg_stride, ..., out): n states, state i of an argument
 *     at arg + i * arg_stride (in doubles; 0 broadcasts one vector), out of shape
 *     (n, out_size); vectorized across states (multiversioned where GNU ifunc exists).
 *   - wmr_rk4_forward_dynamics*: fixed-step RK4 of x = [q, eta] with tau held per step.
 */
#ifndef NHGEN_WMR_KERNELS_H
#define NHGEN_WMR_KERNELS_H

#include <stddef.h>

#ifdef __cplusplus
#ifndef restrict
#define restrict __restrict
#endif
extern "C" {
#endif

/* Sizes */
#define WMR_NQ 4
#define WMR_NETA 2
#define WMR_NTAU 2
#define WMR_NP 9
#define WMR_NX (WMR_NQ + WMR_NETA)
#define WMR_N_KERNELS 53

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

const nhgen_model_meta *wmr_model_meta(void);
/* Kernel i (0 <= i < WMR_N_KERNELS) in the order of KERNELS in kernels.py; NULL past the end. */
const nhgen_kernel_meta *wmr_kernel_meta(size_t i);

/* mass matrix M(q). Args: q[4], p[9]; out[16] (4 x 4, row-major). */
void wmr_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void wmr_mass_matrix_packed(const double *restrict in, double *restrict out);
void wmr_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_mass_matrix_meta(void);

/* velocity terms V(q, q') (Christoffel form). Args: q[4], qd[4], p[9]; out[4]. */
void wmr_bias(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void wmr_bias_packed(const double *restrict in, double *restrict out);
void wmr_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_bias_meta(void);

/* input matrix E(q). Args: q[4], p[9]; out[8] (4 x 2, row-major). */
void wmr_input_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void wmr_input_matrix_packed(const double *restrict in, double *restrict out);
void wmr_input_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_input_matrix_meta(void);

/* constraint matrix A(q). Args: q[4], p[9]; out[8] (2 x 4, row-major). */
void wmr_constraint_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void wmr_constraint_matrix_packed(const double *restrict in, double *restrict out);
void wmr_constraint_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_constraint_matrix_meta(void);

/* constraint residual A(q) q'. Args: q[4], qd[4], p[9]; out[2]. */
void wmr_constraint_residual(const double *restrict q, const double *restrict qd, const double *restrict p, double *restrict out);
void wmr_constraint_residual_packed(const double *restrict in, double *restrict out);
void wmr_constraint_residual_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict qd, ptrdiff_t qd_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_constraint_residual_meta(void);

/* null-space basis S(q), q' = S eta. Args: q[4], p[9]; out[8] (4 x 2, row-major). */
void wmr_null_space(const double *restrict q, const double *restrict p, double *restrict out);
void wmr_null_space_packed(const double *restrict in, double *restrict out);
void wmr_null_space_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_null_space_meta(void);

/* reduced mass matrix S^T M S. Args: q[4], p[9]; out[4] (2 x 2, row-major). */
void wmr_reduced_mass_matrix(const double *restrict q, const double *restrict p, double *restrict out);
void wmr_reduced_mass_matrix_packed(const double *restrict in, double *restrict out);
void wmr_reduced_mass_matrix_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_reduced_mass_matrix_meta(void);

/* reduced velocity terms S^T M S' eta + S^T V. Args: q[4], eta[2], p[9]; out[2]. */
void wmr_reduced_bias(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_reduced_bias_packed(const double *restrict in, double *restrict out);
void wmr_reduced_bias_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_reduced_bias_meta(void);

/* kinetic energy 1/2 eta^T S^T M S eta. Args: q[4], eta[2], p[9]; out[1]. */
void wmr_kinetic_energy(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_kinetic_energy_packed(const double *restrict in, double *restrict out);
void wmr_kinetic_energy_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_kinetic_energy_meta(void);

/* [q', eta'] = [S eta, (S^T M S)^-1 (tau - V')]. Args: q[4], eta[2], tau[2], p[9]; out[6]. */
void wmr_forward_dynamics(const double *restrict q, const double *restrict eta, const double *restrict tau, const double *restrict p, double *restrict out);
void wmr_forward_dynamics_packed(const double *restrict in, double *restrict out);
void wmr_forward_dynamics_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict tau, ptrdiff_t tau_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_forward_dynamics_meta(void);

/* tau = S^T M S u + V' (paper 000 eq. 12). Args: q[4], eta[2], u[2], p[9]; out[2]. */
void wmr_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict u, const double *restrict p, double *restrict out);
void wmr_linearizing_torque_packed(const double *restrict in, double *restrict out);
void wmr_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict u, ptrdiff_t u_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_linearizing_torque_meta(void);

/* the model's observables and points (manifest observables), one flat vector. Args: q[4], eta[2], p[9]; out[14]. */
void wmr_observables(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_observables_packed(const double *restrict in, double *restrict out);
void wmr_observables_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_observables_meta(void);

/* [q; eta] of a planar pose and speed. Args: pose[5], p[9]; out[6]. */
void wmr_state_from_pose(const double *restrict pose, const double *restrict p, double *restrict out);
void wmr_state_from_pose_packed(const double *restrict in, double *restrict out);
void wmr_state_from_pose_batch(size_t n, const double *restrict pose, ptrdiff_t pose_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_state_from_pose_meta(void);

/* dq of a unit turn of the heading at fixed position and zero speed, d q(pose) / d pose_heading. Args: q[4], p[9]; out[4]. */
void wmr_heading_turn(const double *restrict q, const double *restrict p, double *restrict out);
void wmr_heading_turn_packed(const double *restrict in, double *restrict out);
void wmr_heading_turn_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_heading_turn_meta(void);

/* the look-ahead point, $L$ ahead of the axle centre: outputs and derivatives below r. Args: q[4], eta[2], p[9]; out[4]. */
void wmr_lookahead_output(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_lookahead_output_packed(const double *restrict in, double *restrict out);
void wmr_lookahead_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_lookahead_output_meta(void);

/* decoupling matrix Phi (lookahead). Args: q[4], eta[2], p[9]; out[4] (2 x 2, row-major). */
void wmr_lookahead_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_lookahead_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_lookahead_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_lookahead_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (lookahead). Args: q[4], eta[2], p[9]; out[2]. */
void wmr_lookahead_drift(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_lookahead_drift_packed(const double *restrict in, double *restrict out);
void wmr_lookahead_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_lookahead_drift_meta(void);

/* det Phi (lookahead). Args: q[4], eta[2], p[9]; out[1]. */
void wmr_lookahead_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_lookahead_det_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_lookahead_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_lookahead_det_decoupling_meta(void);

/* factors of det Phi (lookahead), ordered as the manifest's singular_set. Args: q[4], eta[2], p[9]; out[3]. */
void wmr_lookahead_det_factors(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_lookahead_det_factors_packed(const double *restrict in, double *restrict out);
void wmr_lookahead_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_lookahead_det_factors_meta(void);

/* Jacobian of the det Phi factors (lookahead) with respect to q. Args: q[4], eta[2], p[9]; out[12] (3 x 4, row-major). */
void wmr_lookahead_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict p, double *restrict out);
void wmr_lookahead_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void wmr_lookahead_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_lookahead_det_factors_D_q_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (lookahead). Args: q[4], eta[2], v[2], p[9]; out[2]. */
void wmr_lookahead_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict p, double *restrict out);
void wmr_lookahead_linearizing_torque_packed(const double *restrict in, double *restrict out);
void wmr_lookahead_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_lookahead_linearizing_torque_meta(void);

/* distance to a circle and forward speed: outputs and derivatives below r. Args: q[4], eta[2], c[3], p[9]; out[3]. */
void wmr_circle_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_output_packed(const double *restrict in, double *restrict out);
void wmr_circle_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_output_meta(void);

/* decoupling matrix Phi (circle). Args: q[4], eta[2], c[3], p[9]; out[4] (2 x 2, row-major). */
void wmr_circle_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_circle_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (circle). Args: q[4], eta[2], c[3], p[9]; out[2]. */
void wmr_circle_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_drift_packed(const double *restrict in, double *restrict out);
void wmr_circle_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_drift_meta(void);

/* det Phi (circle). Args: q[4], eta[2], c[3], p[9]; out[1]. */
void wmr_circle_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_det_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_circle_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_det_decoupling_meta(void);

/* factors of det Phi (circle), ordered as the manifest's singular_set. Args: q[4], eta[2], c[3], p[9]; out[5]. */
void wmr_circle_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_det_factors_packed(const double *restrict in, double *restrict out);
void wmr_circle_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_det_factors_meta(void);

/* Jacobian of the det Phi factors (circle) with respect to q. Args: q[4], eta[2], c[3], p[9]; out[20] (5 x 4, row-major). */
void wmr_circle_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void wmr_circle_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_det_factors_D_q_meta(void);

/* path-following law (circle): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque. Args: q[4], eta[2], c[3], g[4], p[9]; out[12]. */
void wmr_circle_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out);
void wmr_circle_law_packed(const double *restrict in, double *restrict out);
void wmr_circle_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_law_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle). Args: q[4], eta[2], v[2], c[3], p[9]; out[2]. */
void wmr_circle_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_linearizing_torque_packed(const double *restrict in, double *restrict out);
void wmr_circle_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_linearizing_torque_meta(void);

/* distance to a straight line and forward speed: outputs and derivatives below r. Args: q[4], eta[2], c[3], p[9]; out[3]. */
void wmr_line_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_output_packed(const double *restrict in, double *restrict out);
void wmr_line_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_output_meta(void);

/* decoupling matrix Phi (line). Args: q[4], eta[2], c[3], p[9]; out[4] (2 x 2, row-major). */
void wmr_line_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_line_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (line). Args: q[4], eta[2], c[3], p[9]; out[2]. */
void wmr_line_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_drift_packed(const double *restrict in, double *restrict out);
void wmr_line_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_drift_meta(void);

/* det Phi (line). Args: q[4], eta[2], c[3], p[9]; out[1]. */
void wmr_line_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_det_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_line_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_det_decoupling_meta(void);

/* factors of det Phi (line), ordered as the manifest's singular_set. Args: q[4], eta[2], c[3], p[9]; out[5]. */
void wmr_line_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_det_factors_packed(const double *restrict in, double *restrict out);
void wmr_line_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_det_factors_meta(void);

/* Jacobian of the det Phi factors (line) with respect to q. Args: q[4], eta[2], c[3], p[9]; out[20] (5 x 4, row-major). */
void wmr_line_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void wmr_line_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_det_factors_D_q_meta(void);

/* path-following law (line): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque. Args: q[4], eta[2], c[3], g[4], p[9]; out[12]. */
void wmr_line_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out);
void wmr_line_law_packed(const double *restrict in, double *restrict out);
void wmr_line_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_law_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line). Args: q[4], eta[2], v[2], c[3], p[9]; out[2]. */
void wmr_line_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_linearizing_torque_packed(const double *restrict in, double *restrict out);
void wmr_line_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_linearizing_torque_meta(void);

/* distance to a circle and modified speed: outputs and derivatives below r. Args: q[4], eta[2], c[5], p[9]; out[3]. */
void wmr_circle_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_modified_output_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_output_meta(void);

/* decoupling matrix Phi (circle_modified). Args: q[4], eta[2], c[5], p[9]; out[4] (2 x 2, row-major). */
void wmr_circle_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_modified_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (circle_modified). Args: q[4], eta[2], c[5], p[9]; out[2]. */
void wmr_circle_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_modified_drift_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_drift_meta(void);

/* det Phi (circle_modified). Args: q[4], eta[2], c[5], p[9]; out[1]. */
void wmr_circle_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_modified_det_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_det_decoupling_meta(void);

/* factors of det Phi (circle_modified), ordered as the manifest's singular_set. Args: q[4], eta[2], c[5], p[9]; out[4]. */
void wmr_circle_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_modified_det_factors_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_det_factors_meta(void);

/* Jacobian of the det Phi factors (circle_modified) with respect to q. Args: q[4], eta[2], c[5], p[9]; out[16] (4 x 4, row-major). */
void wmr_circle_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_modified_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_det_factors_D_q_meta(void);

/* path-following law (circle_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque. Args: q[4], eta[2], c[5], g[4], p[9]; out[12]. */
void wmr_circle_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out);
void wmr_circle_modified_law_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_law_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (circle_modified). Args: q[4], eta[2], v[2], c[5], p[9]; out[2]. */
void wmr_circle_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_circle_modified_linearizing_torque_packed(const double *restrict in, double *restrict out);
void wmr_circle_modified_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_circle_modified_linearizing_torque_meta(void);

/* distance to a line and modified speed: outputs and derivatives below r. Args: q[4], eta[2], c[5], p[9]; out[3]. */
void wmr_line_modified_output(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_modified_output_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_output_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_output_meta(void);

/* decoupling matrix Phi (line_modified). Args: q[4], eta[2], c[5], p[9]; out[4] (2 x 2, row-major). */
void wmr_line_modified_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_modified_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_decoupling_meta(void);

/* drift of y^(r) = drift + Phi u (line_modified). Args: q[4], eta[2], c[5], p[9]; out[2]. */
void wmr_line_modified_drift(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_modified_drift_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_drift_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_drift_meta(void);

/* det Phi (line_modified). Args: q[4], eta[2], c[5], p[9]; out[1]. */
void wmr_line_modified_det_decoupling(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_modified_det_decoupling_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_det_decoupling_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_det_decoupling_meta(void);

/* factors of det Phi (line_modified), ordered as the manifest's singular_set. Args: q[4], eta[2], c[5], p[9]; out[4]. */
void wmr_line_modified_det_factors(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_modified_det_factors_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_det_factors_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_det_factors_meta(void);

/* Jacobian of the det Phi factors (line_modified) with respect to q. Args: q[4], eta[2], c[5], p[9]; out[16] (4 x 4, row-major). */
void wmr_line_modified_det_factors_D_q(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_modified_det_factors_D_q_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_det_factors_D_q_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_det_factors_D_q_meta(void);

/* path-following law (line_modified): outputs, v, u = Phi^-1 (v - drift), det and cond Phi, normalised state factors, linearizing torque. Args: q[4], eta[2], c[5], g[4], p[9]; out[12]. */
void wmr_line_modified_law(const double *restrict q, const double *restrict eta, const double *restrict c, const double *restrict g, const double *restrict p, double *restrict out);
void wmr_line_modified_law_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_law_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict g, ptrdiff_t g_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_law_meta(void);

/* tau giving y^(r) = v: M' Phi^-1 (v - drift) + V' (line_modified). Args: q[4], eta[2], v[2], c[5], p[9]; out[2]. */
void wmr_line_modified_linearizing_torque(const double *restrict q, const double *restrict eta, const double *restrict v, const double *restrict c, const double *restrict p, double *restrict out);
void wmr_line_modified_linearizing_torque_packed(const double *restrict in, double *restrict out);
void wmr_line_modified_linearizing_torque_batch(size_t n, const double *restrict q, ptrdiff_t q_stride, const double *restrict eta, ptrdiff_t eta_stride, const double *restrict v, ptrdiff_t v_stride, const double *restrict c, ptrdiff_t c_stride, const double *restrict p, ptrdiff_t p_stride, double *restrict out);
const nhgen_kernel_meta *wmr_line_modified_linearizing_torque_meta(void);

/* RK4 of x = [q, eta] from (q, eta) over nsteps steps of dt, tau of step k at
   tau + k * tau_step_stride (0: one tau held throughout); writes the state after each step,
   out[nsteps][WMR_NX]; stops at the first non-finite state and returns the number of
   steps written. */
size_t wmr_rk4_forward_dynamics(const double *restrict q, const double *restrict eta,
                                   const double *restrict tau, ptrdiff_t tau_step_stride,
                                   const double *restrict p, double dt, size_t nsteps,
                                   double *restrict out);
/* The same for n states: x0 (n, WMR_NX) with stride x0_stride, tau of state i and step k
   at tau + i * tau_stride + k * tau_step_stride, p with stride p_stride; writes x_final
   (n, WMR_NX) and, unless traj is NULL, traj (n, nsteps, WMR_NX). */
void wmr_rk4_forward_dynamics_batch(size_t n, const double *restrict x0, ptrdiff_t x0_stride,
                                       const double *restrict tau, ptrdiff_t tau_stride,
                                       ptrdiff_t tau_step_stride, const double *restrict p,
                                       ptrdiff_t p_stride, double dt, size_t nsteps,
                                       double *restrict x_final, double *restrict traj);
/* The path-following stepper (kernels.c, "Path-following stepper"): n rows, row i from
   instant k[i] until kend or an instant Python decides; mem is (fields, mem_ld), rec NULL
   records nothing, track NULL accumulates no metrics; returns the rows stopped early. */
size_t wmr_path_following_run(size_t n, double *restrict x, double *restrict mem,
                                  ptrdiff_t mem_ld, const double *restrict pc,
                                  const double *restrict pp, const double *restrict set,
                                  long *restrict k, long kend, double h, long substeps,
                                  long every, double *restrict rec, long cap,
                                  long *restrict nrec, double *restrict last,
                                  int *restrict why, double *restrict track, long tail_from);
/* Its layouts as comma-separated names: 0 memory fields, 1 settings, 2 stops, 3 diagnostics,
   4 the metrics of track. */
const char *wmr_path_following_layout(int what);
/* nhgen-cdef-end */

#ifdef __cplusplus
}
#endif

#endif /* NHGEN_WMR_KERNELS_H */
