// Structure matrix A (paper section 2): the validity conditions for full
// control with open-end tendons, and the tendon-velocity coordination relation.
#include "structure.hpp"

#include "rank.hpp"
#include "support.hpp"

#include <algorithm>
#include <sstream>

namespace tendon {

namespace {

// The largest-margin t when its vertices are too many to enumerate, by the
// simplex of the velocity polytopes (support.hpp) in (y, tau):
//   max tau  s.t.  0 <= N_i y - tau <= m + 1,  -m <= 1^T N y <= 1,  -1 <= tau <= 1,
// a bounded polytope containing 0 whose upper bounds never bind at tau > 0
// (there t = N y >= tau > 0 sums to 1, so every t_i <= 1). The verdict thus
// needs no enumeration; among ties it returns one optimal vertex, not their mean.
Vec tension_by_simplex(const Mat &N, const Vec &ones_N, const tendon_settings &st, double &tau) {
    const int m = int(N.rows()), k = int(N.cols());
    RowMat R = RowMat::Zero(m + 2, k + 1);
    Vec lo(m + 2), hi(m + 2);
    R.topLeftCorner(m, k) = N;
    R.col(k).head(m).setConstant(-1.0);
    lo.head(m).setZero();
    hi.head(m).setConstant(m + 1.0);
    R.row(m).head(k) = ones_N.transpose();
    lo[m] = -m;
    hi[m] = 1.0;
    R(m + 1, k) = 1.0;
    lo[m + 1] = -1.0;
    hi[m + 1] = 1.0;
    SupportOracle lp(CMap(R.data(), m + 2, k + 1), lo, hi, st.rank_tol);
    Vec c = Vec::Zero(k + 1), sol(k + 1);
    c[k] = 1.0;
    tau = lp.maximise(c.data(), sol.data());
    return N * sol.head(k);
}

}  // namespace

// Largest-margin strictly positive vector in the left null space of A.
//
// With N an orthonormal basis of {t : A^T t = 0} (k = m - rank columns), solve
//   max tau  s.t.  N y >= tau 1,  1^T N y = 1
// exactly: the feasible set is a pointed polyhedron (no lines), so the optimum
// sits at a vertex, where k of the m inequalities are tight together with the
// normalisation. Enumerating those k-subsets is exact for any m, unlike taking
// one singular vector and hoping it is positive. Among optimal vertices we
// return their mean (still optimal, and symmetric designs get symmetric t).
TensionResult positive_tension(const CMap &A, const tendon_settings &st) {
    const int m = int(A.rows());
    TensionResult res;
    // The rank is structure_rank's (A equilibrated by rows and columns): the
    // singular values of an A near the double range overflow to inf, and a
    // column of 1e308 beside entries of 1 puts the other columns below
    // rank_tol times sigma_max, so neither A nor A over one power of two
    // gives it. The null space is taken from A with its columns equilibrated
    // (see columns_equilibrated); for an A in range that is A over one power
    // of two, which changes no bit of U.
    // The null space's dimension k is that of the matrix whose U is taken: a
    // rank of another scaling (row equilibration can round entries into the
    // denormals and lose rank) would take a direction that is not null.
    Eigen::JacobiSVD<Mat> svd(columns_equilibrated(A, equilibrate(A)), Eigen::ComputeFullU);
    const Vec &sv = svd.singularValues();
    int r = 0;
    if (sv.size() && sv[0] > 0.0)
        for (int i = 0; i < sv.size(); ++i)
            if (sv[i] > st.rank_tol * sv[0]) ++r;
    const int k = m - r;
    if (k == 0) return res;
    const Mat N = svd.matrixU().rightCols(k);
    const Vec ones_N = N.transpose() * Vec::Ones(m);  // normalisation row 1^T N
    const double tol = st.vertex_tol / m;
    if (binomial(m, k) > st.max_combinations) {
        double tau = 0.0;
        const Vec x = tension_by_simplex(N, ones_N, st, tau);
        if (!(tau > tol) || !(x.minCoeff() > tol)) return res;
        res.exists = true;
        res.margin = m * x.minCoeff() / x.sum();
        res.t = x / x.minCoeff();
        return res;
    }

    std::vector<int> idx(k);
    for (int i = 0; i < k; ++i) idx[i] = i;
    Mat K(k + 1, k + 1);
    Vec rhs = Vec::Zero(k + 1);
    rhs[k] = 1.0;
    double best = -1.0;
    Vec sum = Vec::Zero(m);
    int count = 0;
    do {
        for (int a = 0; a < k; ++a) {
            K.row(a).head(k) = N.row(idx[a]);
            K(a, k) = -1.0;
        }
        K.row(k).head(k) = ones_N.transpose();
        K(k, k) = 0.0;
        Eigen::FullPivLU<Mat> lu(K);
        if (!lu.isInvertible()) continue;
        const Vec sol = lu.solve(rhs);
        const double tau = sol[k];
        const Vec x = N * sol.head(k);
        if ((x.array() - tau).minCoeff() < -tol) continue;  // not feasible
        if (tau > best + tol) {
            best = tau;
            sum = x;
            count = 1;
        } else if (tau > best - tol) {
            sum += x;
            ++count;
        }
    } while (next_combination(idx, m));

    if (count == 0 || best <= tol) return res;
    const Vec x = sum / count;
    res.exists = true;
    res.margin = m * x.minCoeff();  // min(t) / mean(t), as sum(x) = 1
    res.t = x / x.minCoeff();
    return res;
}

namespace {

struct Support {
    int first = -1, last = -1, count = 0;
};

Support support_of(const CMap &A, int i) {
    Support s;
    for (int j = 0; j < A.cols(); ++j) {
        if (A(i, j) != 0.0) {  // routing zeros are exact: no pulley there
            if (s.first < 0) s.first = j;
            s.last = j;
            ++s.count;
        }
    }
    return s;
}

// The commonest reason no positive tension vector exists, named for the
// designer: a joint that every tendon crossing it turns the same way (its
// column of A is single-signed), so (A^T t)_j = 0 has no solution with t > 0.
std::string one_way_joint(const CMap &A) {
    for (int j = 0; j < A.cols(); ++j) {
        // At most six names: reason_text holds every reason in 512 characters.
        int pos = 0, neg = 0;
        std::string tendons;
        for (int i = 0; i < A.rows(); ++i) {
            if (A(i, j) == 0.0) continue;
            const int named = pos + neg;
            (A(i, j) > 0 ? pos : neg) += 1;
            if (named < 6) tendons += (named ? ", s" : "s") + std::to_string(i + 1);
        }
        if (pos + neg > 6) tendons += format(" and %d more", pos + neg - 6);
        if (pos + neg > 0 && (pos == 0 || neg == 0))
            return format("; every tendon crossing joint q%d (column A[:, %d]: %s) turns it the same way "
                          "(all %s): route one of them over the other side of that joint's pulley",
                          j + 1, j, tendons.c_str(), pos ? "positive" : "negative");
    }
    return "";
}

}  // namespace

StructureAnalysis analyze_structure(const CMap &A, const tendon_settings &st) {
    const int m = int(A.rows()), n = int(A.cols());
    StructureAnalysis out;
    std::ostringstream why;
    auto reason = [&](unsigned bit, const std::string &text) {
        out.reasons |= bit;
        why << text << '\n';
    };

    if (m < n + 1)
        reason(TENDON_REASON_TOO_FEW_TENDONS,
               format("m = %d tendons cannot fully control n = %d joints: open-end routing needs at "
                      "least n+1 = %d",
                      m, n, n + 1));
    out.rank = structure_rank(A, st.rank_tol);
    if (out.rank < n)
        reason(TENDON_REASON_RANK_DEFICIENT,
               format("rank(A) = %d < n = %d: tensions cannot produce every joint torque", out.rank, n));

    out.tension = positive_tension(A, st);
    if (!out.tension.exists)
        reason(TENDON_REASON_NO_POSITIVE_TENSION,
               "no strictly positive tension vector t with A^T t = 0: internal tension cannot keep "
               "every tendon taut" + one_way_joint(A));

    out.contiguous = true;
    std::vector<int> prefix_lengths;
    bool prefixes = true;
    for (int i = 0; i < m; ++i) {
        Support s = support_of(A, i);
        if (s.count == 0) {
            out.contiguous = false;
            prefixes = false;
            // Reasons are read by people: the paper's 1-based labels, with the row index.
            reason(TENDON_REASON_ZERO_TENDON, format("tendon s%d (row A[%d]) wraps no joint", i + 1, i));
            continue;
        }
        if (s.last - s.first + 1 != s.count) {
            out.contiguous = false;
            reason(TENDON_REASON_NONCONTIGUOUS,
                   format("tendon s%d (row A[%d]) wraps joints %d..%d (columns %d..%d) but skips %d "
                          "of them: a tendon must pass the joint axes in sequence",
                          i + 1, i, s.first + 1, s.last + 1, s.first, s.last,
                          s.last - s.first + 1 - s.count));
        }
        if (s.first != 0) prefixes = false;
        prefix_lengths.push_back(s.count);
    }

    // Pseudo-triangular (eq. 3): m = n+1 rows whose supports, suitably ordered,
    // are joints 0..i for i = 0..n-1, plus one more row over all joints.
    if (m == n + 1 && out.contiguous && prefixes) {
        std::sort(prefix_lengths.begin(), prefix_lengths.end());
        bool ok = true;
        for (int i = 0; i < n; ++i) ok = ok && prefix_lengths[i] == i + 1;
        out.pseudo_triangular = ok && prefix_lengths[n] == n;
    }
    out.controllable = out.reasons == 0;
    out.reason_text = why.str();
    return out;
}

std::vector<int> best_conditioned_subset(const CMap &A, const tendon_settings &st) {
    const int m = int(A.rows()), n = int(A.cols());
    if (binomial(m, n) > st.max_combinations)
        fail(TENDON_E_TOO_LARGE, format("choosing independent tendons among C(%d,%d) subsets exceeds "
                                        "settings.max_combinations = %g; pass them explicitly",
                                        m, n, st.max_combinations));
    std::vector<int> idx(n), best;
    for (int i = 0; i < n; ++i) idx[i] = i;
    double best_ratio = -1.0;
    Mat AI(n, n);
    do {
        for (int a = 0; a < n; ++a) AI.row(a) = A.row(idx[a]);
        Eigen::JacobiSVD<Mat> svd(AI);
        const Vec &s = svd.singularValues();
        const double ratio = s[0] > 0.0 ? s[n - 1] / s[0] : 0.0;
        // Strictly better by a relative margin, so ties keep the earliest set
        // (the paper's choice s1..sn for its examples).
        if (ratio > best_ratio * (1.0 + 1e-12) + 1e-300) {
            best_ratio = ratio;
            best = idx;
        }
    } while (next_combination(idx, m));
    return best;
}

Coordination coordination(const CMap &A, const int *independent, const tendon_settings &st) {
    const int m = int(A.rows()), n = int(A.cols());
    if (m < n)
        fail(TENDON_E_DIMENSION,
             format("coordination needs m >= n tendons, got m = %d for n = %d joints", m, n));
    Coordination c;
    if (independent) {
        std::vector<char> seen(m, 0);
        for (int a = 0; a < n; ++a) {
            const int i = independent[a];
            if (i < 0 || i >= m)
                fail(TENDON_E_INVALID_ARGUMENT,
                     format("independent[%d] = %d is not a tendon index in 0..%d", a, i, m - 1));
            if (seen[i])
                fail(TENDON_E_INVALID_ARGUMENT,
                     format("independent[%d] = %d repeats a tendon already chosen", a, i));
            seen[i] = 1;
            c.independent.push_back(i);
        }
    } else {
        c.independent = best_conditioned_subset(A, st);
    }
    std::vector<char> is_ind(m, 0);
    for (int i : c.independent) is_ind[i] = 1;
    for (int i = 0; i < m; ++i)
        if (!is_ind[i]) c.dependent.push_back(i);

    c.AI.resize(n, n);
    for (int a = 0; a < n; ++a) c.AI.row(a) = A.row(c.independent[a]);
    Eigen::JacobiSVD<Mat> svd(c.AI);
    const Vec &s = svd.singularValues();
    const double ratio = s[0] > 0.0 ? s[n - 1] / s[0] : 0.0;
    if (!(ratio > st.rank_tol)) {
        std::string list;
        for (int a = 0; a < n; ++a) list += format(a ? ", %d" : "%d", c.independent[a]);
        fail(independent ? TENDON_E_SINGULAR_SUBSET : TENDON_E_RANK_DEFICIENT,
             format("independent tendons {%s} give a singular %dx%d submatrix A_I "
                    "(sigma_min/sigma_max = %.3g): %s",
                    list.c_str(), n, n, ratio,
                    independent ? "choose tendons whose rows of A are linearly independent"
                                : "A has rank < n"));
    }
    // B = A_D A_I^-1 by solving A_I^T B^T = A_D^T: backward stable, so
    // B A_I reproduces A_D to rounding in |B| |A_I| even for a nearly
    // singular A_I (multiplying by the explicit inverse leaves errors of
    // cond(A_I) * eps * |A_D|, 1e-4 relative).
    Mat AD(m - n, n);
    for (int k = 0; k < m - n; ++k) AD.row(k) = A.row(c.dependent[k]);
    Eigen::PartialPivLU<Mat> lut(Mat(c.AI.transpose()));
    c.B = m > n ? Mat(lut.solve(Mat(AD.transpose())).transpose()) : Mat(0, n);
    if (!c.B.allFinite())  // e.g. A_I = [6.4e-310], A_D = [-16]: B = -2.5e310
        fail(TENDON_E_NUMERICAL,
             "coordination matrix B = A_D A_I^-1 exceeds the double range (A_I is nearly singular)");
    return c;
}

}  // namespace tendon

