// Velocity manipulability ellipsoid (eq. 8) and the isotropy condition
// c^2 A^T A = J^T J (eq. 10).
#include "ellipsoid.hpp"

#include "small_svd.hpp"
#include "rank.hpp"
#include "lanes.hpp"

namespace tendon {

namespace {

// Fingers (d <= 3 task directions, n <= 8 joints) run on raw fixed-capacity
// arrays (Small below): the batch maps then evaluate the ellipsoid without
// touching the heap. Both the single calls and the maps dispatch on (d, n)
// the same way, so a map's value is the single call's bit for bit; larger
// problems take the dynamic-size Kernel.
constexpr int kSmallD = 3, kSmallN = 8;

// pi^(d/2) / Gamma(d/2 + 1), the volume of the unit d-ball; d <= 3 from a
// table filled once by the same expression.
double ball_volume_formula(int d) { return std::pow(M_PI, d / 2.0) / std::tgamma(d / 2.0 + 1.0); }
const double kUnitBall[4] = {1.0, ball_volume_formula(1), ball_volume_formula(2), ball_volume_formula(3)};
inline double unit_ball_volume(int d) { return d <= 3 ? kUnitBall[d] : ball_volume_formula(d); }

// Rank (semi-axes above rank_tol times the largest), volume (the unit d-ball
// times |det T| from the closed forms, or times the SVD's semi-axes) and
// condition number from the radii of the problem scaled by 2^-k.
void rank_volume_condition(int d, const double *radii, bool closed, double absdet, int k, double rank_tol,
                           EllipsoidMeasures &out) {
    out.rank = 0;
    for (int i = 0; i < d; ++i)
        if (radii[i] > rank_tol * radii[0] && radii[0] > 0.0) ++out.rank;
    if (out.rank < d) {
        out.volume = 0.0;
        out.condition = std::numeric_limits<double>::infinity();
        return;
    }
    double prod = 1.0;
    for (int i = 0; i < d; ++i) prod *= radii[i];
    out.volume = Pow2(d * k)(unit_ball_volume(d) * (closed ? absdet : prod));
    out.condition = radii[0] / radii[d - 1];
}

// Jacobi SVD of the square T: singular values (descending) and right
// singular vectors; fixed-size (unrolled) for d = 2 and 3.
using SmallSq = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;  // no heap
// GCC 12 takes the fixed-size JacobiSVD's singular values for maybe
// uninitialised when this is inlined; its constructor computes all of them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <int D>
void fixed_svd(const SmallSq &T, double *sv, SmallSq &V) {
    const Eigen::Matrix<double, D, D> Tf = T;
    Eigen::JacobiSVD<Eigen::Matrix<double, D, D>, Eigen::NoQRPreconditioner> svd(Tf, Eigen::ComputeFullV);
    for (int i = 0; i < D; ++i) sv[i] = svd.singularValues()[i];
    V = svd.matrixV();
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// M = Js R^-1 (d x n, row-major) by forward substitution on R^T M^T = Js^T;
// on either lane type of lanes.hpp.
template <class V>
void unit_image_small(const EllipsoidDesign &D, const V *Js, int d, int n, V *M) {
    for (int r = 0; r < d; ++r)
        for (int i = 0; i < n; ++i) {
            V x = Js[r * n + i];
            for (int j = 0; j < i; ++j) x -= D.R(j, i) * M[r * n + j];
            M[r * n + i] = x * D.R_inv_diag[i];
        }
}

// c^2 A^T A = J^T J (d = n, on Js = J / 2^ej) as c and the Frobenius residual
// relative to the right side; on either lane type. False where J^T J = 0 on
// a lane (the tip cannot move: no c).
template <class V>
bool square_isotropy(const EllipsoidDesign &D, const V *Js, int n, V &c, V &residual) {
    V G[kSmallN * kSmallN], gg = splat<V>(0.0), wg = splat<V>(0.0);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            V g = splat<V>(0.0);
            for (int r = 0; r < n; ++r) g += Js[r * n + a] * Js[r * n + b];
            G[a * n + b] = g;
            gg += g * g;
            wg += D.W(a, b) * g;
        }
    if (!all_lanes(gg != 0.0)) return false;
    const V c2 = wg / D.ww;
    V rr = splat<V>(0.0);
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const V e = c2 * D.W(a, b) - G[a * n + b];
            rr += e * e;
        }
    c = lane_sqrt(c2);
    residual = lane_sqrt(rr) / lane_sqrt(gg);
    return true;
}

// The fingers of the maps (d <= 3, n <= 8) on raw row-major arrays; DD,
// NN > 0 fix d and n at compile time (unrolled loops), 0 takes them at run
// time. A wide M^T is brought to a square triangular factor by Givens
// rotations; the singular values come from small_singular_values (small_svd.hpp)
// and the Jacobi SVD only where that declines or the full result needs the
// axes.
template <int DD, int NN>
struct Small {
    static constexpr int CD = kSmallD, CN = kSmallN;

