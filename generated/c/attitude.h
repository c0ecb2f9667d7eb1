/*
 * attitude.h - 3-D attitude transformations in C99 (double: _f64, float: _f32).
 *
 * GENERATED FILE: written by `python -m derive` from templates/c/attitude.h.j2
 * (SymPy 1.14.0, CasADi 3.8.2) and the SymPy derivations in derive/.
 * Do not edit; change the derivation or the template and regenerate.
 *
 * Conventions (docs/conventions.md): Hamilton quaternions, scalar first
 * q = [w, x, y, z]; active DCM R = C_b^n (v_n = R v_b), stored row-major
 * (R[3*i + j] = R_ij); rotation vector phi = theta * axis; Euler angles in
 * sequence order of the intrinsic rotation.
 *
 * Every function takes its inputs first (arrays as const pointers, scalars by
 * value) and writes its outputs last; outputs may alias inputs. No allocation,
 * no global state, no recursion; needs <math.h> only (link with -lm).
 *
 * Definitions: attitude_f64.c (the _f64 functions) and attitude_f32.c (the
 * _f32 functions). Each is self-contained: compile only the precision you call
 * (e.g. attitude_f32.c alone on a single-precision FPU), or both.
 */
#ifndef ATTITUDE_H
#define ATTITUDE_H

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @brief Skew-symmetric cross-product matrix, [v]x b = v x b.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all v.
 * Seed equation: 41.
 *
 * @param[in]  v  vector; double[3]
 * @param[out] S  [v]x; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_skew_f64(const double v[3], double S[9]);

/**
 * @brief Skew-symmetric cross-product matrix, [v]x b = v x b.
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all v.
 * Seed equation: 41.
 *
 * @param[in]  v  vector; float[3]
 * @param[out] S  [v]x; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_skew_f32(const float v[3], float S[9]);

/**
 * @brief Rotate v by theta about the unit axis k (Rodrigues).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[in]  v      vector; double[3]
 * @param[out] v_rot  rotated vector; double[3]
 *
 * @par Operations: 22 mul, 11 add, 3 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_f64(const double k[3], double theta, const double v[3], double v_rot[3]);

/**
 * @brief Rotate v by theta about the unit axis k (Rodrigues).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[in]  v      vector; float[3]
 * @param[out] v_rot  rotated vector; float[3]
 *
 * @par Operations: 22 mul, 11 add, 3 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_f32(const float k[3], float theta, const float v[3], float v_rot[3]);

/**
 * @brief DCM of the rotation by theta about the unit axis k.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 2.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[out] R      rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 17 mul, 10 add, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_dcm_f64(const double k[3], double theta, double R[9]);

/**
 * @brief DCM of the rotation by theta about the unit axis k.
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 2.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[out] R      rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 17 mul, 10 add, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_dcm_f32(const float k[3], float theta, float R[9]);

/**
 * @brief Quaternion cos(theta/2) + k sin(theta/2).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |k| = 1.
 * Seed equation: 29, 30.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[out] q      unit quaternion; double[4]
 *
 * @par Operations: 4 mul, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_quat_f64(const double k[3], double theta, double q[4]);

/**
 * @brief Quaternion cos(theta/2) + k sin(theta/2).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |k| = 1.
 * Seed equation: 29, 30.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[out] q      unit quaternion; float[4]
 *
 * @par Operations: 4 mul, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_quat_f32(const float k[3], float theta, float q[4]);

/**
 * @brief DCM of a unit quaternion (form 1 - 2(y^2+z^2) on the diagonal).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] R  rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 11 add, 2 neg
 * (worst-case path, called functions included)
 */
void att_quat_to_dcm_f64(const double q[4], double R[9]);

/**
 * @brief DCM of a unit quaternion (form 1 - 2(y^2+z^2) on the diagonal).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] R  rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 11 add, 2 neg
 * (worst-case path, called functions included)
 */
void att_quat_to_dcm_f32(const float q[4], float R[9]);

/**
 * @brief Hamilton product p (x) q.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all p, q.
 * Seed equation: 32.
 *
 * @param[in]  p  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] r  p (x) q; double[4]
 *
 * @par Operations: 16 mul, 12 add
 * (worst-case path, called functions included)
 */
void att_quat_multiply_f64(const double p[4], const double q[4], double r[4]);

/**
 * @brief Hamilton product p (x) q.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all p, q.
 * Seed equation: 32.
 *
 * @param[in]  p  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] r  p (x) q; float[4]
 *
 * @par Operations: 16 mul, 12 add
 * (worst-case path, called functions included)
 */
void att_quat_multiply_f32(const float p[4], const float q[4], float r[4]);

/**
 * @brief Conjugate q* = [w, -x, -y, -z] (the inverse for unit q).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all q.
 * Seed equation: 33.
 *
 * @param[in]  q   unit quaternion [w, x, y, z]; double[4]
 * @param[out] qc  q*; double[4]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_conjugate_f64(const double q[4], double qc[4]);

/**
 * @brief Conjugate q* = [w, -x, -y, -z] (the inverse for unit q).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all q.
 * Seed equation: 33.
 *
 * @param[in]  q   unit quaternion [w, x, y, z]; float[4]
 * @param[out] qc  q*; float[4]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_conjugate_f32(const float q[4], float qc[4]);

/**
 * @brief q / |q|.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: q != 0 (any finite scale).
 * Seed equation: 30.
 *
 * @param[in]  q   non-zero quaternion; double[4]
 * @param[out] qn  q / |q|; double[4]
 *
 * @par Operations: 20 mul, 9 add, 2 div, 1 sqrt, 5 cmp, 3 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_normalize_f64(const double q[4], double qn[4]);

/**
 * @brief q / |q|.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: q != 0 (any finite scale).
 * Seed equation: 30.
 *
 * @param[in]  q   non-zero quaternion; float[4]
 * @param[out] qn  q / |q|; float[4]
 *
 * @par Operations: 20 mul, 9 add, 2 div, 1 sqrt, 5 cmp, 3 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_normalize_f32(const float q[4], float qn[4]);

/**
 * @brief Rotate v by the unit quaternion q: q (x) [0, v] (x) q*, as 2 (v/2 + s), s = w (u x v) + u
 * x (u x v) (one rounding, no intermediate overflow).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v      vector; double[3]
 * @param[out] v_rot  q (x) v (x) q*; double[3]
 *
 * @par Operations: 18 mul, 15 add
 * (worst-case path, called functions included)
 */
void att_quat_rotate_f64(const double q[4], const double v[3], double v_rot[3]);

/**
 * @brief Rotate v by the unit quaternion q: q (x) [0, v] (x) q*, as 2 (v/2 + s), s = w (u x v) + u
 * x (u x v) (one rounding, no intermediate overflow).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v      vector; float[3]
 * @param[out] v_rot  q (x) v (x) q*; float[3]
 *
 * @par Operations: 18 mul, 15 add
 * (worst-case path, called functions included)
 */
void att_quat_rotate_f32(const float q[4], const float v[3], float v_rot[3]);

/**
 * @brief Unit quaternion of a rotation matrix (Shepperd: branch on the largest of 4w^2, 4x^2,
 * 4y^2, 4z^2), w >= 0; exact at 180 degrees.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 31 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] q  quaternion [w, x, y, z], w >= 0; double[4]
 *
 * @par Operations: 4 mul, 18 add, 4 neg, 1 div, 1 sqrt, 9 cmp, 5 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_quat_f64(const double R[9], double q[4]);

/**
 * @brief Unit quaternion of a rotation matrix (Shepperd: branch on the largest of 4w^2, 4x^2,
 * 4y^2, 4z^2), w >= 0; exact at 180 degrees.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 31 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] q  quaternion [w, x, y, z], w >= 0; float[4]
 *
 * @par Operations: 4 mul, 18 add, 4 neg, 1 div, 1 sqrt, 9 cmp, 5 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_quat_f32(const float R[9], float q[4]);

/**
 * @brief Quaternion of the rotation vector phi: [cos(|phi|/2), phi sin(|phi|/2)/|phi|], Taylor
 * form below the derived switch point.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 29, 23.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] q    unit quaternion [w, x, y, z], w = cos(|phi|/2); double[4]
 *
 * @par Operations: 19 mul, 10 add, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_quat_f64(const double phi[3], double q[4]);

/**
 * @brief Quaternion of the rotation vector phi: [cos(|phi|/2), phi sin(|phi|/2)/|phi|], Taylor
 * form below the derived switch point.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 29, 23.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] q    unit quaternion [w, x, y, z], w = cos(|phi|/2); float[4]
 *
 * @par Operations: 19 mul, 10 add, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_quat_f32(const float phi[3], float q[4]);

/**
 * @brief DCM of the rotation vector phi: I + sin t/t [phi]x + (1-cos t)/t^2 [phi]x^2, evaluated as
 * R(q(phi)) with the half-angle coefficients (no 0/0, no cancellation).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 22, 24, 37.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] R    rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 31 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_f64(const double phi[3], double R[9]);

/**
 * @brief DCM of the rotation vector phi: I + sin t/t [phi]x + (1-cos t)/t^2 [phi]x^2, evaluated as
 * R(q(phi)) with the half-angle coefficients (no 0/0, no cancellation).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 22, 24, 37.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] R    rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 31 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_f32(const float phi[3], float R[9]);

/**
 * @brief First-order approximation I + [phi]x (not orthogonal; error 1/2 [phi]x^2).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: small |phi|.
 * Seed equation: 25 (approximation).
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] R    rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_small_f64(const double phi[3], double R[9]);

/**
 * @brief First-order approximation I + [phi]x (not orthogonal; error 1/2 [phi]x^2).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: small |phi|.
 * Seed equation: 25 (approximation).
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] R    rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_small_f32(const float phi[3], float R[9]);

/**
 * @brief Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate near 0
 * and pi; Taylor form of atan(u)/u below the derived switch point).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 29, 30 (inverted).
 *
 * @param[in]  q    unit quaternion [w, x, y, z]; double[4]
 * @param[out] phi  rotation vector, |phi| <= pi; double[3]
 *
 * @par Operations: 23 mul, 10 add, 4 neg, 3 div, 1 sqrt, 1 trans, 7 cmp, 5 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rotvec_f64(const double q[4], double phi[3]);

/**
 * @brief Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate near 0
 * and pi; Taylor form of atan(u)/u below the derived switch point).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 29, 30 (inverted).
 *
 * @param[in]  q    unit quaternion [w, x, y, z]; float[4]
 * @param[out] phi  rotation vector, |phi| <= pi; float[3]
 *
 * @par Operations: 23 mul, 10 add, 4 neg, 3 div, 1 sqrt, 1 trans, 7 cmp, 5 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rotvec_f32(const float q[4], float phi[3]);

/**
 * @brief Rotation vector of a DCM, via the branch-safe quaternion.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 24 (inverted).
 *
 * @param[in]  R    rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] phi  rotation vector, |phi| <= pi; double[3]
 *
 * @par Operations: 27 mul, 28 add, 8 neg, 4 div, 2 sqrt, 1 trans, 16 cmp, 10 branch, 2 call, 6 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rotvec_f64(const double R[9], double phi[3]);

/**
 * @brief Rotation vector of a DCM, via the branch-safe quaternion.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 24 (inverted).
 *
 * @param[in]  R    rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] phi  rotation vector, |phi| <= pi; float[3]
 *
 * @par Operations: 27 mul, 28 add, 8 neg, 4 div, 2 sqrt, 1 trans, 16 cmp, 10 branch, 2 call, 6 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rotvec_f32(const float R[9], float phi[3]);

/**
 * @brief DCM of intrinsic xyz: R_x(a1) R_y(a2) R_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic xyz: R_x(a1) R_y(a2) R_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic xyz: q_x(a1) (x) q_y(a2) (x) q_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic xyz: q_x(a1) (x) q_y(a2) (x) q_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic xyz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic xyz angles; double[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyz_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic xyz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic xyz angles; float[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyz_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic xyz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xyz angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyz_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic xyz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xyz angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyz_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic xzy: R_x(a1) R_z(a2) R_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic xzy: R_x(a1) R_z(a2) R_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic xzy: q_x(a1) (x) q_z(a2) (x) q_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic xzy: q_x(a1) (x) q_z(a2) (x) q_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic xzy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic xzy angles; double[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzy_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic xzy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic xzy angles; float[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzy_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic xzy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xzy angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzy_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic xzy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xzy angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzy_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic yxz: R_y(a1) R_x(a2) R_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic yxz: R_y(a1) R_x(a2) R_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic yxz: q_y(a1) (x) q_x(a2) (x) q_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic yxz: q_y(a1) (x) q_x(a2) (x) q_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic yxz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic yxz angles; double[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxz_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic yxz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic yxz angles; float[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxz_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic yxz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yxz angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxz_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic yxz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yxz angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxz_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic yzx: R_y(a1) R_z(a2) R_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic yzx: R_y(a1) R_z(a2) R_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic yzx: q_y(a1) (x) q_z(a2) (x) q_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic yzx: q_y(a1) (x) q_z(a2) (x) q_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic yzx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic yzx angles; double[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzx_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic yzx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic yzx angles; float[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzx_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic yzx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yzx angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzx_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic yzx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yzx angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzx_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic zxy: R_z(a1) R_x(a2) R_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic zxy: R_z(a1) R_x(a2) R_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic zxy: q_z(a1) (x) q_x(a2) (x) q_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 36.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic zxy: q_z(a1) (x) q_x(a2) (x) q_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 36.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic zxy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic zxy angles; double[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxy_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic zxy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic zxy angles; float[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxy_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic zxy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zxy angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxy_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic zxy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zxy angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxy_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic zyx: R_z(a1) R_y(a2) R_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic zyx: R_z(a1) R_y(a2) R_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic zyx: q_z(a1) (x) q_y(a2) (x) q_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 15 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic zyx: q_z(a1) (x) q_y(a2) (x) q_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 15 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic zyx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (generalised).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic zyx angles; double[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyx_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic zyx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (generalised).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic zyx angles; float[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyx_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic zyx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zyx angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyx_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic zyx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zyx angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyx_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic xyx: R_x(a1) R_y(a2) R_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic xyx: R_x(a1) R_y(a2) R_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic xyx: q_x(a1) (x) q_y(a2) (x) q_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic xyx: q_x(a1) (x) q_y(a2) (x) q_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic xyx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic xyx angles; double[3]
 *
 * @par Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyx_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic xyx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic xyx angles; float[3]
 *
 * @par Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyx_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic xyx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xyx angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyx_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic xyx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xyx angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyx_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic xzx: R_x(a1) R_z(a2) R_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic xzx: R_x(a1) R_z(a2) R_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic xzx: q_x(a1) (x) q_z(a2) (x) q_x(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic xzx: q_x(a1) (x) q_z(a2) (x) q_x(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic xzx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic xzx angles; double[3]
 *
 * @par Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzx_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic xzx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic xzx angles; float[3]
 *
 * @par Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzx_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic xzx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xzx angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzx_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic xzx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic xzx angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzx_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic yxy: R_y(a1) R_x(a2) R_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic yxy: R_y(a1) R_x(a2) R_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic yxy: q_y(a1) (x) q_x(a2) (x) q_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic yxy: q_y(a1) (x) q_x(a2) (x) q_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic yxy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic yxy angles; double[3]
 *
 * @par Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxy_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic yxy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic yxy angles; float[3]
 *
 * @par Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxy_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic yxy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yxy angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxy_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic yxy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yxy angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxy_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic yzy: R_y(a1) R_z(a2) R_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic yzy: R_y(a1) R_z(a2) R_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic yzy: q_y(a1) (x) q_z(a2) (x) q_y(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic yzy: q_y(a1) (x) q_z(a2) (x) q_y(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic yzy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic yzy angles; double[3]
 *
 * @par Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzy_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic yzy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic yzy angles; float[3]
 *
 * @par Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzy_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic yzy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yzy angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzy_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic yzy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic yzy angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzy_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic zxz: R_z(a1) R_x(a2) R_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic zxz: R_z(a1) R_x(a2) R_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic zxz: q_z(a1) (x) q_x(a2) (x) q_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic zxz: q_z(a1) (x) q_x(a2) (x) q_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 16 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic zxz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic zxz angles; double[3]
 *
 * @par Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxz_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic zxz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic zxz angles; float[3]
 *
 * @par Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxz_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic zxz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zxz angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxz_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic zxz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zxz angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxz_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of intrinsic zyz: R_z(a1) R_y(a2) R_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] R       rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_dcm_f64(const double angles[3], double R[9]);

/**
 * @brief DCM of intrinsic zyz: R_z(a1) R_y(a2) R_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] R       rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 13 mul, 4 add, 2 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_dcm_f32(const float angles[3], float R[9]);

/**
 * @brief Quaternion of intrinsic zyz: q_z(a1) (x) q_y(a2) (x) q_z(a3).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] q       unit quaternion; double[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_quat_f64(const double angles[3], double q[4]);

/**
 * @brief Quaternion of intrinsic zyz: q_z(a1) (x) q_y(a2) (x) q_z(a3).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] q       unit quaternion; float[4]
 *
 * @par Operations: 17 mul, 4 add, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_quat_f32(const float angles[3], float q[4]);

/**
 * @brief Intrinsic zyz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[out] angles  intrinsic zyz angles; double[3]
 *
 * @par Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyz_f64(const double q[4], double angles[3]);

/**
 * @brief Intrinsic zyz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[out] angles  intrinsic zyz angles; float[3]
 *
 * @par Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyz_f32(const float q[4], float angles[3]);

/**
 * @brief Intrinsic zyz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zyz angles; double[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyz_f64(const double R[9], double angles[3]);

/**
 * @brief Intrinsic zyz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angles  intrinsic zyz angles; float[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyz_f32(const float R[9], float angles[3]);

/**
 * @brief DCM of roll, pitch, yaw (intrinsic zyx).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[out] R    rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_dcm_f64(const double rpy[3], double R[9]);

/**
 * @brief DCM of roll, pitch, yaw (intrinsic zyx).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[out] R    rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 1 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_dcm_f32(const float rpy[3], float R[9]);

/**
 * @brief Quaternion of roll, pitch, yaw.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[out] q    unit quaternion; double[4]
 *
 * @par Operations: 15 mul, 4 add, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_quat_f64(const double rpy[3], double q[4]);

/**
 * @brief Quaternion of roll, pitch, yaw.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[out] q    unit quaternion; float[4]
 *
 * @par Operations: 15 mul, 4 add, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_quat_f32(const float rpy[3], float q[4]);

/**
 * @brief Roll, pitch, yaw of q (eq. 34 with atan2; pitch in [-pi/2, pi/2]).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (corrected: atan2).
 *
 * @param[in]  q    unit quaternion [w, x, y, z]; double[4]
 * @param[out] rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 1 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rpy_f64(const double q[4], double rpy[3]);

/**
 * @brief Roll, pitch, yaw of q (eq. 34 with atan2; pitch in [-pi/2, pi/2]).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (corrected: atan2).
 *
 * @param[in]  q    unit quaternion [w, x, y, z]; float[4]
 * @param[out] rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 *
 * @par Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 1 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rpy_f32(const float q[4], float rpy[3]);

/**
 * @brief Roll, pitch, yaw of a DCM.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 34.
 *
 * @param[in]  R    rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rpy_f64(const double R[9], double rpy[3]);

/**
 * @brief Roll, pitch, yaw of a DCM.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 34.
 *
 * @param[in]  R    rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 *
 * @par Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rpy_f32(const float R[9], float rpy[3]);

/**
 * @brief C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  att  [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                  double[3]
 * @param[out] R    rotation matrix; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_att_to_dcm_f64(const double att[3], double R[9]);

/**
 * @brief C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  att  [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                  float[3]
 * @param[out] R    rotation matrix; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 12 mul, 4 add, 2 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_att_to_dcm_f32(const float att[3], float R[9]);

/**
 * @brief Seed section IV attitude [pitch, roll, yaw] of a DCM; pitch in [-pi/2, pi/2].
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R    rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] att  [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                  double[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_att_f64(const double R[9], double att[3]);

/**
 * @brief Seed section IV attitude [pitch, roll, yaw] of a DCM; pitch in [-pi/2, pi/2].
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R    rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] att  [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                  float[3]
 *
 * @par Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_att_f32(const float R[9], float att[3]);

/**
 * @brief Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from q(t
 * + h) = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q| = 1.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: all q, omega.
 * Seed equation: - (32 applied).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] qdot   dq/dt [1/s]; double[4]
 *
 * @par Operations: 15 mul, 8 add, 1 neg
 * (worst-case path, called functions included)
 */
