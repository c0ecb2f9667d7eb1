/*
 * Eigen 3.4 competitors: eig_NAME_f64 / eig_NAME_f32 with the signatures of
 * the generated att_NAME_PREC functions (inputs first, outputs last, DCMs
 * row-major).  Each is the idiomatic Eigen call for the conversion:
 *   quat_to_dcm        Quaternion::toRotationMatrix
 *   dcm_to_quat        Quaternion(Matrix3)
 *   quat_multiply      Quaternion * Quaternion;  quat_rotate  Quaternion * Vector3
 *   quat_normalize     normalized();  quat_conjugate  conjugate()
 *   rotvec_to_*        AngleAxis(|phi|, phi / |phi|)  (identity if phi = 0)
 *   *_to_rotvec        AngleAxis(q) / AngleAxis(R): angle() * axis()
 *   axis_angle_*       AngleAxis(theta, k);  rodrigues_rotate  AngleAxis * Vector3
 *   euler_SEQ_to_*     AngleAxis(a1, e_i) * AngleAxis(a2, e_j) * AngleAxis(a3, e_k)
 *   *_to_euler_SEQ     Matrix3::eulerAngles(i, j, k)  (quaternions via toRotationMatrix)
 * Compiled in its own translation unit (no LTO), with -DNDEBUG.
 */
#include <Eigen/Geometry>

namespace {

template <class T> using Quat = Eigen::Quaternion<T>;
template <class T> using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using Mat3 = Eigen::Matrix<T, 3, 3>;
template <class T> using Mat3RowMajor = Eigen::Matrix<T, 3, 3, Eigen::RowMajor>;
template <class T> using AngleAxis = Eigen::AngleAxis<T>;

template <class T> Quat<T> load_quat(const T *q) { return Quat<T>(q[0], q[1], q[2], q[3]); }
template <class T> Vec3<T> load_vec(const T *v) { return Vec3<T>(v[0], v[1], v[2]); }
template <class T> Eigen::Map<const Mat3RowMajor<T>> load_dcm(const T *R) { return Eigen::Map<const Mat3RowMajor<T>>(R); }

template <class T> void store_quat(const Quat<T> &q, T *out)
{
    out[0] = q.w(); out[1] = q.x(); out[2] = q.y(); out[3] = q.z();
}
template <class T, class V> void store_vec(const V &v, T *out)
{
    out[0] = v[0]; out[1] = v[1]; out[2] = v[2];
}
template <class T, class M> void store_dcm(const M &m, T *R)
{
    Eigen::Map<Mat3RowMajor<T>> out(R);
    out = m;
}

template <class T> AngleAxis<T> rotvec_angle_axis(const T *phi)
{
    Vec3<T> p = load_vec(phi);
    T n = p.norm();
    if (n == T(0)) return AngleAxis<T>(T(0), Vec3<T>::UnitX());
    return AngleAxis<T>(n, p / n);
}

template <class T, int I, int J, int K> Quat<T> euler_quat(T a1, T a2, T a3)
{
    return AngleAxis<T>(a1, Vec3<T>::Unit(I)) * AngleAxis<T>(a2, Vec3<T>::Unit(J))
         * AngleAxis<T>(a3, Vec3<T>::Unit(K));
}

}  // namespace