    // A square d x d (row-major) T with M^T = Q T: M^T itself for d = n, else
    // the R factor by Givens rotations, or Eigen's Householder QR where a
    // rotation's norm leaves the safe range.
    static void square_factor(const double *M, int d, int n, double *T) {
        double W[CN * CD];
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < d; ++c) W[r * d + c] = M[c * n + r];
        if (n == d || givens_triangularize(n, d, W)) {
            std::copy(W, W + d * d, T);
            return;
        }
        Mat Mt(n, d);
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < d; ++c) Mt(r, c) = M[c * n + r];
        const Eigen::HouseholderQR<Mat> qr(Mt);
        for (int r = 0; r < d; ++r)
            for (int c = 0; c < d; ++c) T[r * d + c] = c >= r ? qr.matrixQR()(r, c) : 0.0;
    }

    static void ellipsoid(const double *M, int k, const tendon_settings &st, EllipsoidMeasures &out,
                          EllipsoidResult *full, int d_rt, int n_rt) {
        const int d = DD > 0 ? DD : d_rt, n = NN > 0 ? NN : n_rt;
        double T[CD * CD], radii[CD], absdet = 0.0;
        square_factor(M, d, n, T);
        const bool closed = small_singular_values(d, T, st.rank_tol, radii, absdet);
        SmallSq V;
        if (!closed || full) {
            SmallSq Tm(d, d);
            for (int r = 0; r < d; ++r)
                for (int c = 0; c < d; ++c) Tm(r, c) = T[r * d + c];
            double sv[CD];
            if (d == 3) fixed_svd<3>(Tm, sv, V);
            else if (d == 2) fixed_svd<2>(Tm, sv, V);
            else fixed_svd<1>(Tm, sv, V);
            if (!closed) std::copy(sv, sv + d, radii);
        }
        rank_volume_condition(d, radii, closed, absdet, k, st.rank_tol, out);
        if (full) fill_full(M, d, n, k, radii, V, out, *full);
    }

    static void fill_full(const double *M, int d, int n, int k, const double *radii, const SmallSq &V,
                          const EllipsoidMeasures &out, EllipsoidResult &full) {
        const Pow2 up(k), up2(2 * k);
        full.radii.resize(d);
        for (int i = 0; i < d; ++i) full.radii[i] = up(radii[i]);
        full.axes = V;
        full.shape.resize(d, d);
        for (int a = 0; a < d; ++a)
            for (int b = 0; b < d; ++b) {
                double s = 0.0;
                for (int j = 0; j < n; ++j) s += M[a * n + j] * M[b * n + j];
                full.shape(a, b) = up2(s);
            }
        full.rank = out.rank;
        full.volume = out.volume;
        full.condition = out.condition;
    }

    // c^2 A^T A = J^T J (d = n, on Js = J / 2^ej) or J (A^T A)^-1 J^T = c^2 I
    // (d < n, S = M M^T), as the Frobenius residual relative to the right side.
    static void isotropy(const EllipsoidDesign &D, const double *Js, const double *M, int d, int n,
                         EllipsoidMeasures &out) {
        out.c = 0.0;
        out.residual = 1.0;
        if (d == n) {
            double c, residual;
            if (square_isotropy(D, Js, n, c, residual)) {
                out.c = c;
                out.residual = residual;
            }
            return;
        }
        double S[CD * CD], ss = 0.0, tr = 0.0;
        for (int a = 0; a < d; ++a)
            for (int b = 0; b < d; ++b) {
                double v = 0.0;
                for (int j = 0; j < n; ++j) v += M[a * n + j] * M[b * n + j];
                S[a * d + b] = v;
                ss += v * v;
            }
        for (int a = 0; a < d; ++a) tr += S[a * d + a];
        if (ss == 0.0) return;
        const double c2 = tr / d;
        double rr = 0.0;
        for (int a = 0; a < d; ++a)
            for (int b = 0; b < d; ++b) {
                const double e = S[a * d + b] - (a == b ? c2 : 0.0);
                rr += e * e;
            }
        out.c = std::sqrt(c2);
        out.residual = std::sqrt(rr) / std::sqrt(ss);
    }

    static EllipsoidMeasures run(const EllipsoidDesign &D, const double *J, int d_rt, int n_rt,
                                 const tendon_settings &st, bool want_ellipsoid, bool want_isotropy,
                                 EllipsoidResult *full) {
        const int d = DD > 0 ? DD : d_rt, n = NN > 0 ? NN : n_rt;
        double Js[CD * CN], M[CD * CN];
        const int ej = scale_to_unit(J, d * n, Js), k = ej - D.ea;
        // c^2 A^T A = J^T J (d = n) needs no R: A may then have m < n rows.
        const bool need_M = want_ellipsoid || full || (want_isotropy && d < n);
        if (need_M && D.R.rows() != n)
            fail(TENDON_E_RANK_DEFICIENT,
                 format("structure matrix A has %d rows, fewer than n = %d: its rank is below n",
                        int(D.R.rows()) == 0 ? D.m : int(D.R.rows()), n));
        if (need_M) unit_image_small(D, Js, d, n, M);
        EllipsoidMeasures out;
        if (want_ellipsoid || full) ellipsoid(M, k, st, out, full, d, n);
        if (want_isotropy) {
            isotropy(D, Js, M, d, n, out);
            out.c = Pow2(ej - D.ea)(out.c);
            out.isotropic = out.residual <= st.isotropy_tol;
        }
        return out;
    }
};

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

    // Singular values (descending) and right singular vectors of the square T.
    static void square_svd(const MatDD &T, VecD &sv, MatDD &V) {
        Eigen::JacobiSVD<MatDD, Eigen::NoQRPreconditioner> svd(T, Eigen::ComputeFullV);
        sv = svd.singularValues();
        V = svd.matrixV();
    }

    // The semi-axes are the singular values of M (d x n), those of the d x d
    // T in M^T = Q T (Householder QR), a square SVD without preconditioning:
    // M = V_T S (Q U_T)^T, so M's left singular vectors are T's right ones.
    // (Here n > 8, or d > 3.) For d <= 3 the singular values come without
    // iteration (small_singular_values, small_svd.hpp) and the volume from
    // |det T|; the Jacobi SVD decides where that declines and gives the axes.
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
        double Tr[9];  // row-major copy of T for the closed forms (d <= 3)
        if (d <= 3)
            for (int r = 0; r < d; ++r)
                for (int c = 0; c < d; ++c) Tr[r * d + c] = T(r, c);
        VecD radii(d);  // of the scaled problem
        double absdet = 0.0;
        const bool closed = d <= 3 && small_singular_values(d, Tr, st.rank_tol, radii.data(), absdet);
        MatDD V(d, d);
        if (!closed || full) {
            VecD sv(d);
            square_svd(T, sv, V);
            if (!closed) radii = sv;
        }
        rank_volume_condition(d, radii.data(), closed, absdet, k, st.rank_tol, out);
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
    const int d = int(J.rows()), n = int(J.cols());
    const double *Jp = J.data();
    if (d <= kSmallD && n <= kSmallN) {
        const bool e = want_ellipsoid, i = want_isotropy;
        if (d == 3 && n == 3) return Small<3, 3>::run(D, Jp, d, n, st, e, i, full);
        if (d == 3 && n == 4) return Small<3, 4>::run(D, Jp, d, n, st, e, i, full);
        if (d == 2 && n == 2) return Small<2, 2>::run(D, Jp, d, n, st, e, i, full);
        if (d == 2 && n == 3) return Small<2, 3>::run(D, Jp, d, n, st, e, i, full);
        return Small<0, 0>::run(D, Jp, d, n, st, e, i, full);
    }
    return Kernel<Eigen::Dynamic, Eigen::Dynamic>::run(D, J, st, want_ellipsoid, want_isotropy, full);
}