void att_quat_derivative_f64(const double q[4], const double omega[3], double qdot[4]);

/**
 * @brief Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from q(t
 * + h) = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q| = 1.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: all q, omega.
 * Seed equation: - (32 applied).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] qdot   dq/dt [1/s]; float[4]
 *
 * @par Operations: 15 mul, 8 add, 1 neg
 * (worst-case path, called functions included)
 */
void att_quat_derivative_f32(const float q[4], const float omega[3], float qdot[4]);

/**
 * @brief DCM kinematics Rdot = R [omega]x, omega the body rate; derived from R(t + h) = R(t)
 * exp([omega]x h) (an attitude R is a rotation; any R is accepted).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all R, omega.
 * Seed equation: - (21 applied).
 *
 * @param[in]  R      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] Rdot   dR/dt [1/s], row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 18 mul, 9 add
 * (worst-case path, called functions included)
 */
void att_dcm_derivative_f64(const double R[9], const double omega[3], double Rdot[9]);

/**
 * @brief DCM kinematics Rdot = R [omega]x, omega the body rate; derived from R(t + h) = R(t)
 * exp([omega]x h) (an attitude R is a rotation; any R is accepted).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all R, omega.
 * Seed equation: - (21 applied).
 *
 * @param[in]  R      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] Rdot   dR/dt [1/s], row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 18 mul, 9 add
 * (worst-case path, called functions included)
 */
void att_dcm_derivative_f32(const float R[9], const float omega[3], float Rdot[9]);

/**
 * @brief Exact attitude update for constant body rate omega over dt: q (x) q(omega dt), normalised
 * (so a q that drifted off |q| = 1 is brought back; q(phi) as rotvec_to_quat: derived Taylor
 * branch below its switch point, finite for every finite omega dt, also |omega dt| near 2 pi).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt      time step [s]; double
 * @param[out] q_next  unit quaternion q (x) exp(omega dt/2); double[4]
 *
 * @par Operations: 58 mul, 31 add, 4 div, 2 sqrt, 2 trans, 8 cmp, 6 branch, 3 call, 7 abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_f64(const double q[4], const double omega[3], double dt, double q_next[4]);

/**
 * @brief Exact attitude update for constant body rate omega over dt: q (x) q(omega dt), normalised
 * (so a q that drifted off |q| = 1 is brought back; q(phi) as rotvec_to_quat: derived Taylor
 * branch below its switch point, finite for every finite omega dt, also |omega dt| near 2 pi).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt      time step [s]; float
 * @param[out] q_next  unit quaternion q (x) exp(omega dt/2); float[4]
 *
 * @par Operations: 58 mul, 31 add, 4 div, 2 sqrt, 2 trans, 8 cmp, 6 branch, 3 call, 7 abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_f32(const float q[4], const float omega[3], float dt, float q_next[4]);

/**
 * @brief Exact attitude update for constant body rate omega over dt: R exp([omega dt]x)
 * (rotvec_to_dcm of phi = omega dt, then the product; not re-orthonormalised, so an orthogonality
 * error of R is carried, not corrected).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt      time step [s]; double
 * @param[out] R_next  R exp([omega dt]x), row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 61 mul, 39 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_f64(const double R[9], const double omega[3], double dt, double R_next[9]);

/**
 * @brief Exact attitude update for constant body rate omega over dt: R exp([omega dt]x)
 * (rotvec_to_dcm of phi = omega dt, then the product; not re-orthonormalised, so an orthogonality
 * error of R is carried, not corrected).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt      time step [s]; float
 * @param[out] R_next  R exp([omega dt]x), row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 61 mul, 39 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_f32(const float R[9], const float omega[3], float dt, float R_next[9]);

/**
 * @brief Body angular velocity of intrinsic xyz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_z.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic xyz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_z.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic xyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic xyz angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyz_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic xyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic xyz angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyz_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic xzy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_y.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic xzy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_y.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic xzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic xzy angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzy_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic xzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic xzy angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzy_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic yxz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_z.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic yxz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_z.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic yxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic yxz angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxz_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic yxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic yxz angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxz_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic yzx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_x.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic yzx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_x.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic yzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic yzx angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzx_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic yzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic yzx angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzx_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic zxy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_y.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic zxy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_y.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic zxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic zxy angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxy_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic zxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic zxy angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxy_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic zyx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_x.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic zyx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_x.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic zyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic zyx angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyx_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic zyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic zyx angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyx_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic xyx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_x.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic xyx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_x.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic xyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic xyx angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyx_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic xyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic xyx angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyx_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic xzx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_x.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic xzx angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_x.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic xzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic xzx angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzx_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic xzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic xzx angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzx_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic yxy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_y.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic yxy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_y.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic yxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic yxy angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxy_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic yxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic yxy angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxy_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic yzy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_y.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic yzy angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_y.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic yzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic yzy angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzy_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic yzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic yzy angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzy_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic zxz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_z.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic zxz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_z.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic zxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic zxz angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxz_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic zxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic zxz angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxz_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body angular velocity of intrinsic zyz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_z.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] omega   body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3]);

/**
 * @brief Body angular velocity of intrinsic zyz angles changing at `rates`: omega = J(alpha2,
 * alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_z.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] omega   body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3]);

/**
 * @brief Intrinsic zyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] rates   intrinsic zyz angle rates [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyz_rates_f64(const double angles[3], const double omega[3], double rates[3]);

/**
 * @brief Intrinsic zyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det
 * J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] rates   intrinsic zyz angle rates [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyz_rates_f32(const float angles[3], const float omega[3], float rates[3]);

/**
 * @brief Body rate of roll, pitch, yaw changing at rpy_rates.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rpy_rates.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[in]  rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; double[3]
 * @param[out] omega      body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_rpy_rates_to_omega_f64(const double rpy[3], const double rpy_rates[3], double omega[3]);

/**
 * @brief Body rate of roll, pitch, yaw changing at rpy_rates.
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rpy_rates.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[in]  rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; float[3]
 * @param[out] omega      body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_rpy_rates_to_omega_f32(const float rpy[3], const float rpy_rates[3], float omega[3]);

/**
 * @brief Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[in]  omega      body angular velocity [rad/s], body frame; double[3]
 * @param[out] rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_rpy_rates_f64(const double rpy[3], const double omega[3], double rpy_rates[3]);

/**
 * @brief Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[in]  omega      body angular velocity [rad/s], body frame; float[3]
 * @param[out] rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_rpy_rates_f32(const float rpy[3], const float omega[3], float rpy_rates[3]);

/**
 * @brief Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at att_rates.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all att_rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); double[3]
 * @param[in]  att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; double[3]
 * @param[out] omega      body angular velocity [rad/s]; double[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_att_rates_to_omega_f64(const double att[3], const double att_rates[3], double omega[3]);

/**
 * @brief Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at att_rates.
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all att_rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); float[3]
 * @param[in]  att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; float[3]
 * @param[out] omega      body angular velocity [rad/s]; float[3]
 *
 * @par Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_att_rates_to_omega_f32(const float att[3], const float att_rates[3], float omega[3]);

/**
 * @brief Seed section IV attitude rates [pitch, roll, yaw] of the body rate omega; NaN at pitch =
 * +-pi/2.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); double[3]
 * @param[in]  omega      body angular velocity [rad/s], body frame; double[3]
 * @param[out] att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; double[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_att_rates_f64(const double att[3], const double omega[3], double att_rates[3]);

/**
 * @brief Seed section IV attitude rates [pitch, roll, yaw] of the body rate omega; NaN at pitch =
 * +-pi/2.
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); float[3]
 * @param[in]  omega      body angular velocity [rad/s], body frame; float[3]
 * @param[out] att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; float[3]
 *
 * @par Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_att_rates_f32(const float att[3], const float omega[3], float att_rates[3]);

/**
 * @brief Bortz rotation-vector equation phi_dot = omega + 1/2 phi x omega + (1 - (theta/2)
 * cot(theta/2))/theta^2 phi x (phi x omega), theta = |phi|: the inverse right Jacobian of SO(3)
 * applied to the body rate (derived); Taylor form of the coefficient below the derived switch
 * point. Singular at |phi| = 2 pi (the coefficient has a pole: about 1/(theta (2 pi - theta))
 * there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi with |phi| < 2 pi, all omega.
 * Seed equation: - (extends 25).
 *
 * @param[in]  phi      rotation vector theta*axis, |phi| < 2 pi; double[3]
 * @param[in]  omega    body angular rate [rad/s] (R^T dR/dt = [omega]x); double[3]
 * @param[out] phi_dot  d phi / dt; double[3]
 *
 * @par Operations: 34 mul, 27 add, 2 div, 1 sqrt, 1 trans, 1 cmp, 1 branch
 * (worst-case path, called functions included)
 */
void att_rotvec_derivative_f64(const double phi[3], const double omega[3], double phi_dot[3]);

/**
 * @brief Bortz rotation-vector equation phi_dot = omega + 1/2 phi x omega + (1 - (theta/2)
 * cot(theta/2))/theta^2 phi x (phi x omega), theta = |phi|: the inverse right Jacobian of SO(3)
 * applied to the body rate (derived); Taylor form of the coefficient below the derived switch
 * point. Singular at |phi| = 2 pi (the coefficient has a pole: about 1/(theta (2 pi - theta))
 * there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi with |phi| < 2 pi, all omega.
 * Seed equation: - (extends 25).
 *
 * @param[in]  phi      rotation vector theta*axis, |phi| < 2 pi; float[3]
 * @param[in]  omega    body angular rate [rad/s] (R^T dR/dt = [omega]x); float[3]
 * @param[out] phi_dot  d phi / dt; float[3]
 *
 * @par Operations: 34 mul, 27 add, 2 div, 1 sqrt, 1 trans, 1 cmp, 1 branch
 * (worst-case path, called functions included)
 */
void att_rotvec_derivative_f32(const float phi[3], const float omega[3], float phi_dot[3]);