#define COMMON(T, S) \
extern "C" void eig_quat_to_dcm_##S(const T q[4], T R[9]) { store_dcm<T>(load_quat(q).toRotationMatrix(), R); } \
extern "C" void eig_dcm_to_quat_##S(const T R[9], T q[4]) { store_quat(Quat<T>(load_dcm(R)), q); } \
extern "C" void eig_quat_multiply_##S(const T p[4], const T q[4], T r[4]) { store_quat<T>(load_quat(p) * load_quat(q), r); } \
extern "C" void eig_quat_rotate_##S(const T q[4], const T v[3], T out[3]) { store_vec<T>(load_quat(q) * load_vec(v), out); } \
extern "C" void eig_quat_normalize_##S(const T q[4], T qn[4]) { store_quat<T>(load_quat(q).normalized(), qn); } \
extern "C" void eig_quat_conjugate_##S(const T q[4], T qc[4]) { store_quat<T>(load_quat(q).conjugate(), qc); } \
extern "C" void eig_rotvec_to_quat_##S(const T phi[3], T q[4]) { store_quat(Quat<T>(rotvec_angle_axis(phi)), q); } \
extern "C" void eig_rotvec_to_dcm_##S(const T phi[3], T R[9]) { store_dcm<T>(rotvec_angle_axis(phi).toRotationMatrix(), R); } \
extern "C" void eig_quat_to_rotvec_##S(const T q[4], T phi[3]) \
{ AngleAxis<T> aa(load_quat(q)); store_vec<T>(aa.angle() * aa.axis(), phi); } \
extern "C" void eig_dcm_to_rotvec_##S(const T R[9], T phi[3]) \
{ AngleAxis<T> aa(load_dcm(R)); store_vec<T>(aa.angle() * aa.axis(), phi); } \
extern "C" void eig_axis_angle_to_dcm_##S(const T k[3], T theta, T R[9]) \
{ store_dcm<T>(AngleAxis<T>(theta, load_vec(k)).toRotationMatrix(), R); } \
extern "C" void eig_axis_angle_to_quat_##S(const T k[3], T theta, T q[4]) \
{ store_quat(Quat<T>(AngleAxis<T>(theta, load_vec(k))), q); } \
extern "C" void eig_rodrigues_rotate_##S(const T k[3], T theta, const T v[3], T out[3]) \
{ store_vec<T>(AngleAxis<T>(theta, load_vec(k)) * load_vec(v), out); } \
extern "C" void eig_rpy_to_dcm_##S(const T a[3], T R[9]) { store_dcm<T>(euler_quat<T, 2, 1, 0>(a[2], a[1], a[0]).toRotationMatrix(), R); } \
extern "C" void eig_rpy_to_quat_##S(const T a[3], T q[4]) { store_quat(euler_quat<T, 2, 1, 0>(a[2], a[1], a[0]), q); } \
extern "C" void eig_quat_to_rpy_##S(const T q[4], T a[3]) \
{ Vec3<T> e = load_quat(q).toRotationMatrix().eulerAngles(2, 1, 0); a[0] = e[2]; a[1] = e[1]; a[2] = e[0]; } \
extern "C" void eig_dcm_to_rpy_##S(const T R[9], T a[3]) \
{ Vec3<T> e = load_dcm(R).eulerAngles(2, 1, 0); a[0] = e[2]; a[1] = e[1]; a[2] = e[0]; } \
extern "C" void eig_att_to_dcm_##S(const T a[3], T R[9]) { store_dcm<T>(euler_quat<T, 2, 0, 1>(a[2], a[0], a[1]).toRotationMatrix(), R); } \
extern "C" void eig_dcm_to_att_##S(const T R[9], T a[3]) \
{ Vec3<T> e = load_dcm(R).eulerAngles(2, 0, 1); a[0] = e[1]; a[1] = e[2]; a[2] = e[0]; }

#define EULER(T, S, N, I, J, K) \
extern "C" void eig_euler_##N##_to_dcm_##S(const T a[3], T R[9]) { store_dcm<T>(euler_quat<T, I, J, K>(a[0], a[1], a[2]).toRotationMatrix(), R); } \
extern "C" void eig_euler_##N##_to_quat_##S(const T a[3], T q[4]) { store_quat(euler_quat<T, I, J, K>(a[0], a[1], a[2]), q); } \
extern "C" void eig_quat_to_euler_##N##_##S(const T q[4], T a[3]) { store_vec<T>(load_quat(q).toRotationMatrix().eulerAngles(I, J, K), a); } \
extern "C" void eig_dcm_to_euler_##N##_##S(const T R[9], T a[3]) { store_vec<T>(load_dcm(R).eulerAngles(I, J, K), a); }

#define SEQUENCES(X, T, S) \
    X(T, S, xyz, 0, 1, 2) X(T, S, xzy, 0, 2, 1) X(T, S, yxz, 1, 0, 2) X(T, S, yzx, 1, 2, 0) \
    X(T, S, zxy, 2, 0, 1) X(T, S, zyx, 2, 1, 0) X(T, S, xyx, 0, 1, 0) X(T, S, xzx, 0, 2, 0) \
    X(T, S, yxy, 1, 0, 1) X(T, S, yzy, 1, 2, 1) X(T, S, zxz, 2, 0, 2) X(T, S, zyz, 2, 1, 2)

COMMON(double, f64)
COMMON(float, f32)
SEQUENCES(EULER, double, f64)
SEQUENCES(EULER, float, f32)
