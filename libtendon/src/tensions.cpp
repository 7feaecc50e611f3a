// A vertex's tensions (tensions.hpp): the generators the face of Z fixes at a
// bound, the rest the best basic solution within the limits.
#include "tensions.hpp"

#include "rank.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

namespace tendon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Best basic solution t_R of sum_{i in R} a_i t_i = res within the limits: a
// set S of rank(A_R) rows solved by least squares, the others of R at a bound.
// Returns the violation (box violation / tension scale + residual / torque
// scale); t holds the solution on R.
double basic_tensions(const CMap &A, const std::vector<int> &R, const Vec &lo, const Vec &hi,
                      const Vec &res, double tscale, double zscale, const tendon_settings &st,
                      Vec &t) {
    const int n = int(A.cols()), q = int(R.size());
    Mat AR(n, q);
    for (int a = 0; a < q; ++a) AR.col(a) = A.row(R[a]).transpose();
    const int rho = q ? numerical_rank(AR, st.rank_tol) : 0;
    if (binomial(q, rho) * std::ldexp(1.0, q - rho) > st.max_combinations)
        fail(TENDON_E_TOO_LARGE, "force polytope: tension bases exceed settings.max_combinations");
    double best = kInf;
    Vec cand(t.size());
    std::vector<int> S(rho), rest;
    for (int a = 0; a < rho; ++a) S[a] = a;
    do {
        Mat M(n, rho);
        for (int a = 0; a < rho; ++a) M.col(a) = AR.col(S[a]);
        Eigen::ColPivHouseholderQR<Mat> qr;
        if (rho) {
            qr.compute(M);
            if (qr.rank() < rho) continue;
        }
        rest.clear();
        for (int a = 0; a < q; ++a)
            if (!std::binary_search(S.begin(), S.end(), a)) rest.push_back(a);
        for (unsigned long s = 0; s < (1ul << rest.size()); ++s) {
            Vec rhs = res;
            for (size_t j = 0; j < rest.size(); ++j) {
                const int i = R[rest[j]];
                cand[i] = (s >> j & 1ul) ? hi[i] : lo[i];
                rhs -= A.row(i).transpose() * cand[i];
            }
            Vec tS = rho ? Vec(qr.solve(rhs)) : Vec();
            double viol = rho ? (M * tS - rhs).cwiseAbs().maxCoeff() / zscale
                              : rhs.cwiseAbs().maxCoeff() / zscale;
            for (int a = 0; a < rho; ++a) {
                const int i = R[S[a]];
                cand[i] = tS[a];
                viol += std::max({0.0, lo[i] - tS[a], tS[a] - hi[i]}) / tscale;
            }
            if (viol < best) {
                best = viol;
                for (int i : R) t[i] = cand[i];
            }
            if (best <= 1e-14) return best;
        }
    } while (next_combination(S, q));
    return best;
}

}  // namespace

Vec vertex_tensions(const CMap &A, const Vec &lo, const Vec &hi, const ZonoH &Z, const Vec &tau,
                    const tendon_settings &st) {
    const int m = int(A.rows());
    const double tscale = hi.cwiseAbs().maxCoeff(), zscale = std::max(Z.scale, DBL_MIN);
    Vec w;
    tight_direction(Z, tau, st.vertex_tol * Z.scale, w);
    for (int attempt = 0; attempt < 2; ++attempt) {
        Vec t = lo;
        std::vector<int> R;
        Vec res = tau;
        for (int i = 0; i < m; ++i) {
            if (!(A.row(i).cwiseAbs().maxCoeff() > 0.0)) continue;
            if (attempt == 0 && fixes(A.row(i).dot(w), w.norm(), A.row(i).norm(), st.vertex_tol)) {
                t[i] = A.row(i).dot(w) > 0.0 ? hi[i] : lo[i];
                res -= A.row(i).transpose() * t[i];
            } else {
                R.push_back(i);
            }
        }
        if (basic_tensions(A, R, lo, hi, res, tscale, zscale, st, t) <= 1e-10) return t;
    }
    fail(TENDON_E_NUMERICAL, "force polytope: no tensions within the limits reproduce a vertex's torque");
}

void check_tensions(const CMap &A, const Vec &lo, const Vec &hi, const RowMat &T, RowMat &Ten,
                    double zscale) {
    for (int v = 0; v < Ten.rows(); ++v) {
        for (int i = 0; i < Ten.cols(); ++i) Ten(v, i) = std::min(hi[i], std::max(lo[i], Ten(v, i)));
        double res = 0.0;
        for (int c = 0; c < A.cols(); ++c) {
            double tau = 0.0;
            for (int i = 0; i < A.rows(); ++i) tau += A(i, c) * Ten(v, i);
            res = std::max(res, std::abs(tau - T(v, c)));
        }
        if (!(res <= 1e-9 * zscale))
            fail(TENDON_E_NUMERICAL,
                 format("force polytope: the tensions of vertex %d miss its torque by %g (scale %g)", v,
                        res, zscale));
    }
}

}  // namespace tendon