/**
 * @brief Coning-compensated rotation vector from N = 1 gyro angle increments over equal
 * subintervals: the plain sum (no coning correction); coning drift per update a^2 (Omega T/1)^3
 * 1/12 (half-apex angle a, cone frequency Omega, update time T).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  1 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[3], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; double[3]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n1_f64(const double dtheta[3], double phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 1 gyro angle increments over equal
 * subintervals: the plain sum (no coning correction); coning drift per update a^2 (Omega T/1)^3
 * 1/12 (half-apex angle a, cone frequency Omega, update time T).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  1 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[3], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; float[3]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n1_f32(const float dtheta[3], float phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 2 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<2) k_i dtheta_i) x dtheta_2, k = (2/3) derived for
 * classical coning; coning drift per update a^2 (Omega T/2)^5 1/30 (half-apex angle a, cone
 * frequency Omega, update time T).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  2 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[6], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; double[3]
 *
 * @par Operations: 9 mul, 9 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n2_f64(const double dtheta[6], double phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 2 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<2) k_i dtheta_i) x dtheta_2, k = (2/3) derived for
 * classical coning; coning drift per update a^2 (Omega T/2)^5 1/30 (half-apex angle a, cone
 * frequency Omega, update time T).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  2 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[6], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; float[3]
 *
 * @par Operations: 9 mul, 9 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n2_f32(const float dtheta[6], float phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 3 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<3) k_i dtheta_i) x dtheta_3, k = (9/20, 27/20) derived for
 * classical coning; coning drift per update a^2 (Omega T/3)^7 3/280 (half-apex angle a, cone
 * frequency Omega, update time T).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  3 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[9], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; double[3]
 *
 * @par Operations: 12 mul, 15 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n3_f64(const double dtheta[9], double phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 3 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<3) k_i dtheta_i) x dtheta_3, k = (9/20, 27/20) derived for
 * classical coning; coning drift per update a^2 (Omega T/3)^7 3/280 (half-apex angle a, cone
 * frequency Omega, update time T).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  3 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[9], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; float[3]
 *
 * @par Operations: 12 mul, 15 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n3_f32(const float dtheta[9], float phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 4 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<4) k_i dtheta_i) x dtheta_4, k = (18/35, 92/105, 214/105)
 * derived for classical coning; coning drift per update a^2 (Omega T/4)^9 1/315 (half-apex angle
 * a, cone frequency Omega, update time T).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  4 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[12], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; double[3]
 *
 * @par Operations: 15 mul, 21 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n4_f64(const double dtheta[12], double phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 4 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<4) k_i dtheta_i) x dtheta_4, k = (18/35, 92/105, 214/105)
 * derived for classical coning; coning drift per update a^2 (Omega T/4)^9 1/315 (half-apex angle
 * a, cone frequency Omega, update time T).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  4 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[12], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; float[3]
 *
 * @par Operations: 15 mul, 21 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n4_f32(const float dtheta[12], float phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 5 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<5) k_i dtheta_i) x dtheta_5, k = (125/252, 25/24, 325/252,
 * 1375/504) derived for classical coning; coning drift per update a^2 (Omega T/5)^11 5/5544
 * (half-apex angle a, cone frequency Omega, update time T).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  5 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[15], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; double[3]
 *
 * @par Operations: 18 mul, 27 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n5_f64(const double dtheta[15], double phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 5 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<5) k_i dtheta_i) x dtheta_5, k = (125/252, 25/24, 325/252,
 * 1375/504) derived for classical coning; coning drift per update a^2 (Omega T/5)^11 5/5544
 * (half-apex angle a, cone frequency Omega, update time T).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  5 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[15], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; float[3]
 *
 * @par Operations: 18 mul, 27 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n5_f32(const float dtheta[15], float phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 6 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<6) k_i dtheta_i) x dtheta_6, k = (463/924, 2279/2310,
 * 608/385, 3917/2310, 15797/4620) derived for classical coning; coning drift per update a^2 (Omega
 * T/6)^13 1/4004 (half-apex angle a, cone frequency Omega, update time T).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  6 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[18], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; double[3]
 *
 * @par Operations: 21 mul, 33 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n6_f64(const double dtheta[18], double phi[3]);

/**
 * @brief Coning-compensated rotation vector from N = 6 gyro angle increments over equal
 * subintervals: sum dtheta_i + (sum_(i<6) k_i dtheta_i) x dtheta_6, k = (463/924, 2279/2310,
 * 608/385, 3917/2310, 15797/4620) derived for classical coning; coning drift per update a^2 (Omega
 * T/6)^13 1/4004 (half-apex angle a, cone frequency Omega, update time T).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  6 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[18], element (i, j) at [3*i + j]
 * @param[out] phi     attitude-update rotation vector; float[3]
 *
 * @par Operations: 21 mul, 33 add
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n6_f32(const float dtheta[18], float phi[3]);

/**
 * @brief Right Jacobian of SO(3), Jr(phi) = sum (-[phi]x)^n/(n+1)! = I - (1-cos t)/t^2 [phi]x +
 * (t-sin t)/t^3 [phi]x^2, t = |phi|; exp(phi + d) = exp(phi) exp(Jr d) + O(d^2). Evaluated as sin
 * t/t I + (t-sin t)/t^3 phi phi^T - (1-cos t)/t^2 [phi]x with derived Taylor branches. Jr(dtheta)
 * is the tangent Jacobian of q boxplus dtheta w.r.t. dtheta (that w.r.t. q is
 * rotvec_to_dcm(-dtheta)).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] Jr   right Jacobian, row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 33 mul, 23 add, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_f64(const double phi[3], double Jr[9]);

/**
 * @brief Right Jacobian of SO(3), Jr(phi) = sum (-[phi]x)^n/(n+1)! = I - (1-cos t)/t^2 [phi]x +
 * (t-sin t)/t^3 [phi]x^2, t = |phi|; exp(phi + d) = exp(phi) exp(Jr d) + O(d^2). Evaluated as sin
 * t/t I + (t-sin t)/t^3 phi phi^T - (1-cos t)/t^2 [phi]x with derived Taylor branches. Jr(dtheta)
 * is the tangent Jacobian of q boxplus dtheta w.r.t. dtheta (that w.r.t. q is
 * rotvec_to_dcm(-dtheta)).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] Jr   right Jacobian, row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 33 mul, 23 add, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_f32(const float phi[3], float Jr[9]);

/**
 * @brief Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); exp(phi + d) =
 * exp(Jl d) exp(phi) + O(d^2).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] Jl   Left Jacobian of SO(3), row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 33 mul, 23 add, 3 neg, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_f64(const double phi[3], double Jl[9]);

/**
 * @brief Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); exp(phi + d) =
 * exp(Jl d) exp(phi) + O(d^2).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] Jl   Left Jacobian of SO(3), row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 33 mul, 23 add, 3 neg, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_f32(const float phi[3], float Jl[9]);

/**
 * @brief Inverse right Jacobian of SO(3), Jr(phi)^-1 = I + [phi]x/2 + (1-(t/2)cot(t/2))/t^2
 * [phi]x^2, t = |phi| (solved for symbolically; proven Jr Jr^-1 = I). Evaluated as (t/2)cot(t/2) I
 * + (1-(t/2)cot(t/2))/t^2 phi phi^T + [phi]x/2 with derived Taylor branches. Meant for |phi| < 2
 * pi (boxminus results have |phi| <= pi): it grows like 1/(2 pi - |phi|) towards 2 pi and is
 * inf/NaN at |phi| = 2 pi k, k >= 1 (det Jr = 0).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi     rotation vector theta*axis; double[3]
 * @param[out] Jr_inv  inverse right Jacobian, row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 31 mul, 25 add, 2 div, 1 sqrt, 1 trans, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_inv_f64(const double phi[3], double Jr_inv[9]);

/**
 * @brief Inverse right Jacobian of SO(3), Jr(phi)^-1 = I + [phi]x/2 + (1-(t/2)cot(t/2))/t^2
 * [phi]x^2, t = |phi| (solved for symbolically; proven Jr Jr^-1 = I). Evaluated as (t/2)cot(t/2) I
 * + (1-(t/2)cot(t/2))/t^2 phi phi^T + [phi]x/2 with derived Taylor branches. Meant for |phi| < 2
 * pi (boxminus results have |phi| <= pi): it grows like 1/(2 pi - |phi|) towards 2 pi and is
 * inf/NaN at |phi| = 2 pi k, k >= 1 (det Jr = 0).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi     rotation vector theta*axis; float[3]
 * @param[out] Jr_inv  inverse right Jacobian, row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 31 mul, 25 add, 2 div, 1 sqrt, 1 trans, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_inv_f32(const float phi[3], float Jr_inv[9]);

/**
 * @brief Inverse left Jacobian of SO(3), Jl(phi)^-1 = Jr(-phi)^-1 (proven) = I - [phi]x/2 +
 * (1-(t/2)cot(t/2))/t^2 [phi]x^2; meant for |phi| < 2 pi, singular at |phi| = 2 pi k, k >= 1.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi     rotation vector theta*axis; double[3]
 * @param[out] Jl_inv  Inverse left Jacobian of SO(3), row-major; double[9], element (i, j) at [3*i
 *                     + j]
 *
 * @par Operations: 31 mul, 25 add, 3 neg, 2 div, 1 sqrt, 1 trans, 2 cmp, 2 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_inv_f64(const double phi[3], double Jl_inv[9]);

/**
 * @brief Inverse left Jacobian of SO(3), Jl(phi)^-1 = Jr(-phi)^-1 (proven) = I - [phi]x/2 +
 * (1-(t/2)cot(t/2))/t^2 [phi]x^2; meant for |phi| < 2 pi, singular at |phi| = 2 pi k, k >= 1.
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi     rotation vector theta*axis; float[3]
 * @param[out] Jl_inv  Inverse left Jacobian of SO(3), row-major; float[9], element (i, j) at [3*i
 *                     + j]
 *
 * @par Operations: 31 mul, 25 add, 3 neg, 2 div, 1 sqrt, 1 trans, 2 cmp, 2 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_inv_f32(const float phi[3], float Jl_inv[9]);

/**
 * @brief q boxplus dtheta = q (x) exp(dtheta/2) (right, body-frame increment; the sign of the
 * result is not normalised). Its tangent Jacobians: Jr(dtheta) w.r.t. dtheta (so3_right_jacobian),
 * rotvec_to_dcm(-dtheta) w.r.t. q.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all finite dtheta, |q| = 1.
 * Seed equation: -.
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[in]  dtheta  rotation vector increment (body frame); double[3]
 * @param[out] qp      q (x) exp(dtheta/2); double[4]
 *
 * @par Operations: 35 mul, 22 add, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxplus_f64(const double q[4], const double dtheta[3], double qp[4]);

/**
 * @brief q boxplus dtheta = q (x) exp(dtheta/2) (right, body-frame increment; the sign of the
 * result is not normalised). Its tangent Jacobians: Jr(dtheta) w.r.t. dtheta (so3_right_jacobian),
 * rotvec_to_dcm(-dtheta) w.r.t. q.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all finite dtheta, |q| = 1.
 * Seed equation: -.
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[in]  dtheta  rotation vector increment (body frame); float[3]
 * @param[out] qp      q (x) exp(dtheta/2); float[4]
 *
 * @par Operations: 35 mul, 22 add, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxplus_f32(const float q[4], const float dtheta[3], float qp[4]);

/**
 * @brief q1 boxminus q0 = log(q0* (x) q1), the shortest rotation vector (|dtheta| <= pi) with q0
 * boxplus dtheta = +-q1.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q1| = 1, |q0| = 1.
 * Seed equation: -.
 *
 * @param[in]  q1      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q0      unit quaternion [w, x, y, z]; double[4]
 * @param[out] dtheta  log(q0* (x) q1), |dtheta| <= pi; double[3]
 *
 * @par Operations: 39 mul, 22 add, 7 neg, 3 div, 1 sqrt, 1 trans, 7 cmp, 5 branch, 2 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxminus_f64(const double q1[4], const double q0[4], double dtheta[3]);

/**
 * @brief q1 boxminus q0 = log(q0* (x) q1), the shortest rotation vector (|dtheta| <= pi) with q0
 * boxplus dtheta = +-q1.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q1| = 1, |q0| = 1.
 * Seed equation: -.
 *
 * @param[in]  q1      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q0      unit quaternion [w, x, y, z]; float[4]
 * @param[out] dtheta  log(q0* (x) q1), |dtheta| <= pi; float[3]
 *
 * @par Operations: 39 mul, 22 add, 7 neg, 3 div, 1 sqrt, 1 trans, 7 cmp, 5 branch, 2 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxminus_f32(const float q1[4], const float q0[4], float dtheta[3]);

/**
 * @brief R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite dtheta, R orthonormal, det R = 1.
 * Seed equation: -.
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  dtheta  rotation vector increment (body frame); double[3]
 * @param[out] Rp      R exp([dtheta]x); double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 58 mul, 39 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxplus_f64(const double R[9], const double dtheta[3], double Rp[9]);

/**
 * @brief R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite dtheta, R orthonormal, det R = 1.
 * Seed equation: -.
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  dtheta  rotation vector increment (body frame); float[3]
 * @param[out] Rp      R exp([dtheta]x); float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 58 mul, 39 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxplus_f32(const float R[9], const float dtheta[3], float Rp[9]);

/**
 * @brief R1 boxminus R0 = log(R0^T R1), the shortest rotation vector (|dtheta| <= pi), via the
 * branch-safe quaternion (dcm_to_rotvec).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.
 * Seed equation: -.
 *
 * @param[in]  R1      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  R0      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] dtheta  log(R0^T R1), |dtheta| <= pi; double[3]
 *
 * @par Operations: 54 mul, 46 add, 8 neg, 4 div, 2 sqrt, 1 trans, 16 cmp, 10 branch, 3 call, 6 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxminus_f64(const double R1[9], const double R0[9], double dtheta[3]);

/**
 * @brief R1 boxminus R0 = log(R0^T R1), the shortest rotation vector (|dtheta| <= pi), via the
 * branch-safe quaternion (dcm_to_rotvec).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.
 * Seed equation: -.
 *
 * @param[in]  R1      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  R0      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] dtheta  log(R0^T R1), |dtheta| <= pi; float[3]
 *
 * @par Operations: 54 mul, 46 add, 8 neg, 4 div, 2 sqrt, 1 trans, 16 cmp, 10 branch, 3 call, 6 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxminus_f32(const float R1[9], const float R0[9], float dtheta[3]);

/**
 * @brief d((q1 boxplus e) boxminus q0)/de at e = 0: Jr^-1(q1 boxminus q0) (tangent Jacobian; the
 * same for dcm_boxminus).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q1| = 1, |q0| = 1.
 * Seed equation: -.
 *
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J   tangent Jacobian, row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 70 mul, 47 add, 7 neg, 5 div, 2 sqrt, 2 trans, 9 cmp, 7 branch, 4 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxminus_jacobian_q1_f64(const double q1[4], const double q0[4], double J[9]);

/**
 * @brief d((q1 boxplus e) boxminus q0)/de at e = 0: Jr^-1(q1 boxminus q0) (tangent Jacobian; the
 * same for dcm_boxminus).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q1| = 1, |q0| = 1.
 * Seed equation: -.
 *
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J   tangent Jacobian, row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 70 mul, 47 add, 7 neg, 5 div, 2 sqrt, 2 trans, 9 cmp, 7 branch, 4 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxminus_jacobian_q1_f32(const float q1[4], const float q0[4], float J[9]);

/**
 * @brief d(q1 boxminus (q0 boxplus e))/de at e = 0: -Jl^-1(q1 boxminus q0) (tangent Jacobian; the
 * same for dcm_boxminus).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q1| = 1, |q0| = 1.
 * Seed equation: -.
 *
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J   tangent Jacobian, row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 70 mul, 47 add, 19 neg, 5 div, 2 sqrt, 2 trans, 9 cmp, 7 branch, 5 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxminus_jacobian_q0_f64(const double q1[4], const double q0[4], double J[9]);

/**
 * @brief d(q1 boxminus (q0 boxplus e))/de at e = 0: -Jl^-1(q1 boxminus q0) (tangent Jacobian; the
 * same for dcm_boxminus).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q1| = 1, |q0| = 1.
 * Seed equation: -.
 *
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J   tangent Jacobian, row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 70 mul, 47 add, 19 neg, 5 div, 2 sqrt, 2 trans, 9 cmp, 7 branch, 5 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxminus_jacobian_q0_f32(const float q1[4], const float q0[4], float J[9]);

/**
 * @brief Rotate v by the inverse of q: R(q)^T v (= quat_rotate(q*, v); the passive transform v_b =
 * C_n^b v_n).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v      vector; double[3]
 * @param[out] v_rot  R(q)^T v = q* (x) v (x) q; double[3]
 *
 * @par Operations: 18 mul, 15 add, 3 neg, 2 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_f64(const double q[4], const double v[3], double v_rot[3]);

/**
 * @brief Rotate v by the inverse of q: R(q)^T v (= quat_rotate(q*, v); the passive transform v_b =
 * C_n^b v_n).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v      vector; float[3]
 * @param[out] v_rot  R(q)^T v = q* (x) v (x) q; float[3]
 *
 * @par Operations: 18 mul, 15 add, 3 neg, 2 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_f32(const float q[4], const float v[3], float v_rot[3]);

/**
 * @brief Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos of a
 * dot product: accurate near 0 and pi; q and -q are the same attitude). NaN for non-finite input.
 * The angle has no derivative at 0 (a cone point: |v| of the relative rotation) and at pi (a kink
 * of |w|, q and -q being one attitude); its Jacobians are NaN exactly there and finite, the
 * derivative of the computed relative rotation, everywhere else.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1.
 * Seed equation: -.
 *
 * @param[in]  q0     unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q1     unit quaternion [w, x, y, z]; double[4]
 * @param[out] angle  geodesic distance [rad], in [0, pi]; double
 *
 * @par Operations: 20 mul, 21 add, 4 neg, 1 sqrt, 1 trans, 7 cmp, 4 branch, 1 call, 5 abs
 * (worst-case path, called functions included)
 */
void att_quat_angle_f64(const double q0[4], const double q1[4], double *angle);

/**
 * @brief Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos of a
 * dot product: accurate near 0 and pi; q and -q are the same attitude). NaN for non-finite input.
 * The angle has no derivative at 0 (a cone point: |v| of the relative rotation) and at pi (a kink
 * of |w|, q and -q being one attitude); its Jacobians are NaN exactly there and finite, the
 * derivative of the computed relative rotation, everywhere else.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1.
 * Seed equation: -.
 *
 * @param[in]  q0     unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q1     unit quaternion [w, x, y, z]; float[4]
 * @param[out] angle  geodesic distance [rad], in [0, pi]; float
 *
 * @par Operations: 20 mul, 21 add, 4 neg, 1 sqrt, 1 trans, 7 cmp, 4 branch, 1 call, 5 abs
 * (worst-case path, called functions included)
 */
void att_quat_angle_f32(const float q0[4], const float q1[4], float *angle);

/**
 * @brief Angle of the rotation M = R0^T R1: 2 atan2(|v|, w) of its quaternion (dcm_to_quat,
 * Shepperd's branches: not acos of the trace, and near pi the axis comes from the largest diagonal
 * entry, not from the vanishing skew part, so the Jacobian stays accurate there). NaN for
 * non-finite input. The angle has no derivative at 0 (a cone point: |v| of the relative rotation)
 * and at pi (a kink of the angle as a function of R); its Jacobians are NaN exactly there and
 * finite, the derivative of the computed relative rotation, everywhere else.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.
 * Seed equation: -.
 *
 * @param[in]  R0     rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  R1     rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] angle  geodesic distance [rad], in [0, pi]; double
 *
 * @par Operations: 35 mul, 55 add, 5 neg, 1 div, 2 sqrt, 1 trans, 16 cmp, 9 branch, 1 call, 7 abs
 * (worst-case path, called functions included)
 */
void att_dcm_angle_f64(const double R0[9], const double R1[9], double *angle);

/**
 * @brief Angle of the rotation M = R0^T R1: 2 atan2(|v|, w) of its quaternion (dcm_to_quat,
 * Shepperd's branches: not acos of the trace, and near pi the axis comes from the largest diagonal
 * entry, not from the vanishing skew part, so the Jacobian stays accurate there). NaN for
 * non-finite input. The angle has no derivative at 0 (a cone point: |v| of the relative rotation)
 * and at pi (a kink of the angle as a function of R); its Jacobians are NaN exactly there and
 * finite, the derivative of the computed relative rotation, everywhere else.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.
 * Seed equation: -.
 *
 * @param[in]  R0     rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  R1     rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] angle  geodesic distance [rad], in [0, pi]; float
 *
 * @par Operations: 35 mul, 55 add, 5 neg, 1 div, 2 sqrt, 1 trans, 16 cmp, 9 branch, 1 call, 7 abs
 * (worst-case path, called functions included)
 */
void att_dcm_angle_f32(const float R0[9], const float R1[9], float *angle);

