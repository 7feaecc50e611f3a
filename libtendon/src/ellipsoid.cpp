// Velocity manipulability ellipsoid (eq. 8) and the isotropy condition
// c^2 A^T A = J^T J (eq. 10).
#include "ellipsoid.hpp"

namespace tendon {

namespace {

// Exponent e with 2^e near the largest |entry| (0 for a zero matrix).
// x * 2^e entry by entry (exact; 0 stays 0, no inf * 0).
template <class M>
Mat ldexp_m(const M &x, int e) {
    return Mat(x).unaryExpr([e](double v) { return std::ldexp(v, e); });
}

}  // namespace

// Unit tendon-speed norm ||A qd|| <= 1 is ||R qd|| <= 1 with A = Q R, so the
// fingertip set is M = J R^-1 applied to the unit ball: its semi-axes are the
// singular values of M, its shape matrix S = M M^T = J (A^T A)^-1 J^T. Going
// through R avoids forming A^T A and squaring its condition number.
//
// A and J are first scaled by powers of two (exact) to unit size, and the
// results scaled back with ldexp, so the only values that can leave the
// double range are the final radii/shape/volume themselves (as 0 or inf,
// never NaN); the rank is decided on the scaled radii.
EllipsoidResult velocity_ellipsoid(const CMap &A_in, const CMap &J_in, const tendon_settings &st) {
    const int n = int(A_in.cols()), d = int(J_in.rows());
    const int ea = pow2_exponent(A_in), ej = pow2_exponent(J_in), k = ej - ea;
    const Mat A = ldexp_m(A_in, -ea), J = ldexp_m(J_in, -ej);
    Eigen::HouseholderQR<Mat> qr{A};
    const Mat R = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
    // M = J R^-1  <=>  R^T M^T = J^T
    const Mat Mt = R.transpose().triangularView<Eigen::Lower>().solve(Mat(J.transpose()));
    const Mat M = Mt.transpose();
    Eigen::JacobiSVD<Mat> svd(M, Eigen::ComputeFullU);
    EllipsoidResult e;
    const Vec radii = svd.singularValues().head(d);  // of the scaled problem
    e.axes = svd.matrixU();
    e.shape = ldexp_m(M * M.transpose(), 2 * k);
    e.radii = ldexp_m(radii, k);
    e.rank = 0;
    for (int i = 0; i < d; ++i)
        if (radii[i] > st.rank_tol * radii[0] && radii[0] > 0.0) ++e.rank;
    if (e.rank < d) {
        e.volume = 0.0;
        e.condition = std::numeric_limits<double>::infinity();
    } else {
        // Volume of the unit d-ball, pi^(d/2) / Gamma(d/2 + 1), times the semi-axes.
        e.volume = std::ldexp(std::pow(M_PI, d / 2.0) / std::tgamma(d / 2.0 + 1.0) * radii.prod(), d * k);
        e.condition = radii[0] / radii[d - 1];
    }
    return e;
}

// A and J are scaled by powers of two as in velocity_ellipsoid: the residual
// does not change, and c scales by 2^(ej - ea).
tendon_isotropy_result isotropy(const CMap &A_in, const CMap &J_in, const tendon_settings &st) {
    const int n = int(A_in.cols()), d = int(J_in.rows());
    const int ea = pow2_exponent(A_in), ej = pow2_exponent(J_in);
    const RowMat As = ldexp_m(A_in, -ea), Js = ldexp_m(J_in, -ej);
    const CMap A(As.data(), As.rows(), As.cols()), J(Js.data(), Js.rows(), Js.cols());
    tendon_isotropy_result out{0, 0.0, 1.0};
    if (d == n) {
        const Mat W = A.transpose() * A, G = J.transpose() * J;
        const double gg = G.norm();
        if (gg == 0.0) return out;  // the tip cannot move: no c, residual 1
        const double c2 = (W.array() * G.array()).sum() / (W.array() * W.array()).sum();
        out.c = std::sqrt(c2);
        out.residual = (c2 * W - G).norm() / gg;
    } else {
        const Mat S = velocity_ellipsoid(A, J, st).shape;
        const double ss = S.norm();
        if (ss == 0.0) return out;
        const double c2 = S.trace() / d;
        out.c = std::sqrt(c2);
        out.residual = (S - c2 * Mat::Identity(d, d)).norm() / ss;
    }
    out.c = std::ldexp(out.c, ej - ea);
    out.isotropic = out.residual <= st.isotropy_tol;
    return out;
}

void check_A_J(int m, int n, const double *A, int d, const double *J) {
    require_dims(m, n);
    require_ptr(A, "A");
    require_ptr(J, "J");
    require_task_dim(d, n);
    require_finite(A, m * n, "A", n);
    require_finite(J, d * n, "J", n);
}

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_velocity_ellipsoid(int m, int n, const double *A, int d, const double *J,
                                         const tendon_settings *settings, double *radii,
                                         double *axes, double *shape,
                                         tendon_ellipsoid_summary *summary, tendon_error *err) {
    return guard(err, [&] {
        check_A_J(m, n, A, d, J);
        const tendon_settings st = settings_or_default(settings);
        CMap Am(A, m, n), Jm(J, d, n);
        require_rank(Am, st.rank_tol);
        EllipsoidResult e = velocity_ellipsoid(Am, Jm, st);
        if (radii)
            for (int i = 0; i < d; ++i) radii[i] = e.radii[i];
        if (axes) MMap(axes, d, d) = e.axes;
        if (shape) MMap(shape, d, d) = e.shape;
        if (summary) *summary = tendon_ellipsoid_summary{e.rank, e.volume, e.condition};
    });
}

TENDON_API int tendon_isotropy(int m, int n, const double *A, int d, const double *J,
                               const tendon_settings *settings, tendon_isotropy_result *out,
                               tendon_error *err) {
    return guard(err, [&] {
        check_A_J(m, n, A, d, J);
        require_ptr(out, "out");
        const tendon_settings st = settings_or_default(settings);
        CMap Am(A, m, n), Jm(J, d, n);
        require_rank(Am, st.rank_tol);
        *out = isotropy(Am, Jm, st);
    });
}

}  // extern "C"