// ellipsoid_measures of two 3 x 3 Jacobians (d = n = 3) side by side on
// the lanes of a Pair, running Small<3, 3>::run's operations: false (nothing
// written) where either leaves the closed forms or J^T J = 0, or the
// ellipsoid lacks its R; ellipsoid_measures_pair then takes the single calls.
#if TENDON_HAVE_PAIR
bool square3_pair(const EllipsoidDesign &D, const double *const J[2], const tendon_settings &st,
                  bool want_ellipsoid, bool want_isotropy, EllipsoidMeasures *out) {
    if (want_ellipsoid && D.R.rows() != 3) return false;
    double Js[2][9];
    const int ej[2] = {scale_to_unit(J[0], 9, Js[0]), scale_to_unit(J[1], 9, Js[1])};
    const Pair zero = splat<Pair>(0.0);
    Pair P[9], radii[3] = {zero, zero, zero}, absdet = zero, c = zero, residual = zero;
    for (int e = 0; e < 9; ++e) P[e] = pair_of(Js[0][e], Js[1][e]);
    if (want_ellipsoid) {
        Pair M[9], T[9];  // T = M^T, the square factor of M^T for d = n
        unit_image_small(D, P, 3, 3, M);
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 3; ++col) T[r * 3 + col] = M[col * 3 + r];
        if (!small_singular_values3(T, st.rank_tol, radii, absdet)) return false;
    }
    if (want_isotropy && !square_isotropy(D, P, 3, c, residual)) return false;
    for (int l = 0; l < 2; ++l) {
        EllipsoidMeasures &o = out[l];
        o = EllipsoidMeasures{};
        if (want_ellipsoid) {
            const double r[3] = {radii[0][l], radii[1][l], radii[2][l]};
            rank_volume_condition(3, r, true, absdet[l], ej[l] - D.ea, st.rank_tol, o);
        }
        if (want_isotropy) {
            o.c = Pow2(ej[l] - D.ea)(c[l]);
            o.residual = residual[l];
            o.isotropic = o.residual <= st.isotropy_tol;
        }
    }
    return true;
}
#endif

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
        D.R_inv_diag = D.R.diagonal().cwiseInverse();
    }
    D.W = As.transpose() * As;
    D.ww = (D.W.array() * D.W.array()).sum();
    return D;
}

EllipsoidMeasures ellipsoid_measures(const EllipsoidDesign &D, const CMap &J, const tendon_settings &st,
                                     bool want_ellipsoid, bool want_isotropy) {
    return dispatch(D, J, st, want_ellipsoid, want_isotropy, nullptr);
}

void ellipsoid_measures_pair(const EllipsoidDesign &D, const CMap &J0, const CMap &J1,
                             const tendon_settings &st, bool want_ellipsoid, bool want_isotropy,
                             EllipsoidMeasures *out) {
#if TENDON_HAVE_PAIR
    const double *J[2] = {J0.data(), J1.data()};
    if (J0.rows() == 3 && J0.cols() == 3 && square3_pair(D, J, st, want_ellipsoid, want_isotropy, out))
        return;
#endif
    out[0] = ellipsoid_measures(D, J0, st, want_ellipsoid, want_isotropy);
    out[1] = ellipsoid_measures(D, J1, st, want_ellipsoid, want_isotropy);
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