/**
 * @brief Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the
 * log taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and near-180
 * degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] extrapolates
 * (the error grows with |t|).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); double
 * @param[out] q   unit quaternion [w, x, y, z]; double[4]
 *
 * @par Operations: 77 mul, 44 add, 7 neg, 5 div, 2 sqrt, 3 trans, 10 cmp, 8 branch, 4 call, 7 abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_f64(const double q0[4], const double q1[4], double t, double q[4]);

/**
 * @brief Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the
 * log taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and near-180
 * degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] extrapolates
 * (the error grows with |t|).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); float
 * @param[out] q   unit quaternion [w, x, y, z]; float[4]
 *
 * @par Operations: 77 mul, 44 add, 7 neg, 5 div, 2 sqrt, 3 trans, 10 cmp, 8 branch, 4 call, 7 abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_f32(const float q0[4], const float q1[4], float t, float q[4]);

/**
 * @brief Minimal rotation taking the direction of a to that of b: axis a x b, angle atan2(|a x b|,
 * a.b), as [qw, u x w/(2 qw)] (u, w the unit vectors) with qw = sqrt((1 + c)/2) for c = u.w >= 0
 * and |u x w|/sqrt(2(1 - c)) otherwise (no cancellation); antiparallel (|u x w| below one ulp, c <
 * 0): the half-turn about u x e_i, e_i the axis of the smallest |u_i|. a and b are divided by sum
 * |x_i| / 4 first (any finite scale down to the smallest normal numbers).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: a != 0 (any finite scale), b != 0 (any finite scale).
 * Seed equation: -.
 *
 * @param[in]  a  non-zero vector; double[3]
 * @param[in]  b  non-zero vector; double[3]
 * @param[out] q  unit quaternion [w, x, y, z], w >= 0, R(q) a/|a| = b/|b|; double[4]
 *
 * @par Operations: 43 mul, 18 add, 1 neg, 7 div, 5 sqrt, 6 cmp, 4 branch, 12 abs
 * (worst-case path, called functions included)
 */
void att_quat_from_two_vectors_f64(const double a[3], const double b[3], double q[4]);

/**
 * @brief Minimal rotation taking the direction of a to that of b: axis a x b, angle atan2(|a x b|,
 * a.b), as [qw, u x w/(2 qw)] (u, w the unit vectors) with qw = sqrt((1 + c)/2) for c = u.w >= 0
 * and |u x w|/sqrt(2(1 - c)) otherwise (no cancellation); antiparallel (|u x w| below one ulp, c <
 * 0): the half-turn about u x e_i, e_i the axis of the smallest |u_i|. a and b are divided by sum
 * |x_i| / 4 first (any finite scale down to the smallest normal numbers).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: a != 0 (any finite scale), b != 0 (any finite scale).
 * Seed equation: -.
 *
 * @param[in]  a  non-zero vector; float[3]
 * @param[in]  b  non-zero vector; float[3]
 * @param[out] q  unit quaternion [w, x, y, z], w >= 0, R(q) a/|a| = b/|b|; float[4]
 *
 * @par Operations: 43 mul, 18 add, 1 neg, 7 div, 5 sqrt, 6 cmp, 4 branch, 12 abs
 * (worst-case path, called functions included)
 */
void att_quat_from_two_vectors_f32(const float a[3], const float b[3], float q[4]);

/**
 * @brief Nearest rotation to R in the Frobenius norm: the orthogonal polar factor Q of R = Q H (U
 * V^T of the SVD). Method: X0 = sqrt(3) R / ||R||_F, then 8 Newton steps X <- (X + cof(X) / det X)
 * / 2 (= (X + X^-T) / 2), the count derived so that every R with sigma_max / sigma_min <= 10
 * converges to 2^-60 (quadratic: an error e of a singular value becomes e^2 / (2 (1 + e))); a
 * drifted or rounded DCM converges in 4. Scale-invariant; the nearest rotation of R^T is Q^T. det
 * R <= 0 (a reflection or singular matrix has no nearby rotation) and non-finite R are rejected:
 * NaN in C and CasADi, ValueError in NumPy (attitude.dcm_orthonormalize checks det R in float64
 * first, computes in float64 and rounds once for float32 input). ||R||_F^2 must not overflow or
 * underflow.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite R with det R > 0.
 * Seed equation: -.
 *
 * @param[in]  R  matrix near a rotation, row-major, det R > 0; double[9], element (i, j) at [3*i +
 *                j]
 * @param[out] Q  nearest rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 340 mul, 173 add, 9 div, 1 sqrt, 1 cmp, 1 branch
 * (worst-case path, called functions included)
 */
void att_dcm_orthonormalize_f64(const double R[9], double Q[9]);

/**
 * @brief Nearest rotation to R in the Frobenius norm: the orthogonal polar factor Q of R = Q H (U
 * V^T of the SVD). Method: X0 = sqrt(3) R / ||R||_F, then 8 Newton steps X <- (X + cof(X) / det X)
 * / 2 (= (X + X^-T) / 2), the count derived so that every R with sigma_max / sigma_min <= 10
 * converges to 2^-60 (quadratic: an error e of a singular value becomes e^2 / (2 (1 + e))); a
 * drifted or rounded DCM converges in 4. Scale-invariant; the nearest rotation of R^T is Q^T. det
 * R <= 0 (a reflection or singular matrix has no nearby rotation) and non-finite R are rejected:
 * NaN in C and CasADi, ValueError in NumPy (attitude.dcm_orthonormalize checks det R in float64
 * first, computes in float64 and rounds once for float32 input). ||R||_F^2 must not overflow or
 * underflow.
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite R with det R > 0.
 * Seed equation: -.
 *
 * @param[in]  R  matrix near a rotation, row-major, det R > 0; float[9], element (i, j) at [3*i +
 *                j]
 * @param[out] Q  nearest rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 *
 * @par Operations: 340 mul, 173 add, 9 div, 1 sqrt, 1 cmp, 1 branch
 * (worst-case path, called functions included)
 */
void att_dcm_orthonormalize_f32(const float R[9], float Q[9]);

/**
 * @brief Jacobian of skew with respect to v: J[i, j] = d out_i / d v_j, rows = S (9) flattened
 * row-major, columns = v flattened row-major; d/dv in R^3. Derived from skew's steps (same
 * branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all v.
 * Seed equation: 41.
 *
 * @param[in]  v  vector; double[3]
 * @param[out] J  d(S) / dv, row-major (9 outputs x 3 inputs); double[27], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_skew_jacobian_f64(const double v[3], double J[27]);

/**
 * @brief Jacobian of skew with respect to v: J[i, j] = d out_i / d v_j, rows = S (9) flattened
 * row-major, columns = v flattened row-major; d/dv in R^3. Derived from skew's steps (same
 * branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all v.
 * Seed equation: 41.
 *
 * @param[in]  v  vector; float[3]
 * @param[out] J  d(S) / dv, row-major (9 outputs x 3 inputs); float[27], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_skew_jacobian_f32(const float v[3], float J[27]);

/**
 * @brief Jacobian of rodrigues_rotate with respect to k: J[i, j] = d out_i / d k_j, rows = v_rot
 * (3) flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from rodrigues_rotate's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[in]  v      vector; double[3]
 * @param[out] J      d(v_rot) / dk, row-major (3 outputs x 3 inputs); double[9], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 22 mul, 11 add, 2 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_jacobian_k_f64(const double k[3], double theta, const double v[3], double J[9]);

/**
 * @brief Jacobian of rodrigues_rotate with respect to k: J[i, j] = d out_i / d k_j, rows = v_rot
 * (3) flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from rodrigues_rotate's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[in]  v      vector; float[3]
 * @param[out] J      d(v_rot) / dk, row-major (3 outputs x 3 inputs); float[9], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 22 mul, 11 add, 2 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_jacobian_k_f32(const float k[3], float theta, const float v[3], float J[9]);

/**
 * @brief Jacobian of rodrigues_rotate with respect to theta: J[i, j] = d out_i / d theta_j, rows =
 * v_rot (3) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[in]  v      vector; double[3]
 * @param[out] J      d(v_rot) / dtheta, row-major (3 outputs x 1 inputs); double[3], element (i,
 *                    j) at [1*i + j]
 *
 * @par Operations: 23 mul, 11 add, 1 neg, 4 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_jacobian_theta_f64(const double k[3], double theta, const double v[3], double J[3]);

/**
 * @brief Jacobian of rodrigues_rotate with respect to theta: J[i, j] = d out_i / d theta_j, rows =
 * v_rot (3) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[in]  v      vector; float[3]
 * @param[out] J      d(v_rot) / dtheta, row-major (3 outputs x 1 inputs); float[3], element (i, j)
 *                    at [1*i + j]
 *
 * @par Operations: 23 mul, 11 add, 1 neg, 4 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_jacobian_theta_f32(const float k[3], float theta, const float v[3], float J[3]);

/**
 * @brief Jacobian of rodrigues_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot
 * (3) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from
 * rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[in]  v      vector; double[3]
 * @param[out] J      d(v_rot) / dv, row-major (3 outputs x 3 inputs); double[9], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 18 mul, 9 add, 3 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_jacobian_v_f64(const double k[3], double theta, const double v[3], double J[9]);

/**
 * @brief Jacobian of rodrigues_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot
 * (3) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from
 * rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 1, 10.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[in]  v      vector; float[3]
 * @param[out] J      d(v_rot) / dv, row-major (3 outputs x 3 inputs); float[9], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 18 mul, 9 add, 3 trans
 * (worst-case path, called functions included)
 */
void att_rodrigues_rotate_jacobian_v_f32(const float k[3], float theta, const float v[3], float J[9]);

/**
 * @brief Jacobian of axis_angle_to_dcm with respect to k: J[i, j] = d out_i / d k_j, rows = R (9)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_dcm's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 2.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[out] J      d(R) / dk, row-major (9 outputs x 3 inputs); double[27], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 9 mul, 1 neg, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_dcm_jacobian_k_f64(const double k[3], double theta, double J[27]);

/**
 * @brief Jacobian of axis_angle_to_dcm with respect to k: J[i, j] = d out_i / d k_j, rows = R (9)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_dcm's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 2.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[out] J      d(R) / dk, row-major (9 outputs x 3 inputs); float[27], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 9 mul, 1 neg, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_dcm_jacobian_k_f32(const float k[3], float theta, float J[27]);

/**
 * @brief Jacobian of axis_angle_to_dcm with respect to theta: J[i, j] = d out_i / d theta_j, rows
 * = R (9) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 2.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[out] J      d(R) / dtheta, row-major (9 outputs x 1 inputs); double[9], element (i, j) at
 *                    [1*i + j]
 *
 * @par Operations: 18 mul, 9 add, 3 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_dcm_jacobian_theta_f64(const double k[3], double theta, double J[9]);

/**
 * @brief Jacobian of axis_angle_to_dcm with respect to theta: J[i, j] = d out_i / d theta_j, rows
 * = R (9) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: |k| = 1.
 * Seed equation: 2.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[out] J      d(R) / dtheta, row-major (9 outputs x 1 inputs); float[9], element (i, j) at
 *                    [1*i + j]
 *
 * @par Operations: 18 mul, 9 add, 3 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_dcm_jacobian_theta_f32(const float k[3], float theta, float J[9]);

/**
 * @brief Jacobian of axis_angle_to_quat with respect to k: J[i, j] = d out_i / d k_j, rows = q (4)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_quat's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |k| = 1.
 * Seed equation: 29, 30.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[out] J      d(q) / dk, row-major (4 outputs x 3 inputs); double[12], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 1 mul, 1 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_quat_jacobian_k_f64(const double k[3], double theta, double J[12]);

/**
 * @brief Jacobian of axis_angle_to_quat with respect to k: J[i, j] = d out_i / d k_j, rows = q (4)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_quat's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |k| = 1.
 * Seed equation: 29, 30.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[out] J      d(q) / dk, row-major (4 outputs x 3 inputs); float[12], element (i, j) at
 *                    [3*i + j]
 *
 * @par Operations: 1 mul, 1 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_quat_jacobian_k_f32(const float k[3], float theta, float J[12]);

/**
 * @brief Jacobian of axis_angle_to_quat with respect to theta: J[i, j] = d out_i / d theta_j, rows
 * = q (4) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_quat's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |k| = 1.
 * Seed equation: 29, 30.
 *
 * @param[in]  k      unit rotation axis; double[3]
 * @param[in]  theta  rotation angle [rad]; double
 * @param[out] J      d(q) / dtheta, row-major (4 outputs x 1 inputs); double[4], element (i, j) at
 *                    [1*i + j]
 *
 * @par Operations: 6 mul, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_quat_jacobian_theta_f64(const double k[3], double theta, double J[4]);

/**
 * @brief Jacobian of axis_angle_to_quat with respect to theta: J[i, j] = d out_i / d theta_j, rows
 * = q (4) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_quat's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |k| = 1.
 * Seed equation: 29, 30.
 *
 * @param[in]  k      unit rotation axis; float[3]
 * @param[in]  theta  rotation angle [rad]; float
 * @param[out] J      d(q) / dtheta, row-major (4 outputs x 1 inputs); float[4], element (i, j) at
 *                    [1*i + j]
 *
 * @par Operations: 6 mul, 2 trans
 * (worst-case path, called functions included)
 */
void att_axis_angle_to_quat_jacobian_theta_f32(const float k[3], float theta, float J[4]);

/**
 * @brief Jacobian of quat_to_dcm with respect to q: J[i, j] = d out_i / d q_j, rows = R (9)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_to_dcm_tangent_jacobian. Derived from quat_to_dcm's steps (same branches; Taylor arms with
 * their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(R) / dq, row-major (9 outputs x 4 inputs); double[36], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: 7 mul, 3 add, 6 neg
 * (worst-case path, called functions included)
 */
void att_quat_to_dcm_jacobian_f64(const double q[4], double J[36]);

/**
 * @brief Jacobian of quat_to_dcm with respect to q: J[i, j] = d out_i / d q_j, rows = R (9)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_to_dcm_tangent_jacobian. Derived from quat_to_dcm's steps (same branches; Taylor arms with
 * their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(R) / dq, row-major (9 outputs x 4 inputs); float[36], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: 7 mul, 3 add, 6 neg
 * (worst-case path, called functions included)
 */
void att_quat_to_dcm_jacobian_f32(const float q[4], float J[36]);

