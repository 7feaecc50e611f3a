// Velocity manipulability ellipsoid (eq. 8) and the isotropy condition
// c^2 A^T A = J^T J (eq. 10).
#include "ellipsoid.hpp"

namespace tendon {

namespace {

// Fingers (d <= 3 task directions, n <= 8 joints) run on fixed-capacity
// matrices: the batch maps then evaluate the ellipsoid without touching the
// heap. Both the single calls and the maps dispatch on (d, n) the same way,
// so a map's value is the single call's bit for bit.
constexpr int kSmallD = 3, kSmallN = 8;

template <int MD, int MN>
struct Kernel {
    using MatDN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MD, MN>;
    using MatND = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MN, MD>;
    using MatDD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MD, MD>;
    using MatNN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, MN, MN>;
    using VecD = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MD, 1>;

    // M = J R^-1 of the scaled problem, by forward substitution on
    // R^T M^T = J^T (R upper triangular, invertible as A has rank n).
    static MatDN unit_image(const EllipsoidDesign &D, const CMap &J, const Pow2 &down) {
        const int d = int(J.rows()), n = int(J.cols());
        MatDN M(d, n);
        for (int r = 0; r < d; ++r)
            for (int i = 0; i < n; ++i) {
                double x = down(J(r, i));
                for (int j = 0; j < i; ++j) x -= D.R(j, i) * M(r, j);
                M(r, i) = x / D.R(i, i);
            }
        return M;
    }

    // Singular values (descending) and right singular vectors of the square
    // T; fixed-size (unrolled) for d = 2 and 3.
    template <int D>
    static void fixed_svd(const MatDD &T, VecD &sv, MatDD &V) {
        const Eigen::Matrix<double, D, D> Tf = T;
        Eigen::JacobiSVD<Eigen::Matrix<double, D, D>, Eigen::NoQRPreconditioner> svd(Tf, Eigen::ComputeFullV);
        sv = svd.singularValues();
        V = svd.matrixV();
    }
    static void square_svd(const MatDD &T, VecD &sv, MatDD &V) {
        if (MD != Eigen::Dynamic && T.rows() == 3) return fixed_svd<3>(T, sv, V);
        if (MD != Eigen::Dynamic && T.rows() == 2) return fixed_svd<2>(T, sv, V);
        Eigen::JacobiSVD<MatDD, Eigen::NoQRPreconditioner> svd(T, Eigen::ComputeFullV);
        sv = svd.singularValues();
        V = svd.matrixV();
    }

    // The semi-axes are the singular values of M (d x n), those of the d x d
    // T in M^T = Q T (Householder QR), a square SVD without preconditioning:
    // M = V_T S (Q U_T)^T, so M's left singular vectors are T's right ones.
    static void ellipsoid(const MatDN &M, int k, const tendon_settings &st, EllipsoidMeasures &out,
                          EllipsoidResult *full) {
        const int d = int(M.rows());
        MatDD T(d, d);
        if (M.cols() == d) {  // M^T = I T already
            T = M.transpose();
        } else {
            const Eigen::HouseholderQR<MatND> qr(M.transpose());
            T = qr.matrixQR().topRows(d).template triangularView<Eigen::Upper>();
        }
        VecD radii(d);  // of the scaled problem
        MatDD V(d, d);
        square_svd(T, radii, V);
        out.rank = 0;
        for (int i = 0; i < d; ++i)
            if (radii[i] > st.rank_tol * radii[0] && radii[0] > 0.0) ++out.rank;
        if (out.rank < d) {
            out.volume = 0.0;
            out.condition = std::numeric_limits<double>::infinity();
        } else {
            // Volume of the unit d-ball, pi^(d/2) / Gamma(d/2 + 1), times the semi-axes.
            out.volume = std::ldexp(std::pow(M_PI, d / 2.0) / std::tgamma(d / 2.0 + 1.0) * radii.prod(), d * k);
            out.condition = radii[0] / radii[d - 1];
        }
        if (!full) return;
        full->radii = Vec(radii).unaryExpr(Pow2(k));
        full->axes = V;
        full->shape = Mat(M * M.transpose()).unaryExpr(Pow2(2 * k));
        full->rank = out.rank;
        full->volume = out.volume;
        full->condition = out.condition;
    }