using namespace tendon;

extern "C" {

TENDON_API int tendon_structure_analyze(int m, int n, const double *A,
                                        const tendon_settings *settings, double *tension,
                                        tendon_structure_report *report, tendon_error *err) {
    return guard(err, [&] {
        require_dims(m, n);
        require_ptr(A, "A");
        require_ptr(report, "report");
        require_finite(A, m * n, "A", n);
        const tendon_settings st = settings_or_default(settings);
        CMap Am(A, m, n);
        StructureAnalysis s = analyze_structure(Am, st);
        std::memset(report, 0, sizeof *report);
        report->rank = s.rank;
        report->has_tension_vector = s.tension.exists;
        report->tension_margin = s.tension.margin;
        report->contiguous = s.contiguous;
        report->pseudo_triangular = s.pseudo_triangular;
        report->controllable = s.controllable;
        report->reasons = s.reasons;
        std::snprintf(report->reason_text, sizeof report->reason_text, "%s", s.reason_text.c_str());
        if (tension)
            for (int i = 0; i < m; ++i) tension[i] = s.tension.exists ? s.tension.t[i] : 0.0;
    });
}

TENDON_API int tendon_coordination(int m, int n, const double *A, const int *independent_in,
                                   const tendon_settings *settings, int *independent_out,
                                   int *dependent_out, double *B, tendon_error *err) {
    return guard(err, [&] {
        require_dims(m, n);
        require_ptr(A, "A");
        require_finite(A, m * n, "A", n);
        const tendon_settings st = settings_or_default(settings);
        CMap Am(A, m, n);
        Coordination c = coordination(Am, independent_in, st);
        if (independent_out) std::copy(c.independent.begin(), c.independent.end(), independent_out);
        if (dependent_out) std::copy(c.dependent.begin(), c.dependent.end(), dependent_out);
        if (B && m > n) MMap(B, m - n, n) = c.B;
    });
}

}  // extern "C"