/**
 * @brief Jacobian of quat_multiply with respect to p: J[i, j] = d out_i / d p_j, rows = r (4)
 * flattened row-major, columns = p flattened row-major; d/dp in R^4. Derived from quat_multiply's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all p, q.
 * Seed equation: 32.
 *
 * @param[in]  p  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(r) / dp, row-major (4 outputs x 4 inputs); double[16], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_multiply_jacobian_p_f64(const double p[4], const double q[4], double J[16]);

/**
 * @brief Jacobian of quat_multiply with respect to p: J[i, j] = d out_i / d p_j, rows = r (4)
 * flattened row-major, columns = p flattened row-major; d/dp in R^4. Derived from quat_multiply's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all p, q.
 * Seed equation: 32.
 *
 * @param[in]  p  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(r) / dp, row-major (4 outputs x 4 inputs); float[16], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_multiply_jacobian_p_f32(const float p[4], const float q[4], float J[16]);

/**
 * @brief Jacobian of quat_multiply with respect to q: J[i, j] = d out_i / d q_j, rows = r (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_multiply's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all p, q.
 * Seed equation: 32.
 *
 * @param[in]  p  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(r) / dq, row-major (4 outputs x 4 inputs); double[16], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_multiply_jacobian_q_f64(const double p[4], const double q[4], double J[16]);

/**
 * @brief Jacobian of quat_multiply with respect to q: J[i, j] = d out_i / d q_j, rows = r (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_multiply's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all p, q.
 * Seed equation: 32.
 *
 * @param[in]  p  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(r) / dq, row-major (4 outputs x 4 inputs); float[16], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_multiply_jacobian_q_f32(const float p[4], const float q[4], float J[16]);

/**
 * @brief Jacobian of quat_conjugate with respect to q: J[i, j] = d out_i / d q_j, rows = qc (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_conjugate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all q.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(qc) / dq, row-major (4 outputs x 4 inputs); double[16], element (i, j) at [4*i
 *                + j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_quat_conjugate_jacobian_f64(const double q[4], double J[16]);

/**
 * @brief Jacobian of quat_conjugate with respect to q: J[i, j] = d out_i / d q_j, rows = qc (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_conjugate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all q.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(qc) / dq, row-major (4 outputs x 4 inputs); float[16], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_quat_conjugate_jacobian_f32(const float q[4], float J[16]);

/**
 * @brief Jacobian of quat_normalize with respect to q: J[i, j] = d out_i / d q_j, rows = qn (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_normalize's steps (same branches; Taylor
 * arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: q != 0 (any finite scale).
 * Seed equation: 30.
 *
 * @param[in]  q  non-zero quaternion; double[4]
 * @param[out] J  d(qn) / dq, row-major (4 outputs x 4 inputs); double[16], element (i, j) at [4*i
 *                + j]
 *
 * @par Operations: 57 mul, 16 add, 4 neg, 4 div, 1 sqrt, 10 cmp, 6 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_normalize_jacobian_f64(const double q[4], double J[16]);

/**
 * @brief Jacobian of quat_normalize with respect to q: J[i, j] = d out_i / d q_j, rows = qn (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_normalize's steps (same branches; Taylor
 * arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: q != 0 (any finite scale).
 * Seed equation: 30.
 *
 * @param[in]  q  non-zero quaternion; float[4]
 * @param[out] J  d(qn) / dq, row-major (4 outputs x 4 inputs); float[16], element (i, j) at [4*i +
 *                j]
 *
 * @par Operations: 57 mul, 16 add, 4 neg, 4 div, 1 sqrt, 10 cmp, 6 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_normalize_jacobian_f32(const float q[4], float J[16]);

/**
 * @brief Jacobian of quat_rotate with respect to q: J[i, j] = d out_i / d q_j, rows = v_rot (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_rotate_tangent_jacobian_q. Derived from quat_rotate's steps (same branches; Taylor arms
 * with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v  vector; double[3]
 * @param[out] J  d(v_rot) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 33 mul, 18 add, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_rotate_jacobian_q_f64(const double q[4], const double v[3], double J[12]);

/**
 * @brief Jacobian of quat_rotate with respect to q: J[i, j] = d out_i / d q_j, rows = v_rot (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_rotate_tangent_jacobian_q. Derived from quat_rotate's steps (same branches; Taylor arms
 * with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v  vector; float[3]
 * @param[out] J  d(v_rot) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 33 mul, 18 add, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_rotate_jacobian_q_f32(const float q[4], const float v[3], float J[12]);

/**
 * @brief Jacobian of quat_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3)
 * flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from quat_rotate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v  vector; double[3]
 * @param[out] J  d(v_rot) / dv, row-major (3 outputs x 3 inputs); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 27 mul, 12 add, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_rotate_jacobian_v_f64(const double q[4], const double v[3], double J[9]);

/**
 * @brief Jacobian of quat_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3)
 * flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from quat_rotate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v  vector; float[3]
 * @param[out] J  d(v_rot) / dv, row-major (3 outputs x 3 inputs); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 27 mul, 12 add, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_rotate_jacobian_v_f32(const float q[4], const float v[3], float J[9]);

/**
 * @brief Jacobian of dcm_to_quat with respect to R: J[i, j] = d out_i / d R_j, rows = q (4)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_quat's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 31 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(q) / dR, row-major (4 outputs x 9 inputs); double[36], element (i, j) at [9*i +
 *                j]
 *
 * @par Operations: 8 mul, 19 add, 41 neg, 3 div, 1 sqrt, 15 cmp, 8 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_quat_jacobian_f64(const double R[9], double J[36]);

/**
 * @brief Jacobian of dcm_to_quat with respect to R: J[i, j] = d out_i / d R_j, rows = q (4)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_quat's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 31 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(q) / dR, row-major (4 outputs x 9 inputs); float[36], element (i, j) at [9*i +
 *                j]
 *
 * @par Operations: 8 mul, 19 add, 41 neg, 3 div, 1 sqrt, 15 cmp, 8 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_quat_jacobian_f32(const float R[9], float J[36]);

/**
 * @brief Jacobian of rotvec_to_quat with respect to phi: J[i, j] = d out_i / d phi_j, rows = q (4)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_quat's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 29, 23.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] J    d(q) / dphi, row-major (4 outputs x 3 inputs); double[12], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 59 mul, 21 add, 3 neg, 5 div, 1 sqrt, 2 trans, 6 cmp, 6 branch, 6 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_quat_jacobian_f64(const double phi[3], double J[12]);

/**
 * @brief Jacobian of rotvec_to_quat with respect to phi: J[i, j] = d out_i / d phi_j, rows = q (4)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_quat's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 29, 23.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] J    d(q) / dphi, row-major (4 outputs x 3 inputs); float[12], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 59 mul, 21 add, 3 neg, 5 div, 1 sqrt, 2 trans, 6 cmp, 6 branch, 6 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_quat_jacobian_f32(const float phi[3], float J[12]);

/**
 * @brief Jacobian of rotvec_to_dcm with respect to phi: J[i, j] = d out_i / d phi_j, rows = R (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 22, 24, 37.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] J    d(R) / dphi, row-major (9 outputs x 3 inputs); double[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 193 mul, 115 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 3 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_jacobian_f64(const double phi[3], double J[27]);

/**
 * @brief Jacobian of rotvec_to_dcm with respect to phi: J[i, j] = d out_i / d phi_j, rows = R (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi.
 * Seed equation: 22, 24, 37.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] J    d(R) / dphi, row-major (9 outputs x 3 inputs); float[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 193 mul, 115 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 3 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_jacobian_f32(const float phi[3], float J[27]);

/**
 * @brief Jacobian of rotvec_to_dcm_small with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * R (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_dcm_small's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: small |phi|.
 * Seed equation: 25 (approximation).
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] J    d(R) / dphi, row-major (9 outputs x 3 inputs); double[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_small_jacobian_f64(const double phi[3], double J[27]);

/**
 * @brief Jacobian of rotvec_to_dcm_small with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * R (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_dcm_small's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: small |phi|.
 * Seed equation: 25 (approximation).
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] J    d(R) / dphi, row-major (9 outputs x 3 inputs); float[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_rotvec_to_dcm_small_jacobian_f32(const float phi[3], float J[27]);

/**
 * @brief Jacobian of quat_to_rotvec with respect to q: J[i, j] = d out_i / d q_j, rows = phi (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_rotvec's steps (same branches; Taylor
 * arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 29, 30 (inverted).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(phi) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at [4*i
 *                + j]
 *
 * @par Operations: 77 mul, 22 add, 4 neg, 8 div, 1 sqrt, 2 trans, 14 cmp, 10 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rotvec_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_rotvec with respect to q: J[i, j] = d out_i / d q_j, rows = phi (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_rotvec's steps (same branches; Taylor
 * arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 29, 30 (inverted).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(phi) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at [4*i
 *                + j]
 *
 * @par Operations: 77 mul, 22 add, 4 neg, 8 div, 1 sqrt, 2 trans, 14 cmp, 10 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rotvec_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_rotvec with respect to R: J[i, j] = d out_i / d R_j, rows = phi (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_rotvec's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 24 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(phi) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at [9*i
 *                + j]
 *
 * @par Operations: 197 mul, 140 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 3 call,
 * 12 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rotvec_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_rotvec with respect to R: J[i, j] = d out_i / d R_j, rows = phi (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_rotvec's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 24 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(phi) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at [9*i
 *                + j]
 *
 * @par Operations: 197 mul, 140 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 3 call,
 * 12 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rotvec_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_xyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xyz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_xyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xyz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_xyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xyz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 3 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_xyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xyz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 3 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyz_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_xyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyz_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_xyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyz_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_xyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xyz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyz_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_xyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xyz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyz_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_xzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xzy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_xzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xzy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_xzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xzy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_xzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xzy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzy_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_xzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzy_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_xzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzy_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_xzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xzy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 52 mul, 59 add, 3 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzy_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_xzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xzy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 52 mul, 59 add, 3 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzy_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_yxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yxz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_yxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yxz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_yxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yxz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_yxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yxz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxz_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_yxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxz_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_yxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxz_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_yxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yxz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxz_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_yxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yxz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxz_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_yzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yzx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 22 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_yzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yzx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 22 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_yzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yzx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 3 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_yzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yzx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 3 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzx_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_yzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzx_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_yzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzx_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_yzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yzx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzx_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_yzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yzx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzx_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_zxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zxy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_zxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zxy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_zxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zxy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 36.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 3 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_zxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zxy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 36.
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 3 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxy_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_zxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxy_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_zxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxy_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_zxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zxy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxy_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_zxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zxy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxy_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_zyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zyx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_zyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zyx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_zyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zyx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_zyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zyx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyx_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_zyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (generalised).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyx_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_zyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (generalised).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyx_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_zyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zyx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyx_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_zyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zyx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyx_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_xyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xyx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_xyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xyx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_xyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xyx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 19 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_xyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xyx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 19 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xyx_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_xyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 89 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyx_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_xyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 89 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyx_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_xyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xyx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyx_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_xyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xyx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xyx_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_xzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xzx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_xzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_xzx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_xzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xzx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 19 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_xzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xzx_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 19 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_xzx_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_xzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 89 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzx_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_xzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 89 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzx_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_xzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xzx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 53 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzx_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_xzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xzx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 53 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_xzx_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_yxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yxy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_yxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yxy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_yxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yxy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_yxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yxy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yxy_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_yxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxy_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_yxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxy_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_yxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yxy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxy_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_yxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yxy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yxy_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_yzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yzy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_yzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_yzy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_yzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yzy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 19 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_yzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yzy_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 19 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_yzy_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_yzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzy_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_yzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzy_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_yzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yzy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 5 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzy_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_yzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yzy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 5 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_yzy_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_zxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zxz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_zxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zxz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_zxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zxz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_zxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zxz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zxz_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_zxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxz_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_zxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxz_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_zxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zxz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxz_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_zxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zxz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zxz_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of euler_zyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zyz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_dcm_jacobian_f64(const double angles[3], double J[27]);

/**
 * @brief Jacobian of euler_zyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows
 * = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived
 * from euler_zyz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(R) / dangles, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 9 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_dcm_jacobian_f32(const float angles[3], float J[27]);

/**
 * @brief Jacobian of euler_zyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zyz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); double[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_quat_jacobian_f64(const double angles[3], double J[12]);

/**
 * @brief Jacobian of euler_zyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zyz_to_quat's steps (same branches; Taylor arms with their own derived
 * series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: - (IV).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[out] J       d(q) / dangles, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 4 neg, 6 trans
 * (worst-case path, called functions included)
 */
void att_euler_zyz_to_quat_jacobian_f32(const float angles[3], float J[12]);

/**
 * @brief Jacobian of quat_to_euler_zyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyz_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_euler_zyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles
 * (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 85 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyz_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_euler_zyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zyz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 53 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyz_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_euler_zyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles
 * (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zyz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: - (IV).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(angles) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                [9*i + j]
 *
 * @par Operations: 53 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_euler_zyz_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of rpy_to_dcm with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = R (9)
 * flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from rpy_to_dcm's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[out] J    d(R) / drpy, row-major (9 outputs x 3 inputs); double[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_dcm_jacobian_f64(const double rpy[3], double J[27]);

/**
 * @brief Jacobian of rpy_to_dcm with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = R (9)
 * flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from rpy_to_dcm's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[out] J    d(R) / drpy, row-major (9 outputs x 3 inputs); float[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_dcm_jacobian_f32(const float rpy[3], float J[27]);

/**
 * @brief Jacobian of rpy_to_quat with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = q (4)
 * flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from
 * rpy_to_quat's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[out] J    d(q) / drpy, row-major (4 outputs x 3 inputs); double[12], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_quat_jacobian_f64(const double rpy[3], double J[12]);

/**
 * @brief Jacobian of rpy_to_quat with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = q (4)
 * flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from
 * rpy_to_quat's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 34 (inverse).
 *
 * @param[in]  rpy  [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[out] J    d(q) / drpy, row-major (4 outputs x 3 inputs); float[12], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 18 mul, 8 add, 5 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_rpy_to_quat_jacobian_f32(const float rpy[3], float J[12]);

/**
 * @brief Jacobian of quat_to_rpy with respect to q: J[i, j] = d out_i / d q_j, rows = rpy (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_rpy's steps (same branches; Taylor
 * arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (corrected: atan2).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(rpy) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at [4*i
 *                + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rpy_jacobian_f64(const double q[4], double J[12]);

/**
 * @brief Jacobian of quat_to_rpy with respect to q: J[i, j] = d out_i / d q_j, rows = rpy (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_rpy's steps (same branches; Taylor
 * arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (corrected: atan2).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(rpy) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at [4*i
 *                + j]
 *
 * @par Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rpy_jacobian_f32(const float q[4], float J[12]);

/**
 * @brief Jacobian of dcm_to_rpy with respect to R: J[i, j] = d out_i / d R_j, rows = rpy (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_rpy's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 34.
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(rpy) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at [9*i
 *                + j]
 *
 * @par Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 1 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rpy_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_rpy with respect to R: J[i, j] = d out_i / d R_j, rows = rpy (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_rpy's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 34.
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(rpy) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at [9*i
 *                + j]
 *
 * @par Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 1 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_rpy_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of att_to_dcm with respect to att: J[i, j] = d out_i / d att_j, rows = R (9)
 * flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from att_to_dcm's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  att  [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                  double[3]
 * @param[out] J    d(R) / datt, row-major (9 outputs x 3 inputs); double[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_att_to_dcm_jacobian_f64(const double att[3], double J[27]);

/**
 * @brief Jacobian of att_to_dcm with respect to att: J[i, j] = d out_i / d att_j, rows = R (9)
 * flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from att_to_dcm's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all angles.
 * Seed equation: 35.
 *
 * @param[in]  att  [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                  float[3]
 * @param[out] J    d(R) / datt, row-major (9 outputs x 3 inputs); float[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 20 mul, 4 add, 10 neg, 6 trans, 1 call
 * (worst-case path, called functions included)
 */
void att_att_to_dcm_jacobian_f32(const float att[3], float J[27]);

/**
 * @brief Jacobian of dcm_to_att with respect to R: J[i, j] = d out_i / d R_j, rows = att (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_att's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J  d(att) / dR, row-major (3 outputs x 9 inputs); double[27], element (i, j) at [9*i
 *                + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 1 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_att_jacobian_f64(const double R[9], double J[27]);

/**
 * @brief Jacobian of dcm_to_att with respect to R: J[i, j] = d out_i / d R_j, rows = att (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_att's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: R orthonormal, det R = 1.
 * Seed equation: 35 (inverted).
 *
 * @param[in]  R  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J  d(att) / dR, row-major (3 outputs x 9 inputs); float[27], element (i, j) at [9*i
 *                + j]
 *
 * @par Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 1 call, 4 abs
 * (worst-case path, called functions included)
 */
void att_dcm_to_att_jacobian_f32(const float R[9], float J[27]);

/**
 * @brief Jacobian of quat_derivative with respect to q: J[i, j] = d out_i / d q_j, rows = qdot (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from
 * quat_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: all q, omega.
 * Seed equation: - (32 applied).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(qdot) / dq, row-major (4 outputs x 4 inputs); double[16], element (i, j) at
 *                    [4*i + j]
 *
 * @par Operations: 3 mul, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_derivative_jacobian_q_f64(const double q[4], const double omega[3], double J[16]);

/**
 * @brief Jacobian of quat_derivative with respect to q: J[i, j] = d out_i / d q_j, rows = qdot (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from
 * quat_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: all q, omega.
 * Seed equation: - (32 applied).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(qdot) / dq, row-major (4 outputs x 4 inputs); float[16], element (i, j) at
 *                    [4*i + j]
 *
 * @par Operations: 3 mul, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_derivative_jacobian_q_f32(const float q[4], const float omega[3], float J[16]);

/**
 * @brief Jacobian of quat_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * qdot (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * quat_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: all q, omega.
 * Seed equation: - (32 applied).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(qdot) / domega, row-major (4 outputs x 3 inputs); double[12], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_derivative_jacobian_omega_f64(const double q[4], const double omega[3], double J[12]);

/**
 * @brief Jacobian of quat_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * qdot (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * quat_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: all q, omega.
 * Seed equation: - (32 applied).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(qdot) / domega, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                    at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg
 * (worst-case path, called functions included)
 */
void att_quat_derivative_jacobian_omega_f32(const float q[4], const float omega[3], float J[12]);

/**
 * @brief Jacobian of dcm_derivative with respect to R: J[i, j] = d out_i / d R_j, rows = Rdot (9)
 * flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from dcm_derivative's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all R, omega.
 * Seed equation: - (21 applied).
 *
 * @param[in]  R      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(Rdot) / dR, row-major (9 outputs x 9 inputs); double[81], element (i, j) at
 *                    [9*i + j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_dcm_derivative_jacobian_R_f64(const double R[9], const double omega[3], double J[81]);

/**
 * @brief Jacobian of dcm_derivative with respect to R: J[i, j] = d out_i / d R_j, rows = Rdot (9)
 * flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from dcm_derivative's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all R, omega.
 * Seed equation: - (21 applied).
 *
 * @param[in]  R      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(Rdot) / dR, row-major (9 outputs x 9 inputs); float[81], element (i, j) at
 *                    [9*i + j]
 *
 * @par Operations: 3 neg
 * (worst-case path, called functions included)
 */
void att_dcm_derivative_jacobian_R_f32(const float R[9], const float omega[3], float J[81]);

/**
 * @brief Jacobian of dcm_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * Rdot (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * dcm_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all R, omega.
 * Seed equation: - (21 applied).
 *
 * @param[in]  R      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(Rdot) / domega, row-major (9 outputs x 3 inputs); double[27], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 9 neg
 * (worst-case path, called functions included)
 */
void att_dcm_derivative_jacobian_omega_f64(const double R[9], const double omega[3], double J[27]);

/**
 * @brief Jacobian of dcm_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * Rdot (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * dcm_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all R, omega.
 * Seed equation: - (21 applied).
 *
 * @param[in]  R      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(Rdot) / domega, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                    at [3*i + j]
 *
 * @par Operations: 9 neg
 * (worst-case path, called functions included)
 */
void att_dcm_derivative_jacobian_omega_f32(const float R[9], const float omega[3], float J[27]);