    // c^2 A^T A = J^T J (d = n) or J (A^T A)^-1 J^T = c^2 I (d < n), on the
    // scaled problem: the residual does not change, c scales by 2^(ej - ea).
    static void isotropy(const EllipsoidDesign &D, const CMap &J, const MatDN &M, const Pow2 &down,
                         EllipsoidMeasures &out) {
        const int d = int(J.rows()), n = int(J.cols());
        out.c = 0.0;
        out.residual = 1.0;
        if (d == n) {
            MatDN Js(d, n);
            for (int r = 0; r < d; ++r)
                for (int c = 0; c < n; ++c) Js(r, c) = down(J(r, c));
            const MatNN G = Js.transpose() * Js;
            const double gg = G.norm();
            if (gg == 0.0) return;  // the tip cannot move: no c, residual 1
            const double c2 = (D.W.array() * G.array()).sum() / D.ww;
            out.c = std::sqrt(c2);
            out.residual = (c2 * D.W - G).norm() / gg;
        } else {
            const MatDD S = M * M.transpose();
            const double ss = S.norm();
            if (ss == 0.0) return;
            const double c2 = S.trace() / d;
            out.c = std::sqrt(c2);
            out.residual = (S - c2 * MatDD::Identity(d, d)).norm() / ss;
        }
    }

    static EllipsoidMeasures run(const EllipsoidDesign &D, const CMap &J, const tendon_settings &st,
                                 bool want_ellipsoid, bool want_isotropy, EllipsoidResult *full) {
        const int ej = pow2_exponent(J), k = ej - D.ea;
        const Pow2 down(-ej);
        // c^2 A^T A = J^T J (d = n) needs no R: A may then have m < n rows.
        const bool need_M = want_ellipsoid || full || (want_isotropy && J.rows() < J.cols());
        if (need_M && D.R.rows() != J.cols())
            fail(TENDON_E_RANK_DEFICIENT,
                 format("structure matrix A has %d rows, fewer than n = %d: its rank is below n",
                        int(D.R.rows()) == 0 ? D.m : int(D.R.rows()), int(J.cols())));
        const MatDN M = need_M ? unit_image(D, J, down) : MatDN(0, 0);
        EllipsoidMeasures out;
        if (want_ellipsoid || full) ellipsoid(M, k, st, out, full);
        if (want_isotropy) {
            isotropy(D, J, M, down, out);
            out.c = std::ldexp(out.c, ej - D.ea);
            out.isotropic = out.residual <= st.isotropy_tol;
        }
        return out;
    }
};

EllipsoidMeasures dispatch(const EllipsoidDesign &D, const CMap &J, const tendon_settings &st,
                           bool want_ellipsoid, bool want_isotropy, EllipsoidResult *full) {
    if (J.rows() <= kSmallD && J.cols() <= kSmallN)
        return Kernel<kSmallD, kSmallN>::run(D, J, st, want_ellipsoid, want_isotropy, full);
    return Kernel<Eigen::Dynamic, Eigen::Dynamic>::run(D, J, st, want_ellipsoid, want_isotropy, full);
}

}  // namespace

// A is scaled by a power of two (exact) to unit size before its QR and A^T A:
// with entries of 1e300 (or 1e-300) A^T A overflows (underflows) and
// isotropy would return c = residual = NaN. Going through R (A = Q R) for the
// ellipsoid avoids forming A^T A there and squaring its condition number.
EllipsoidDesign ellipsoid_design(const CMap &A) {
    const int n = int(A.cols());
    EllipsoidDesign D;
    D.ea = pow2_exponent(A);
    D.m = int(A.rows());
    const Mat As = A.unaryExpr(Pow2(-D.ea));
    if (D.m >= n) {  // else A has rank < n and no n x n R (isotropy for d = n needs none)
        Eigen::HouseholderQR<Mat> qr{As};
        D.R = qr.matrixQR().topRows(n).triangularView<Eigen::Upper>();
    }
    D.W = As.transpose() * As;
    D.ww = (D.W.array() * D.W.array()).sum();
    return D;
}

EllipsoidMeasures ellipsoid_measures(const EllipsoidDesign &D, const CMap &J, const tendon_settings &st,
                                     bool want_ellipsoid, bool want_isotropy) {
    return dispatch(D, J, st, want_ellipsoid, want_isotropy, nullptr);
}

// Unit tendon-speed norm ||A qd|| <= 1 is ||R qd|| <= 1 with A = Q R, so the
// fingertip set is M = J R^-1 applied to the unit ball: its semi-axes are the
// singular values of M, its shape matrix S = M M^T = J (A^T A)^-1 J^T. A and J
// are scaled by powers of two to unit size and the results scaled back, so
// the only values that can leave the double range are the final
// radii/shape/volume themselves (as 0 or inf, never NaN); the rank is decided
// on the scaled radii.
EllipsoidResult velocity_ellipsoid(const CMap &A, const CMap &J, const tendon_settings &st) {
    EllipsoidResult e;
    dispatch(ellipsoid_design(A), J, st, true, false, &e);
    return e;
}

tendon_isotropy_result isotropy(const CMap &A, const CMap &J, const tendon_settings &st) {
    const EllipsoidMeasures e = dispatch(ellipsoid_design(A), J, st, false, true, nullptr);
    return tendon_isotropy_result{e.isotropic, e.c, e.residual};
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