/**
 * @brief Jacobian of quat_integrate with respect to q: J[i, j] = d out_i / d q_j, rows = q_next
 * (4) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (homogeneous of degree 0 in q). Derived from
 * quat_integrate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt     time step [s]; double
 * @param[out] J      d(q_next) / dq, row-major (4 outputs x 4 inputs); double[16], element (i, j)
 *                    at [4*i + j]
 *
 * @par Operations: 159 mul, 86 add, 7 neg, 6 div, 2 sqrt, 2 trans, 13 cmp, 9 branch, 4 call, 11
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_jacobian_q_f64(const double q[4], const double omega[3], double dt, double J[16]);

/**
 * @brief Jacobian of quat_integrate with respect to q: J[i, j] = d out_i / d q_j, rows = q_next
 * (4) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (homogeneous of degree 0 in q). Derived from
 * quat_integrate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt     time step [s]; float
 * @param[out] J      d(q_next) / dq, row-major (4 outputs x 4 inputs); float[16], element (i, j)
 *                    at [4*i + j]
 *
 * @par Operations: 159 mul, 86 add, 7 neg, 6 div, 2 sqrt, 2 trans, 13 cmp, 9 branch, 4 call, 11
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_jacobian_q_f32(const float q[4], const float omega[3], float dt, float J[16]);

/**
 * @brief Jacobian of quat_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * q_next (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from quat_integrate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt     time step [s]; double
 * @param[out] J      d(q_next) / domega, row-major (4 outputs x 3 inputs); double[12], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 262 mul, 131 add, 10 neg, 11 div, 3 sqrt, 4 trans, 19 cmp, 15 branch, 5 call,
 * 17 abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_jacobian_omega_f64(const double q[4], const double omega[3], double dt, double J[12]);

/**
 * @brief Jacobian of quat_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * q_next (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from quat_integrate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt     time step [s]; float
 * @param[out] J      d(q_next) / domega, row-major (4 outputs x 3 inputs); float[12], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 262 mul, 131 add, 10 neg, 11 div, 3 sqrt, 4 trans, 19 cmp, 15 branch, 5 call,
 * 17 abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_jacobian_omega_f32(const float q[4], const float omega[3], float dt, float J[12]);

/**
 * @brief Jacobian of quat_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = q_next
 * (4) flattened row-major, columns = dt flattened row-major; d/ddt. Derived from quat_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; double[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt     time step [s]; double
 * @param[out] J      d(q_next) / ddt, row-major (4 outputs x 1 inputs); double[4], element (i, j)
 *                    at [1*i + j]
 *
 * @par Operations: 198 mul, 91 add, 10 neg, 11 div, 3 sqrt, 4 trans, 19 cmp, 15 branch, 5 call, 17
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_jacobian_dt_f64(const double q[4], const double omega[3], double dt, double J[4]);

/**
 * @brief Jacobian of quat_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = q_next
 * (4) flattened row-major, columns = dt flattened row-major; d/ddt. Derived from quat_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame)
 * [rad/s].
 * Domain: |q| = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  q      unit quaternion [w, x, y, z]; float[4]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt     time step [s]; float
 * @param[out] J      d(q_next) / ddt, row-major (4 outputs x 1 inputs); float[4], element (i, j)
 *                    at [1*i + j]
 *
 * @par Operations: 198 mul, 91 add, 10 neg, 11 div, 3 sqrt, 4 trans, 19 cmp, 15 branch, 5 call, 17
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_integrate_jacobian_dt_f32(const float q[4], const float omega[3], float dt, float J[4]);

/**
 * @brief Jacobian of dcm_integrate with respect to R: J[i, j] = d out_i / d R_j, rows = R_next (9)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt     time step [s]; double
 * @param[out] J      d(R_next) / dR, row-major (9 outputs x 9 inputs); double[81], element (i, j)
 *                    at [9*i + j]
 *
 * @par Operations: 34 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_jacobian_R_f64(const double R[9], const double omega[3], double dt, double J[81]);

/**
 * @brief Jacobian of dcm_integrate with respect to R: J[i, j] = d out_i / d R_j, rows = R_next (9)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt     time step [s]; float
 * @param[out] J      d(R_next) / dR, row-major (9 outputs x 9 inputs); float[81], element (i, j)
 *                    at [9*i + j]
 *
 * @par Operations: 34 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_jacobian_R_f32(const float R[9], const float omega[3], float dt, float J[81]);

/**
 * @brief Jacobian of dcm_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * R_next (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from dcm_integrate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt     time step [s]; double
 * @param[out] J      d(R_next) / domega, row-major (9 outputs x 3 inputs); double[27], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 304 mul, 169 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_jacobian_omega_f64(const double R[9], const double omega[3], double dt, double J[27]);

/**
 * @brief Jacobian of dcm_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * R_next (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from dcm_integrate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt     time step [s]; float
 * @param[out] J      d(R_next) / domega, row-major (9 outputs x 3 inputs); float[27], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 304 mul, 169 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_jacobian_omega_f32(const float R[9], const float omega[3], float dt, float J[27]);

/**
 * @brief Jacobian of dcm_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = R_next
 * (9) flattened row-major, columns = dt flattened row-major; d/ddt. Derived from dcm_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R      rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[in]  dt     time step [s]; double
 * @param[out] J      d(R_next) / ddt, row-major (9 outputs x 1 inputs); double[9], element (i, j)
 *                    at [1*i + j]
 *
 * @par Operations: 250 mul, 151 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_jacobian_dt_f64(const double R[9], const double omega[3], double dt, double J[9]);

/**
 * @brief Jacobian of dcm_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = R_next
 * (9) flattened row-major, columns = dt flattened row-major; d/ddt. Derived from dcm_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: R orthonormal, det R = 1, all finite omega, dt.
 * Seed equation: 25 (extension: exact, not first order).
 *
 * @param[in]  R      rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[in]  dt     time step [s]; float
 * @param[out] J      d(R_next) / ddt, row-major (9 outputs x 1 inputs); float[9], element (i, j)
 *                    at [1*i + j]
 *
 * @par Operations: 250 mul, 151 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_integrate_jacobian_dt_f32(const float R[9], const float omega[3], float dt, float J[9]);

/**
 * @brief Jacobian of euler_xyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_xyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_xzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_xzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_yxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_yxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_yzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_yzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_zxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_zxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_zyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_zyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_xyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_xyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xyx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xyx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xyx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_xzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_xzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_xzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_xzx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzx_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_xzx_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_xzx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_yxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_yxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yxy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yxy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yxy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_yzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_yzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_yzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_yzy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzy_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_yzy_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_yzy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_zxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_zxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zxz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zxz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zxz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of euler_zyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of euler_zyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; double[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9]);

/**
 * @brief Jacobian of euler_zyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d
 * rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in
 * R^3. Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rates.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  rates   Euler angle rates in sequence order [rad/s]; float[3]
 * @param[out] J       d(omega) / drates, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs
 * (worst-case path, called functions included)
 */
void att_euler_zyz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyz_rates with respect to angles: J[i, j] = d out_i / d
 * angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles
 * in R^3. Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / dangles, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; double[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; double[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_euler_zyz_rates with respect to omega: J[i, j] = d out_i / d
 * omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in
 * R^3. Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: - (IV extension).
 *
 * @param[in]  angles  Euler angles in sequence order [rad]; float[3]
 * @param[in]  omega   body angular velocity [rad/s], body frame; float[3]
 * @param[out] J       d(rates) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_euler_zyz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of rpy_rates_to_omega with respect to rpy: J[i, j] = d out_i / d rpy_j, rows =
 * omega (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from
 * rpy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rpy_rates.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[in]  rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; double[3]
 * @param[out] J          d(omega) / drpy, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                        j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_rpy_rates_to_omega_jacobian_rpy_f64(const double rpy[3], const double rpy_rates[3], double J[9]);

/**
 * @brief Jacobian of rpy_rates_to_omega with respect to rpy: J[i, j] = d out_i / d rpy_j, rows =
 * omega (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from
 * rpy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rpy_rates.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[in]  rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; float[3]
 * @param[out] J          d(omega) / drpy, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                        j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_rpy_rates_to_omega_jacobian_rpy_f32(const float rpy[3], const float rpy_rates[3], float J[9]);

/**
 * @brief Jacobian of rpy_rates_to_omega with respect to rpy_rates: J[i, j] = d out_i / d
 * rpy_rates_j, rows = omega (3) flattened row-major, columns = rpy_rates flattened row-major;
 * d/drpy_rates in R^3. Derived from rpy_rates_to_omega's steps (same branches; Taylor arms with
 * their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rpy_rates.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[in]  rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; double[3]
 * @param[out] J          d(omega) / drpy_rates, row-major (3 outputs x 3 inputs); double[9],
 *                        element (i, j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_rpy_rates_to_omega_jacobian_rpy_rates_f64(const double rpy[3], const double rpy_rates[3], double J[9]);

/**
 * @brief Jacobian of rpy_rates_to_omega with respect to rpy_rates: J[i, j] = d out_i / d
 * rpy_rates_j, rows = omega (3) flattened row-major, columns = rpy_rates flattened row-major;
 * d/drpy_rates in R^3. Derived from rpy_rates_to_omega's steps (same branches; Taylor arms with
 * their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all rpy_rates.
 * Seed equation: -.
 *
 * @param[in]  rpy        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[in]  rpy_rates  [roll rate, pitch rate, yaw rate] [rad/s]; float[3]
 * @param[out] J          d(omega) / drpy_rates, row-major (3 outputs x 3 inputs); float[9],
 *                        element (i, j) at [3*i + j]
 *
 * @par Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_rpy_rates_to_omega_jacobian_rpy_rates_f32(const float rpy[3], const float rpy_rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_rpy_rates with respect to rpy: J[i, j] = d out_i / d rpy_j, rows =
 * rpy_rates (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived
 * from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived series). NaN
 * at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: -.
 *
 * @param[in]  rpy    [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(rpy_rates) / drpy, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_rpy_rates_jacobian_rpy_f64(const double rpy[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_rpy_rates with respect to rpy: J[i, j] = d out_i / d rpy_j, rows =
 * rpy_rates (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived
 * from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived series). NaN
 * at gimbal lock (the derivative does not exist there).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: -.
 *
 * @param[in]  rpy    [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(rpy_rates) / drpy, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_rpy_rates_jacobian_rpy_f32(const float rpy[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_rpy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows
 * = rpy_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived
 * series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: -.
 *
 * @param[in]  rpy    [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); double[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(rpy_rates) / domega, row-major (3 outputs x 3 inputs); double[9], element
 *                    (i, j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_rpy_rates_jacobian_omega_f64(const double rpy[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_rpy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows
 * = rpy_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived
 * series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: -.
 *
 * @param[in]  rpy    [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll); float[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(rpy_rates) / domega, row-major (3 outputs x 3 inputs); float[9], element
 *                    (i, j) at [3*i + j]
 *
 * @par Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_rpy_rates_jacobian_omega_f32(const float rpy[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of att_rates_to_omega with respect to att: J[i, j] = d out_i / d att_j, rows =
 * omega (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from
 * att_rates_to_omega's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all att_rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); double[3]
 * @param[in]  att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; double[3]
 * @param[out] J          d(omega) / datt, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                        j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_att_rates_to_omega_jacobian_att_f64(const double att[3], const double att_rates[3], double J[9]);

/**
 * @brief Jacobian of att_rates_to_omega with respect to att: J[i, j] = d out_i / d att_j, rows =
 * omega (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from
 * att_rates_to_omega's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all att_rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); float[3]
 * @param[in]  att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; float[3]
 * @param[out] J          d(omega) / datt, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                        j) at [3*i + j]
 *
 * @par Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_att_rates_to_omega_jacobian_att_f32(const float att[3], const float att_rates[3], float J[9]);

/**
 * @brief Jacobian of att_rates_to_omega with respect to att_rates: J[i, j] = d out_i / d
 * att_rates_j, rows = omega (3) flattened row-major, columns = att_rates flattened row-major;
 * d/datt_rates in R^3. Derived from att_rates_to_omega's steps (same branches; Taylor arms with
 * their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all att_rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); double[3]
 * @param[in]  att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; double[3]
 * @param[out] J          d(omega) / datt_rates, row-major (3 outputs x 3 inputs); double[9],
 *                        element (i, j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_att_rates_to_omega_jacobian_att_rates_f64(const double att[3], const double att_rates[3], double J[9]);

/**
 * @brief Jacobian of att_rates_to_omega with respect to att_rates: J[i, j] = d out_i / d
 * att_rates_j, rows = omega (3) flattened row-major, columns = att_rates flattened row-major;
 * d/datt_rates in R^3. Derived from att_rates_to_omega's steps (same branches; Taylor arms with
 * their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all att_rates.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta)
 *                        Ry(gamma); float[3]
 * @param[in]  att_rates  [pitch rate, roll rate, yaw rate] [rad/s]; float[3]
 * @param[out] J          d(omega) / datt_rates, row-major (3 outputs x 3 inputs); float[9],
 *                        element (i, j) at [3*i + j]
 *
 * @par Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs
 * (worst-case path, called functions included)
 */
void att_att_rates_to_omega_jacobian_att_rates_f32(const float att[3], const float att_rates[3], float J[9]);

/**
 * @brief Jacobian of omega_to_att_rates with respect to att: J[i, j] = d out_i / d att_j, rows =
 * att_rates (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived
 * from omega_to_att_rates's steps (same branches; Taylor arms with their own derived series). NaN
 * at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att    [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                    double[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(att_rates) / datt, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_att_rates_jacobian_att_f64(const double att[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_att_rates with respect to att: J[i, j] = d out_i / d att_j, rows =
 * att_rates (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived
 * from omega_to_att_rates's steps (same branches; Taylor arms with their own derived series). NaN
 * at gimbal lock (the derivative does not exist there).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att    [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                    float[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(att_rates) / datt, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_att_rates_jacobian_att_f32(const float att[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of omega_to_att_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows
 * = att_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_att_rates's steps (same branches; Taylor arms with their own derived
 * series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att    [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                    double[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; double[3]
 * @param[out] J      d(att_rates) / domega, row-major (3 outputs x 3 inputs); double[9], element
 *                    (i, j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_att_rates_jacobian_omega_f64(const double att[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of omega_to_att_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows
 * = att_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_att_rates's steps (same branches; Taylor arms with their own derived
 * series). NaN at gimbal lock (the derivative does not exist there).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity
 * (body frame) [rad/s].
 * Domain: all angles, all omega.
 * Seed equation: 35 (extension).
 *
 * @param[in]  att    [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma);
 *                    float[3]
 * @param[in]  omega  body angular velocity [rad/s], body frame; float[3]
 * @param[out] J      d(att_rates) / domega, row-major (3 outputs x 3 inputs); float[9], element
 *                    (i, j) at [3*i + j]
 *
 * @par Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs
 * (worst-case path, called functions included)
 */
void att_omega_to_att_rates_jacobian_omega_f32(const float att[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of rotvec_derivative with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * phi_dot (3) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi with |phi| < 2 pi, all omega.
 * Seed equation: - (extends 25).
 *
 * @param[in]  phi    rotation vector theta*axis, |phi| < 2 pi; double[3]
 * @param[in]  omega  body angular rate [rad/s] (R^T dR/dt = [omega]x); double[3]
 * @param[out] J      d(phi_dot) / dphi, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 83 mul, 61 add, 3 neg, 7 div, 2 sqrt, 2 trans, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_rotvec_derivative_jacobian_phi_f64(const double phi[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of rotvec_derivative with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * phi_dot (3) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi with |phi| < 2 pi, all omega.
 * Seed equation: - (extends 25).
 *
 * @param[in]  phi    rotation vector theta*axis, |phi| < 2 pi; float[3]
 * @param[in]  omega  body angular rate [rad/s] (R^T dR/dt = [omega]x); float[3]
 * @param[out] J      d(phi_dot) / dphi, row-major (3 outputs x 3 inputs); float[9], element (i, j)
 *                    at [3*i + j]
 *
 * @par Operations: 83 mul, 61 add, 3 neg, 7 div, 2 sqrt, 2 trans, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_rotvec_derivative_jacobian_phi_f32(const float phi[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of rotvec_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows
 * = phi_dot (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from rotvec_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi with |phi| < 2 pi, all omega.
 * Seed equation: - (extends 25).
 *
 * @param[in]  phi    rotation vector theta*axis, |phi| < 2 pi; double[3]
 * @param[in]  omega  body angular rate [rad/s] (R^T dR/dt = [omega]x); double[3]
 * @param[out] J      d(phi_dot) / domega, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 40 mul, 27 add, 3 neg, 2 div, 1 sqrt, 1 trans, 1 cmp, 1 branch
 * (worst-case path, called functions included)
 */
void att_rotvec_derivative_jacobian_omega_f64(const double phi[3], const double omega[3], double J[9]);

/**
 * @brief Jacobian of rotvec_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows
 * = phi_dot (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from rotvec_derivative's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite phi with |phi| < 2 pi, all omega.
 * Seed equation: - (extends 25).
 *
 * @param[in]  phi    rotation vector theta*axis, |phi| < 2 pi; float[3]
 * @param[in]  omega  body angular rate [rad/s] (R^T dR/dt = [omega]x); float[3]
 * @param[out] J      d(phi_dot) / domega, row-major (3 outputs x 3 inputs); float[9], element (i,
 *                    j) at [3*i + j]
 *
 * @par Operations: 40 mul, 27 add, 3 neg, 2 div, 1 sqrt, 1 trans, 1 cmp, 1 branch
 * (worst-case path, called functions included)
 */
void att_rotvec_derivative_jacobian_omega_f32(const float phi[3], const float omega[3], float J[9]);

/**
 * @brief Jacobian of coning_rotvec_n1 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived
 * from coning_rotvec_n1's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  1 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[3], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 3 inputs); double[9], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n1_jacobian_f64(const double dtheta[3], double J[9]);

/**
 * @brief Jacobian of coning_rotvec_n1 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived
 * from coning_rotvec_n1's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  1 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[3], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 3 inputs); float[9], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: none
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n1_jacobian_f32(const float dtheta[3], float J[9]);

/**
 * @brief Jacobian of coning_rotvec_n2 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^6. Derived
 * from coning_rotvec_n2's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  2 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[6], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 6 inputs); double[18], element (i,
 *                     j) at [6*i + j]
 *
 * @par Operations: 6 mul, 6 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n2_jacobian_f64(const double dtheta[6], double J[18]);

/**
 * @brief Jacobian of coning_rotvec_n2 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^6. Derived
 * from coning_rotvec_n2's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  2 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[6], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 6 inputs); float[18], element (i,
 *                     j) at [6*i + j]
 *
 * @par Operations: 6 mul, 6 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n2_jacobian_f32(const float dtheta[6], float J[18]);

/**
 * @brief Jacobian of coning_rotvec_n3 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^9. Derived
 * from coning_rotvec_n3's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  3 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[9], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 9 inputs); double[27], element (i,
 *                     j) at [9*i + j]
 *
 * @par Operations: 12 mul, 3 add, 9 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n3_jacobian_f64(const double dtheta[9], double J[27]);

/**
 * @brief Jacobian of coning_rotvec_n3 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^9. Derived
 * from coning_rotvec_n3's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  3 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[9], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 9 inputs); float[27], element (i,
 *                     j) at [9*i + j]
 *
 * @par Operations: 12 mul, 3 add, 9 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n3_jacobian_f32(const float dtheta[9], float J[27]);

/**
 * @brief Jacobian of coning_rotvec_n4 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^12. Derived
 * from coning_rotvec_n4's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  4 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[12], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 12 inputs); double[36], element (i,
 *                     j) at [12*i + j]
 *
 * @par Operations: 18 mul, 6 add, 12 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n4_jacobian_f64(const double dtheta[12], double J[36]);

/**
 * @brief Jacobian of coning_rotvec_n4 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^12. Derived
 * from coning_rotvec_n4's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  4 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[12], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 12 inputs); float[36], element (i,
 *                     j) at [12*i + j]
 *
 * @par Operations: 18 mul, 6 add, 12 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n4_jacobian_f32(const float dtheta[12], float J[36]);

/**
 * @brief Jacobian of coning_rotvec_n5 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^15. Derived
 * from coning_rotvec_n5's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  5 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[15], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 15 inputs); double[45], element (i,
 *                     j) at [15*i + j]
 *
 * @par Operations: 24 mul, 9 add, 15 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n5_jacobian_f64(const double dtheta[15], double J[45]);

/**
 * @brief Jacobian of coning_rotvec_n5 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^15. Derived
 * from coning_rotvec_n5's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  5 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[15], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 15 inputs); float[45], element (i,
 *                     j) at [15*i + j]
 *
 * @par Operations: 24 mul, 9 add, 15 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n5_jacobian_f32(const float dtheta[15], float J[45]);

/**
 * @brief Jacobian of coning_rotvec_n6 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^18. Derived
 * from coning_rotvec_n6's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  6 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); double[18], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 18 inputs); double[54], element (i,
 *                     j) at [18*i + j]
 *
 * @par Operations: 30 mul, 12 add, 18 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n6_jacobian_f64(const double dtheta[18], double J[54]);

/**
 * @brief Jacobian of coning_rotvec_n6 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows
 * = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^18. Derived
 * from coning_rotvec_n6's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: all finite dtheta.
 * Seed equation: - (extends 25).
 *
 * @param[in]  dtheta  6 gyro angle increments over equal subintervals [rad], row i = increment i
 *                     (oldest first); float[18], element (i, j) at [3*i + j]
 * @param[out] J       d(phi) / ddtheta, row-major (3 outputs x 18 inputs); float[54], element (i,
 *                     j) at [18*i + j]
 *
 * @par Operations: 30 mul, 12 add, 18 neg
 * (worst-case path, called functions included)
 */
void att_coning_rotvec_n6_jacobian_f32(const float dtheta[18], float J[54]);

/**
 * @brief Jacobian of so3_right_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * Jr (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_right_jacobian's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] J    d(Jr) / dphi, row-major (9 outputs x 3 inputs); double[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 96 mul, 69 add, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_jacobian_f64(const double phi[3], double J[27]);

/**
 * @brief Jacobian of so3_right_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * Jr (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_right_jacobian's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] J    d(Jr) / dphi, row-major (9 outputs x 3 inputs); float[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 96 mul, 69 add, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_jacobian_f32(const float phi[3], float J[27]);

/**
 * @brief Jacobian of so3_left_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jl
 * (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] J    d(Jl) / dphi, row-major (9 outputs x 3 inputs); double[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 96 mul, 69 add, 30 neg, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_jacobian_f64(const double phi[3], double J[27]);

/**
 * @brief Jacobian of so3_left_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jl
 * (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] J    d(Jl) / dphi, row-major (9 outputs x 3 inputs); float[27], element (i, j) at
 *                  [3*i + j]
 *
 * @par Operations: 96 mul, 69 add, 30 neg, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_jacobian_f32(const float phi[3], float J[27]);

/**
 * @brief Jacobian of so3_right_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows
 * = Jr_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_right_jacobian_inv's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] J    d(Jr_inv) / dphi, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                  at [3*i + j]
 *
 * @par Operations: 78 mul, 62 add, 1 neg, 7 div, 1 sqrt, 2 trans, 4 cmp, 4 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_inv_jacobian_f64(const double phi[3], double J[27]);

/**
 * @brief Jacobian of so3_right_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows
 * = Jr_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_right_jacobian_inv's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] J    d(Jr_inv) / dphi, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                  at [3*i + j]
 *
 * @par Operations: 78 mul, 62 add, 1 neg, 7 div, 1 sqrt, 2 trans, 4 cmp, 4 branch
 * (worst-case path, called functions included)
 */
void att_so3_right_jacobian_inv_jacobian_f32(const float phi[3], float J[27]);

/**
 * @brief Jacobian of so3_left_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows
 * = Jl_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian_inv's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; double[3]
 * @param[out] J    d(Jl_inv) / dphi, row-major (9 outputs x 3 inputs); double[27], element (i, j)
 *                  at [3*i + j]
 *
 * @par Operations: 78 mul, 62 add, 31 neg, 7 div, 1 sqrt, 2 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_inv_jacobian_f64(const double phi[3], double J[27]);

/**
 * @brief Jacobian of so3_left_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows
 * = Jl_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian_inv's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite phi with |phi| < 2 pi.
 * Seed equation: -.
 *
 * @param[in]  phi  rotation vector theta*axis; float[3]
 * @param[out] J    d(Jl_inv) / dphi, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                  at [3*i + j]
 *
 * @par Operations: 78 mul, 62 add, 31 neg, 7 div, 1 sqrt, 2 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included)
 */
void att_so3_left_jacobian_inv_jacobian_f32(const float phi[3], float J[27]);

/**
 * @brief Jacobian of quat_boxplus with respect to q: J[i, j] = d out_i / d q_j, rows = qp (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (homogeneous of degree 1 in q). Derived from quat_boxplus's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all finite dtheta, |q| = 1.
 * Seed equation: -.
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[in]  dtheta  rotation vector increment (body frame); double[3]
 * @param[out] J       d(qp) / dq, row-major (4 outputs x 4 inputs); double[16], element (i, j) at
 *                     [4*i + j]
 *
 * @par Operations: 19 mul, 10 add, 3 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxplus_jacobian_q_f64(const double q[4], const double dtheta[3], double J[16]);

/**
 * @brief Jacobian of quat_boxplus with respect to q: J[i, j] = d out_i / d q_j, rows = qp (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (homogeneous of degree 1 in q). Derived from quat_boxplus's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all finite dtheta, |q| = 1.
 * Seed equation: -.
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[in]  dtheta  rotation vector increment (body frame); float[3]
 * @param[out] J       d(qp) / dq, row-major (4 outputs x 4 inputs); float[16], element (i, j) at
 *                     [4*i + j]
 *
 * @par Operations: 19 mul, 10 add, 3 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxplus_jacobian_q_f32(const float q[4], const float dtheta[3], float J[16]);

/**
 * @brief Jacobian of quat_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * qp (4) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from
 * quat_boxplus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all finite dtheta, |q| = 1.
 * Seed equation: -.
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; double[4]
 * @param[in]  dtheta  rotation vector increment (body frame); double[3]
 * @param[out] J       d(qp) / ddtheta, row-major (4 outputs x 3 inputs); double[12], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 126 mul, 67 add, 6 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 3 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxplus_jacobian_dtheta_f64(const double q[4], const double dtheta[3], double J[12]);

/**
 * @brief Jacobian of quat_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * qp (4) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from
 * quat_boxplus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: all finite dtheta, |q| = 1.
 * Seed equation: -.
 *
 * @param[in]  q       unit quaternion [w, x, y, z]; float[4]
 * @param[in]  dtheta  rotation vector increment (body frame); float[3]
 * @param[out] J       d(qp) / ddtheta, row-major (4 outputs x 3 inputs); float[12], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 126 mul, 67 add, 6 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 3 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_quat_boxplus_jacobian_dtheta_f32(const float q[4], const float dtheta[3], float J[12]);

/**
 * @brief Jacobian of dcm_boxplus with respect to R: J[i, j] = d out_i / d R_j, rows = Rp (9)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_boxplus's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite dtheta, R orthonormal, det R = 1.
 * Seed equation: -.
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  dtheta  rotation vector increment (body frame); double[3]
 * @param[out] J       d(Rp) / dR, row-major (9 outputs x 9 inputs); double[81], element (i, j) at
 *                     [9*i + j]
 *
 * @par Operations: 31 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxplus_jacobian_R_f64(const double R[9], const double dtheta[3], double J[81]);

/**
 * @brief Jacobian of dcm_boxplus with respect to R: J[i, j] = d out_i / d R_j, rows = Rp (9)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_boxplus's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite dtheta, R orthonormal, det R = 1.
 * Seed equation: -.
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  dtheta  rotation vector increment (body frame); float[3]
 * @param[out] J       d(Rp) / dR, row-major (9 outputs x 9 inputs); float[81], element (i, j) at
 *                     [9*i + j]
 *
 * @par Operations: 31 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxplus_jacobian_R_f32(const float R[9], const float dtheta[3], float J[81]);

/**
 * @brief Jacobian of dcm_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = Rp
 * (9) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from
 * dcm_boxplus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite dtheta, R orthonormal, det R = 1.
 * Seed equation: -.
 *
 * @param[in]  R       rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  dtheta  rotation vector increment (body frame); double[3]
 * @param[out] J       d(Rp) / ddtheta, row-major (9 outputs x 3 inputs); double[27], element (i,
 *                     j) at [3*i + j]
 *
 * @par Operations: 274 mul, 169 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxplus_jacobian_dtheta_f64(const double R[9], const double dtheta[3], double J[27]);

/**
 * @brief Jacobian of dcm_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = Rp
 * (9) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from
 * dcm_boxplus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite dtheta, R orthonormal, det R = 1.
 * Seed equation: -.
 *
 * @param[in]  R       rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  dtheta  rotation vector increment (body frame); float[3]
 * @param[out] J       d(Rp) / ddtheta, row-major (9 outputs x 3 inputs); float[27], element (i, j)
 *                     at [3*i + j]
 *
 * @par Operations: 274 mul, 169 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxplus_jacobian_dtheta_f32(const float R[9], const float dtheta[3], float J[27]);

/**
 * @brief Jacobian of dcm_boxminus with respect to R1: J[i, j] = d out_i / d R1_j, rows = dtheta
 * (3) flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the
 * evaluation form as written off the rotations (it depends on the branch taken there); only J
 * applied to tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from
 * dcm_boxminus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.
 * Seed equation: -.
 *
 * @param[in]  R1  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  R0  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J   d(dtheta) / dR1, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 305 mul, 212 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 4 call,
 * 12 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxminus_jacobian_R1_f64(const double R1[9], const double R0[9], double J[27]);

/**
 * @brief Jacobian of dcm_boxminus with respect to R1: J[i, j] = d out_i / d R1_j, rows = dtheta
 * (3) flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the
 * evaluation form as written off the rotations (it depends on the branch taken there); only J
 * applied to tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from
 * dcm_boxminus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.
 * Seed equation: -.
 *
 * @param[in]  R1  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  R0  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J   d(dtheta) / dR1, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 305 mul, 212 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 4 call,
 * 12 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxminus_jacobian_R1_f32(const float R1[9], const float R0[9], float J[27]);

/**
 * @brief Jacobian of dcm_boxminus with respect to R0: J[i, j] = d out_i / d R0_j, rows = dtheta
 * (3) flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the
 * evaluation form as written off the rotations (it depends on the branch taken there); only J
 * applied to tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from
 * dcm_boxminus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.
 * Seed equation: -.
 *
 * @param[in]  R1  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  R0  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J   d(dtheta) / dR0, row-major (3 outputs x 9 inputs); double[27], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 305 mul, 212 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 4 call,
 * 12 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxminus_jacobian_R0_f64(const double R1[9], const double R0[9], double J[27]);

/**
 * @brief Jacobian of dcm_boxminus with respect to R0: J[i, j] = d out_i / d R0_j, rows = dtheta
 * (3) flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the
 * evaluation form as written off the rotations (it depends on the branch taken there); only J
 * applied to tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from
 * dcm_boxminus's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.
 * Seed equation: -.
 *
 * @param[in]  R1  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  R0  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J   d(dtheta) / dR0, row-major (3 outputs x 9 inputs); float[27], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 305 mul, 212 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 4 call,
 * 12 abs
 * (worst-case path, called functions included)
 */
void att_dcm_boxminus_jacobian_R0_f32(const float R1[9], const float R0[9], float J[27]);

/**
 * @brief Jacobian of quat_inverse_rotate with respect to q: J[i, j] = d out_i / d q_j, rows =
 * v_rot (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the
 * evaluation form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_inverse_rotate_tangent_jacobian_q. Derived from quat_inverse_rotate's steps (same branches;
 * Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v  vector; double[3]
 * @param[out] J  d(v_rot) / dq, row-major (3 outputs x 4 inputs); double[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 81 mul, 54 add, 6 neg, 3 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_jacobian_q_f64(const double q[4], const double v[3], double J[12]);

/**
 * @brief Jacobian of quat_inverse_rotate with respect to q: J[i, j] = d out_i / d q_j, rows =
 * v_rot (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the
 * evaluation form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_inverse_rotate_tangent_jacobian_q. Derived from quat_inverse_rotate's steps (same branches;
 * Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v  vector; float[3]
 * @param[out] J  d(v_rot) / dq, row-major (3 outputs x 4 inputs); float[12], element (i, j) at
 *                [4*i + j]
 *
 * @par Operations: 81 mul, 54 add, 6 neg, 3 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_jacobian_q_f32(const float q[4], const float v[3], float J[12]);

/**
 * @brief Jacobian of quat_inverse_rotate with respect to v: J[i, j] = d out_i / d v_j, rows =
 * v_rot (3) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from
 * quat_inverse_rotate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v  vector; double[3]
 * @param[out] J  d(v_rot) / dv, row-major (3 outputs x 3 inputs); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 27 mul, 12 add, 6 neg, 2 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_jacobian_v_f64(const double q[4], const double v[3], double J[9]);

/**
 * @brief Jacobian of quat_inverse_rotate with respect to v: J[i, j] = d out_i / d v_j, rows =
 * v_rot (3) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from
 * quat_inverse_rotate's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v  vector; float[3]
 * @param[out] J  d(v_rot) / dv, row-major (3 outputs x 3 inputs); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 27 mul, 12 add, 6 neg, 2 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_jacobian_v_f32(const float q[4], const float v[3], float J[9]);

/**
 * @brief Jacobian of quat_angle with respect to q0: J[i, j] = d out_i / d q0_j, rows = angle (1)
 * flattened row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation
 * form extended off |q0| = 1 as written (homogeneous of degree 0 in q0). Derived from quat_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J   d(angle) / dq0, row-major (1 outputs x 4 inputs); double[4], element (i, j) at
 *                 [4*i + j]
 *
 * @par Operations: 53 mul, 38 add, 21 neg, 2 div, 1 sqrt, 7 cmp, 4 branch, 2 call, 5 abs
 * (worst-case path, called functions included)
 */
void att_quat_angle_jacobian_q0_f64(const double q0[4], const double q1[4], double J[4]);

/**
 * @brief Jacobian of quat_angle with respect to q0: J[i, j] = d out_i / d q0_j, rows = angle (1)
 * flattened row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation
 * form extended off |q0| = 1 as written (homogeneous of degree 0 in q0). Derived from quat_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J   d(angle) / dq0, row-major (1 outputs x 4 inputs); float[4], element (i, j) at
 *                 [4*i + j]
 *
 * @par Operations: 53 mul, 38 add, 21 neg, 2 div, 1 sqrt, 7 cmp, 4 branch, 2 call, 5 abs
 * (worst-case path, called functions included)
 */
void att_quat_angle_jacobian_q0_f32(const float q0[4], const float q1[4], float J[4]);

/**
 * @brief Jacobian of quat_angle with respect to q1: J[i, j] = d out_i / d q1_j, rows = angle (1)
 * flattened row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation
 * form extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from quat_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J   d(angle) / dq1, row-major (1 outputs x 4 inputs); double[4], element (i, j) at
 *                 [4*i + j]
 *
 * @par Operations: 52 mul, 38 add, 9 neg, 2 div, 1 sqrt, 7 cmp, 4 branch, 2 call, 5 abs
 * (worst-case path, called functions included)
 */
void att_quat_angle_jacobian_q1_f64(const double q0[4], const double q1[4], double J[4]);

/**
 * @brief Jacobian of quat_angle with respect to q1: J[i, j] = d out_i / d q1_j, rows = angle (1)
 * flattened row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation
 * form extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from quat_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J   d(angle) / dq1, row-major (1 outputs x 4 inputs); float[4], element (i, j) at
 *                 [4*i + j]
 *
 * @par Operations: 52 mul, 38 add, 9 neg, 2 div, 1 sqrt, 7 cmp, 4 branch, 2 call, 5 abs
 * (worst-case path, called functions included)
 */
void att_quat_angle_jacobian_q1_f32(const float q0[4], const float q1[4], float J[4]);

/**
 * @brief Jacobian of dcm_angle with respect to R0: J[i, j] = d out_i / d R0_j, rows = angle (1)
 * flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from dcm_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.
 * Seed equation: -.
 *
 * @param[in]  R0  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  R1  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J   d(angle) / dR0, row-major (1 outputs x 9 inputs); double[9], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 219 mul, 183 add, 45 neg, 6 div, 3 sqrt, 31 cmp, 17 branch, 2 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_angle_jacobian_R0_f64(const double R0[9], const double R1[9], double J[9]);

/**
 * @brief Jacobian of dcm_angle with respect to R0: J[i, j] = d out_i / d R0_j, rows = angle (1)
 * flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from dcm_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.
 * Seed equation: -.
 *
 * @param[in]  R0  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  R1  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J   d(angle) / dR0, row-major (1 outputs x 9 inputs); float[9], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 219 mul, 183 add, 45 neg, 6 div, 3 sqrt, 31 cmp, 17 branch, 2 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_angle_jacobian_R0_f32(const float R0[9], const float R1[9], float J[9]);

/**
 * @brief Jacobian of dcm_angle with respect to R1: J[i, j] = d out_i / d R1_j, rows = angle (1)
 * flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from dcm_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.
 * Seed equation: -.
 *
 * @param[in]  R0  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[in]  R1  rotation matrix, row-major; double[9], element (i, j) at [3*i + j]
 * @param[out] J   d(angle) / dR1, row-major (1 outputs x 9 inputs); double[9], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 219 mul, 183 add, 45 neg, 6 div, 3 sqrt, 31 cmp, 17 branch, 2 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_angle_jacobian_R1_f64(const double R0[9], const double R1[9], double J[9]);

/**
 * @brief Jacobian of dcm_angle with respect to R1: J[i, j] = d out_i / d R1_j, rows = angle (1)
 * flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from dcm_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 *
 * Precision: float; switch points derived for float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.
 * Seed equation: -.
 *
 * @param[in]  R0  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[in]  R1  rotation matrix, row-major; float[9], element (i, j) at [3*i + j]
 * @param[out] J   d(angle) / dR1, row-major (1 outputs x 9 inputs); float[9], element (i, j) at
 *                 [9*i + j]
 *
 * @par Operations: 219 mul, 183 add, 45 neg, 6 div, 3 sqrt, 31 cmp, 17 branch, 2 call, 9 abs
 * (worst-case path, called functions included)
 */
void att_dcm_angle_jacobian_R1_f32(const float R0[9], const float R1[9], float J[9]);

/**
 * @brief Jacobian of quat_slerp with respect to q0: J[i, j] = d out_i / d q0_j, rows = q (4)
 * flattened row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation
 * form extended off |q0| = 1 as written (homogeneous of degree 1 in q0). Derived from quat_slerp's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); double
 * @param[out] J   d(q) / dq0, row-major (4 outputs x 4 inputs); double[16], element (i, j) at [4*i
 *                 + j]
 *
 * @par Operations: 372 mul, 207 add, 38 neg, 18 div, 4 sqrt, 7 trans, 30 cmp, 24 branch, 8 call,
 * 21 abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_jacobian_q0_f64(const double q0[4], const double q1[4], double t, double J[16]);

/**
 * @brief Jacobian of quat_slerp with respect to q0: J[i, j] = d out_i / d q0_j, rows = q (4)
 * flattened row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation
 * form extended off |q0| = 1 as written (homogeneous of degree 1 in q0). Derived from quat_slerp's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); float
 * @param[out] J   d(q) / dq0, row-major (4 outputs x 4 inputs); float[16], element (i, j) at [4*i
 *                 + j]
 *
 * @par Operations: 372 mul, 207 add, 38 neg, 18 div, 4 sqrt, 7 trans, 30 cmp, 24 branch, 8 call,
 * 21 abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_jacobian_q0_f32(const float q0[4], const float q1[4], float t, float J[16]);

/**
 * @brief Jacobian of quat_slerp with respect to q1: J[i, j] = d out_i / d q1_j, rows = q (4)
 * flattened row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation
 * form extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from quat_slerp's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); double
 * @param[out] J   d(q) / dq1, row-major (4 outputs x 4 inputs); double[16], element (i, j) at [4*i
 *                 + j]
 *
 * @par Operations: 372 mul, 191 add, 23 neg, 18 div, 4 sqrt, 7 trans, 30 cmp, 24 branch, 7 call,
 * 21 abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_jacobian_q1_f64(const double q0[4], const double q1[4], double t, double J[16]);

/**
 * @brief Jacobian of quat_slerp with respect to q1: J[i, j] = d out_i / d q1_j, rows = q (4)
 * flattened row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation
 * form extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from quat_slerp's
 * steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); float
 * @param[out] J   d(q) / dq1, row-major (4 outputs x 4 inputs); float[16], element (i, j) at [4*i
 *                 + j]
 *
 * @par Operations: 372 mul, 191 add, 23 neg, 18 div, 4 sqrt, 7 trans, 30 cmp, 24 branch, 7 call,
 * 21 abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_jacobian_q1_f32(const float q0[4], const float q1[4], float t, float J[16]);

/**
 * @brief Jacobian of quat_slerp with respect to t: J[i, j] = d out_i / d t_j, rows = q (4)
 * flattened row-major, columns = t flattened row-major; d/dt. Derived from quat_slerp's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); double
 * @param[out] J   d(q) / dt, row-major (4 outputs x 1 inputs); double[4], element (i, j) at [1*i +
 *                 j]
 *
 * @par Operations: 151 mul, 73 add, 13 neg, 10 div, 3 sqrt, 5 trans, 16 cmp, 14 branch, 5 call, 13
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_jacobian_t_f64(const double q0[4], const double q1[4], double t, double J[4]);

/**
 * @brief Jacobian of quat_slerp with respect to t: J[i, j] = d out_i / d t_j, rows = q (4)
 * flattened row-major, columns = t flattened row-major; d/dt. Derived from quat_slerp's steps
 * (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q0| = 1, |q1| = 1, all finite t.
 * Seed equation: -.
 *
 * @param[in]  q0  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  q1  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  t   interpolation parameter (0: q0, 1: q1; outside extrapolates); float
 * @param[out] J   d(q) / dt, row-major (4 outputs x 1 inputs); float[4], element (i, j) at [1*i +
 *                 j]
 *
 * @par Operations: 151 mul, 73 add, 13 neg, 10 div, 3 sqrt, 5 trans, 16 cmp, 14 branch, 5 call, 13
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_slerp_jacobian_t_f32(const float q0[4], const float q1[4], float t, float J[4]);

/**
 * @brief Jacobian of quat_from_two_vectors with respect to a: J[i, j] = d out_i / d a_j, rows = q
 * (4) flattened row-major, columns = a flattened row-major; ambient: d/da in R^3; the result is
 * homogeneous of degree 0, so J a = 0. Derived from quat_from_two_vectors's steps (same branches;
 * Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: a != 0 (any finite scale), b != 0 (any finite scale).
 * Seed equation: -.
 *
 * @param[in]  a  non-zero vector; double[3]
 * @param[in]  b  non-zero vector; double[3]
 * @param[out] J  d(q) / da, row-major (4 outputs x 3 inputs); double[12], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 143 mul, 62 add, 7 neg, 11 div, 6 sqrt, 10 cmp, 7 branch, 18 abs
 * (worst-case path, called functions included)
 */
void att_quat_from_two_vectors_jacobian_a_f64(const double a[3], const double b[3], double J[12]);

/**
 * @brief Jacobian of quat_from_two_vectors with respect to a: J[i, j] = d out_i / d a_j, rows = q
 * (4) flattened row-major, columns = a flattened row-major; ambient: d/da in R^3; the result is
 * homogeneous of degree 0, so J a = 0. Derived from quat_from_two_vectors's steps (same branches;
 * Taylor arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: a != 0 (any finite scale), b != 0 (any finite scale).
 * Seed equation: -.
 *
 * @param[in]  a  non-zero vector; float[3]
 * @param[in]  b  non-zero vector; float[3]
 * @param[out] J  d(q) / da, row-major (4 outputs x 3 inputs); float[12], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 143 mul, 62 add, 7 neg, 11 div, 6 sqrt, 10 cmp, 7 branch, 18 abs
 * (worst-case path, called functions included)
 */
void att_quat_from_two_vectors_jacobian_a_f32(const float a[3], const float b[3], float J[12]);

/**
 * @brief Jacobian of quat_from_two_vectors with respect to b: J[i, j] = d out_i / d b_j, rows = q
 * (4) flattened row-major, columns = b flattened row-major; ambient: d/db in R^3; the result is
 * homogeneous of degree 0, so J b = 0. Derived from quat_from_two_vectors's steps (same branches;
 * Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: a != 0 (any finite scale), b != 0 (any finite scale).
 * Seed equation: -.
 *
 * @param[in]  a  non-zero vector; double[3]
 * @param[in]  b  non-zero vector; double[3]
 * @param[out] J  d(q) / db, row-major (4 outputs x 3 inputs); double[12], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 134 mul, 52 add, 3 neg, 10 div, 5 sqrt, 4 cmp, 3 branch, 6 abs
 * (worst-case path, called functions included)
 */
void att_quat_from_two_vectors_jacobian_b_f64(const double a[3], const double b[3], double J[12]);

/**
 * @brief Jacobian of quat_from_two_vectors with respect to b: J[i, j] = d out_i / d b_j, rows = q
 * (4) flattened row-major, columns = b flattened row-major; ambient: d/db in R^3; the result is
 * homogeneous of degree 0, so J b = 0. Derived from quat_from_two_vectors's steps (same branches;
 * Taylor arms with their own derived series).
 *
 * Precision: float; switch points derived for float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: a != 0 (any finite scale), b != 0 (any finite scale).
 * Seed equation: -.
 *
 * @param[in]  a  non-zero vector; float[3]
 * @param[in]  b  non-zero vector; float[3]
 * @param[out] J  d(q) / db, row-major (4 outputs x 3 inputs); float[12], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 134 mul, 52 add, 3 neg, 10 div, 5 sqrt, 4 cmp, 3 branch, 6 abs
 * (worst-case path, called functions included)
 */
void att_quat_from_two_vectors_jacobian_b_f32(const float a[3], const float b[3], float J[12]);

/**
 * @brief Jacobian of dcm_orthonormalize with respect to R: J[i, j] = d out_i / d R_j, rows = Q (9)
 * flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from
 * dcm_orthonormalize's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: double.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite R with det R > 0.
 * Seed equation: -.
 *
 * @param[in]  R  matrix near a rotation, row-major, det R > 0; double[9], element (i, j) at [3*i +
 *                j]
 * @param[out] J  d(Q) / dR, row-major (9 outputs x 9 inputs); double[81], element (i, j) at [9*i +
 *                j]
 *
 * @par Operations: 5472 mul, 3773 add, 82 neg, 18 div, 2 sqrt, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_dcm_orthonormalize_jacobian_f64(const double R[9], double J[81]);

/**
 * @brief Jacobian of dcm_orthonormalize with respect to R: J[i, j] = d out_i / d R_j, rows = Q (9)
 * flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from
 * dcm_orthonormalize's steps (same branches; Taylor arms with their own derived series).
 *
 * Precision: float.
 * Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
 * Domain: all finite R with det R > 0.
 * Seed equation: -.
 *
 * @param[in]  R  matrix near a rotation, row-major, det R > 0; float[9], element (i, j) at [3*i +
 *                j]
 * @param[out] J  d(Q) / dR, row-major (9 outputs x 9 inputs); float[81], element (i, j) at [9*i +
 *                j]
 *
 * @par Operations: 5472 mul, 3773 add, 82 neg, 18 div, 2 sqrt, 2 cmp, 2 branch
 * (worst-case path, called functions included)
 */
void att_dcm_orthonormalize_jacobian_f32(const float R[9], float J[81]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_dcm: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_dcm(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = R (9) flattened row-major. Evaluated from quat_to_dcm's outputs (a linear
 * combination found and proven equal to J_q E on |q| = 1).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(R) / d dtheta, row-major (9 outputs x 3); double[27], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 12 mul, 11 add, 11 neg, 1 call
 * (worst-case path, called functions included)
 */
void att_quat_to_dcm_tangent_jacobian_f64(const double q[4], double J[27]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_dcm: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_dcm(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = R (9) flattened row-major. Evaluated from quat_to_dcm's outputs (a linear
 * combination found and proven equal to J_q E on |q| = 1).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(R) / d dtheta, row-major (9 outputs x 3); float[27], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 12 mul, 11 add, 11 neg, 1 call
 * (worst-case path, called functions included)
 */
void att_quat_to_dcm_tangent_jacobian_f32(const float q[4], float J[27]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_rotate: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = v_rot (3) flattened row-major. Evaluated from quat_to_dcm's outputs (a
 * linear combination found and proven equal to J_q E on |q| = 1).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v  vector; double[3]
 * @param[out] J  d(v_rot) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 30 mul, 20 add, 2 neg, 1 call
 * (worst-case path, called functions included)
 */
void att_quat_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_rotate: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = v_rot (3) flattened row-major. Evaluated from quat_to_dcm's outputs (a
 * linear combination found and proven equal to J_q E on |q| = 1).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: |q| = 1.
 * Seed equation: 33.
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v  vector; float[3]
 * @param[out] J  d(v_rot) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 30 mul, 20 add, 2 neg, 1 call
 * (worst-case path, called functions included)
 */
void att_quat_rotate_tangent_jacobian_q_f32(const float q[4], const float v[3], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_rotvec: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_rotvec(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = phi (3) flattened row-major. Evaluated as quat_to_rotvec_jacobian
 * times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 29, 30 (inverted).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(phi) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 131 mul, 49 add, 4 neg, 8 div, 1 sqrt, 2 trans, 14 cmp, 10 branch, 1 call, 8
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rotvec_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_rotvec: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_rotvec(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = phi (3) flattened row-major. Evaluated as quat_to_rotvec_jacobian
 * times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 29, 30 (inverted).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(phi) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 131 mul, 49 add, 4 neg, 8 div, 1 sqrt, 2 trans, 14 cmp, 10 branch, 1 call, 8
 * abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rotvec_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xyz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyz_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xyz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyz_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xzy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzy_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xzy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzy_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yxz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxz_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yxz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxz_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yzx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzx_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yzx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzx_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zxy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxy_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zxy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxy_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zyx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (generalised).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyx_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zyx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (generalised).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyx_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xyx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 143 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyx_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xyx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 143 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xyx_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xzx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 143 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzx_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_xzx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 143 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_xzx_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yxy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 139 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxy_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yxy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 139 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yxy_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yzy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 139 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzy_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_yzy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 139 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_yzy_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zxz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 139 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxz_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zxz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 139 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zxz_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zyz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at
 *                [3*i + j]
 *
 * @par Operations: 139 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyz_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_euler_zyz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply
 * and rotvec_to_quat). NaN at gimbal lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: - (IV).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(angles) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 139 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_euler_zyz_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_rpy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_rpy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = rpy (3) flattened row-major. Evaluated as quat_to_rpy_jacobian times E =
 * d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal
 * lock.
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (corrected: atan2).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[out] J  d(rpy) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 2 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rpy_tangent_jacobian_f64(const double q[4], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_to_rpy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_rpy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = rpy (3) flattened row-major. Evaluated as quat_to_rpy_jacobian times E =
 * d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal
 * lock.
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
 * Domain: q != 0 (any finite scale).
 * Seed equation: 34 (corrected: atan2).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[out] J  d(rpy) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i +
 *                j]
 *
 * @par Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 2 call, 8 abs
 * (worst-case path, called functions included)
 */
void att_quat_to_rpy_tangent_jacobian_f32(const float q[4], float J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_inverse_rotate: J[i, j] = d out_i / d dtheta_j
 * at dtheta = 0 of quat_inverse_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation
 * vector (right perturbation); rows = v_rot (3) flattened row-major. Evaluated from
 * quat_inverse_rotate's outputs (a linear combination found and proven equal to J_q E on |q| = 1).
 *
 * Precision: double.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; double[4]
 * @param[in]  v  vector; double[3]
 * @param[out] J  d(v_rot) / d dtheta, row-major (3 outputs x 3); double[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 18 mul, 15 add, 6 neg, 3 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9]);

/**
 * @brief Tangent (attitude-error) Jacobian of quat_inverse_rotate: J[i, j] = d out_i / d dtheta_j
 * at dtheta = 0 of quat_inverse_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation
 * vector (right perturbation); rows = v_rot (3) flattened row-major. Evaluated from
 * quat_inverse_rotate's outputs (a linear combination found and proven equal to J_q E on |q| = 1).
 *
 * Precision: float.
 * Convention: Hamilton, scalar-first [w, x, y, z].
 * Domain: |q| = 1.
 * Seed equation: 33 (inverse).
 *
 * @param[in]  q  unit quaternion [w, x, y, z]; float[4]
 * @param[in]  v  vector; float[3]
 * @param[out] J  d(v_rot) / d dtheta, row-major (3 outputs x 3); float[9], element (i, j) at [3*i
 *                + j]
 *
 * @par Operations: 18 mul, 15 add, 6 neg, 3 call
 * (worst-case path, called functions included)
 */
void att_quat_inverse_rotate_tangent_jacobian_q_f32(const float q[4], const float v[3], float J[9]);

#ifdef __cplusplus
}
#endif

#endif /* ATTITUDE_H */
