// Equivalence driver: runs a fixed stream of inputs through the C API and
// prints one line per case, "<case> <digest>", where the digest is a 64-bit
// FNV-1a hash of every output byte: statuses, messages, every double by its
// bit pattern, counts and incidences. tests/equivalence/run.sh builds this
// one source against two versions of the library and compares the lines, so
// any change of any output bit in any case shows as the first differing case.
//
//   equivalence [--cases N] [--corpus FILE...] [--dump CASE] [--slow SECONDS]
//
// Random cases are r0 .. r(N-1) (case k seeded with k alone, so one case can
// be re-run by itself); each corpus file is one case named by its path, its
// bytes decoded by the fuzz targets' decoder (tests/fuzz/fuzz_common.hpp).
// --dump CASE prints that case's outputs field by field instead of hashes.
#include "force_buffers.hpp"
#include "fuzz_common.hpp"

#include <chrono>
#include <cinttypes>
#include <fstream>
#include <iterator>
#include <random>
#include <string>

namespace {

// FNV-1a over the outputs; with a text sink, also every field as text.
struct Digest {
    uint64_t h = 1469598103934665603ull;
    FILE *text = nullptr;
    void bytes(const void *p, size_t count) {
        const unsigned char *b = static_cast<const unsigned char *>(p);
        for (size_t i = 0; i < count; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    void i(const char *name, long long v) {
        bytes(&v, sizeof v);
        if (text) std::fprintf(text, "%s %lld\n", name, v);
    }
    void d(const char *name, double v) {
        bytes(&v, sizeof v);
        if (text) std::fprintf(text, "%s %.17g\n", name, v);
    }
    void ds(const char *name, const double *v, long long count) {
        i(name, count);
        for (long long k = 0; k < count; ++k) d(name, v[k]);
    }
    void is(const char *name, const int *v, long long count) {
        i(name, count);
        for (long long k = 0; k < count; ++k) i(name, v[k]);
    }
    void status(const char *call, int rc, const tendon_error &err) {
        i(call, rc);
        bytes(err.message, std::strlen(err.message) + 1);
        if (text) std::fprintf(text, "%s message '%s'\n", call, err.message);
    }
};

// One problem: sizes, matrices and limits for every entry point.
struct Case {
    int m = 0, n = 0, d = 0;
    std::vector<double> A, J, s_lo, s_hi, t_lo, t_hi, weights;
    bool s_min_null = false, t_min_null = false, weights_null = false;
    std::vector<int> independent;
    bool explicit_set = false;
    int first_cap = 0;
    tendon_settings st{};
    // A kinematic model for the maps (model 0: no map in this case).
    int model = 0;
    std::vector<double> params, Q;
    int k = 0;
};

// Random cases: mostly well-posed, across square (d = n) and redundant
// (d < n) fingers, m = n + 1 and redundant tendon sets, with rank-deficient,
// near-singular and non-finite inputs mixed in at fixed rates.
class Random {
   public:
    explicit Random(uint64_t seed) : g_(seed) {}
    int range(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(g_); }
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g_); }
    bool chance(double p) { return uniform(0.0, 1.0) < p; }
    double entry() {
        if (chance(0.25)) return range(-3, 3);  // integer moment arms, exact zeros
        return uniform(-2.0, 2.0);
    }
    std::vector<double> matrix(int r, int c) {
        std::vector<double> M(size_t(r) * c);
        for (double &x : M) x = entry();
        if (r > 1 && chance(0.08)) {  // a duplicated or near-parallel row: (near) rank deficiency
            const int a = range(0, r - 1), b = (a + 1) % r;
            const double f = chance(0.5) ? 1.0 : 1.0 + uniform(-1.0, 1.0) * std::pow(10.0, -range(6, 15));
            for (int j = 0; j < c; ++j) M[size_t(b) * c + j] = f * M[size_t(a) * c + j];
        }
        if (chance(0.01)) M[size_t(range(0, r * c - 1))] = chance(0.5) ? NAN : HUGE_VAL;
        if (chance(0.02)) {  // far from unit scale: the power-of-two scalings
            const double s = std::ldexp(1.0, range(-600, 600)) * uniform(0.5, 1.0);
            for (double &x : M) x *= s;
        }
        return M;
    }

   private:
    std::mt19937_64 g_;
};

void sizes(Random &R, Case &c) {
    const int kind = R.range(0, 99);
    if (kind < 1) {  // many tendons, d <= 3: S_v by support queries (a low cap)
        c.n = R.range(4, 6);
        c.m = c.n + R.range(3, 5);
        c.d = R.range(2, 3);
        c.st.max_combinations = 2e3;
    } else {
        c.n = R.range(1, kind < 10 ? 5 : 4);
        c.m = c.n + (R.chance(0.5) ? 1 : R.range(1, kind < 10 ? 2 : 3));
        if (R.chance(0.02)) c.m = R.range(1, c.n);  // too few tendons
        c.d = R.chance(0.5) ? c.n : R.range(1, std::min(c.n, 3));
    }
}

void limits(Random &R, Case &c) {
    c.s_lo.resize(size_t(c.m));
    c.s_hi.resize(size_t(c.m));
    c.t_lo.resize(size_t(c.m));
    c.t_hi.resize(size_t(c.m));
    c.weights.resize(size_t(c.m));
    c.s_min_null = R.chance(0.3);
    c.t_min_null = R.chance(0.3);
    c.weights_null = R.chance(0.5);
    for (int i = 0; i < c.m; ++i) {
        c.s_hi[i] = R.chance(0.1) ? 0.0 : R.uniform(0.1, 3.0);
        c.s_lo[i] = c.s_min_null ? -c.s_hi[i] : (c.s_hi[i] == 0.0 ? -R.uniform(0.1, 3.0) : -R.uniform(0.0, 3.0));
        c.t_lo[i] = c.t_min_null ? 0.0 : (R.chance(0.5) ? 0.0 : R.uniform(0.0, 1.0));
        c.t_hi[i] = c.t_lo[i] + R.uniform(0.1, 5.0);
        c.weights[i] = R.uniform(0.2, 3.0);
    }
    if (R.chance(0.01)) c.s_lo[size_t(R.range(0, c.m - 1))] = 1.0;  // 0 outside an interval
    if (R.chance(0.01)) c.t_hi[size_t(R.range(0, c.m - 1))] = -1.0;  // t_max < t_min
}

void map_model(Random &R, Case &c) {
    c.model = R.range(1, 3);
    if (c.model == TENDON_MODEL_FINGER3) c.n = 3;
    c.d = c.model == TENDON_MODEL_PLANAR ? 2 : 3;
    if (c.model == TENDON_MODEL_PLANAR) {
        c.n = std::max(c.n, 2);
        c.params.assign(size_t(c.n), 0.0);
        for (double &l : c.params) l = R.uniform(0.5, 2.0);
    } else if (c.model == TENDON_MODEL_FINGER3) {
        c.params = {R.uniform(0.5, 2.0), R.uniform(0.5, 2.0), R.uniform(0.5, 2.0)};
    } else {
        c.n = std::max(c.n, 3);
        c.params.assign(size_t(c.n) * 4, 0.0);
        for (int j = 0; j < c.n; ++j) {
            c.params[size_t(j) * 4 + 0] = R.uniform(0.3, 1.5);
            c.params[size_t(j) * 4 + 1] = R.chance(0.5) ? 0.0 : R.uniform(-1.6, 1.6);
            c.params[size_t(j) * 4 + 2] = R.chance(0.7) ? 0.0 : R.uniform(-0.5, 0.5);
        }
    }
    c.m = std::max(c.m, c.n + 1);
    c.k = R.range(1, 8);
    c.Q.assign(size_t(c.k) * c.n, 0.0);
    for (double &q : c.Q) q = R.chance(0.1) ? 0.0 : R.uniform(-3.2, 3.2);  // q = 0: straight, singular
}

Case random_case(uint64_t seed) {
    Random R(seed * 0x9E3779B97F4A7C15ull + 12345);
    Case c;
    tendon_settings_default(&c.st);
    c.st.max_combinations = 2e5;
    sizes(R, c);
    if (R.chance(0.05)) map_model(R, c);
    c.A = R.matrix(c.m, c.n);
    c.J = R.matrix(c.d, c.n);
    limits(R, c);
    c.explicit_set = R.chance(0.2);
    c.independent.resize(size_t(c.n));
    for (int a = 0; a < c.n; ++a) c.independent[a] = R.range(0, c.m - 1);
    c.first_cap = R.chance(0.5) ? 0 : R.range(1, 64);
    if (R.chance(0.05)) c.st.rank_tol = std::pow(10.0, -R.range(3, 14));
    if (R.chance(0.05)) c.st.vertex_tol = std::pow(10.0, -R.range(6, 14));
    return c;
}

// A corpus file: the fuzz decoder's sizes, structured matrices, nasty
// doubles and settings (hostile ones included).
Case corpus_case(const std::vector<uint8_t> &bytes) {
    fuzz::Bytes in(bytes.data(), bytes.size());
    Case c;
    c.n = in.range(1, 4);
    c.m = in.range(1, 7);
    c.d = in.range(1, c.n);
    c.A = in.matrix(c.m, c.n);
    c.J = in.matrix(c.d, c.n);
    c.s_lo.resize(size_t(c.m));
    c.s_hi.resize(size_t(c.m));
    c.t_lo.resize(size_t(c.m));
    c.t_hi.resize(size_t(c.m));
    c.weights.resize(size_t(c.m));
    c.s_min_null = in.flag();
    c.t_min_null = in.flag();
    c.weights_null = in.flag();
    for (int i = 0; i < c.m; ++i) {
        c.s_hi[i] = in.flag() ? in.value() : in.range(1, 8) / 2.0;
        c.s_lo[i] = c.s_min_null ? -c.s_hi[i] : (in.flag() ? in.value() : -in.range(1, 8) / 2.0);
        c.t_lo[i] = in.flag() ? in.value() : in.range(0, 4) / 2.0;
        c.t_hi[i] = in.flag() ? in.value() : c.t_lo[i] + in.range(1, 16) / 2.0;
        c.weights[i] = in.flag() ? in.value() : in.range(1, 8) / 2.0;
    }
    bool hostile = false;
    c.st = fuzz::settings(in, &hostile);
    c.explicit_set = in.flag();
    c.independent.resize(size_t(c.n));
    for (int a = 0; a < c.n; ++a) c.independent[a] = in.range(-1, c.m);
    c.first_cap = in.range(0, 40);
    if (in.flag()) {
        c.model = in.range(1, 3);
        c.n = c.model == TENDON_MODEL_FINGER3 ? 3 : c.n;
        c.d = c.model == TENDON_MODEL_PLANAR ? 2 : 3;
        c.params.resize(size_t(c.model == TENDON_MODEL_DH ? 4 * c.n : c.model == TENDON_MODEL_FINGER3 ? 3 : c.n));
        for (double &p : c.params) p = in.value();
        c.k = in.range(0, 6);
        c.Q.resize(size_t(c.k) * c.n);
        for (double &q : c.Q) q = in.value();
        c.A = in.matrix(c.m, c.n);  // A for the map's n
    }
    return c;
}

// The V- and H-representation of a polytope result (tendon_polytope or
// tendon_force_set), with m tensions per vertex for the force set.
template <class P>
void digest_faces(Digest &D, const P &p, const double *tensions, int m) {
    D.ds("vertices", p.vertices, (long long)p.n_vertices * p.dim);
    if (tensions) D.ds("tensions", tensions, (long long)p.n_vertices * m);
    D.ds("normals", p.normals, (long long)p.n_facets * p.dim);
    D.ds("offsets", p.offsets, p.n_facets);
    D.is("facet_start", p.facet_start, p.n_facets + 1);
    D.is("facet_vertices", p.facet_vertices, p.n_incidences);
}

// The polytope calls: the caller's capacity first, then (on
// TENDON_E_BUFFER_TOO_SMALL) exactly the counts asked for.
template <class F>
void digest_polytope(Digest &D, const char *name, int dim, int first_cap, F &&call) {
    tendon_test::PolytopeBuffers buf;
    tendon_error err{};
    tendon_test::call_polytope(
        call, dim, buf, err, first_cap, [&](int rc, const tendon_error &e) {
            D.status(name, rc, e);
            const tendon_polytope &p = buf.p;
            D.i("dim", p.dim);
            D.i("n_vertices", p.n_vertices);
            D.i("n_facets", p.n_facets);
            D.i("n_incidences", p.n_incidences);
            if (rc != TENDON_OK) return;
            D.i("affine_dim", p.affine_dim);
            D.i("flat", p.flat);
            D.d("inscribed_radius", p.inscribed_radius);
            D.d("max_speed", p.max_speed);
            digest_faces(D, p, nullptr, 0);
        });
}

void digest_force_set(Digest &D, const tendon_force_set &p) {
    D.i("dim", p.dim);
    D.i("n_vertices", p.n_vertices);
    D.i("n_facets", p.n_facets);
    D.i("n_incidences", p.n_incidences);
    D.i("affine_dim", p.affine_dim);
    D.i("flat", p.flat);
    D.i("bounded", p.bounded);
    D.i("empty", p.empty);
    D.i("origin", p.origin);
    D.d("capacity_margin", p.capacity_margin);
    D.d("inscribed_radius", p.inscribed_radius);
    D.d("max_force", p.max_force);
}

void force_polytope(Digest &D, const Case &c) {
    const double *t_min = c.t_min_null ? nullptr : c.t_lo.data();
    tendon_test::ForceBuffers buf;
    buf.reserve(c.d, c.m, c.first_cap, c.first_cap, c.first_cap);
    tendon_error err{};
    int rc = tendon_force_polytope(c.m, c.n, c.A.data(), c.d, c.J.data(), t_min, c.t_hi.data(), &c.st,
                                   &buf.p, &err);
    D.status("tendon_force_polytope", rc, err);
    if (rc == TENDON_E_BUFFER_TOO_SMALL) {
        D.i("n_vertices", buf.p.n_vertices);
        D.i("n_facets", buf.p.n_facets);
        D.i("n_incidences", buf.p.n_incidences);
        if (buf.p.n_vertices < 0 || buf.p.n_vertices > 1000000 || buf.p.n_facets < 0 ||
            buf.p.n_facets > 1000000 || buf.p.n_incidences < 0 || buf.p.n_incidences > 100000000)
            return;
        buf.reserve(c.d, c.m, buf.p.n_vertices, buf.p.n_facets, buf.p.n_incidences);
        rc = tendon_force_polytope(c.m, c.n, c.A.data(), c.d, c.J.data(), t_min, c.t_hi.data(), &c.st,
                                   &buf.p, &err);
        D.status("tendon_force_polytope (again)", rc, err);
    }
    if (rc != TENDON_OK) return;
    const tendon_force_set &p = buf.p;
    digest_force_set(D, p);
    digest_faces(D, p, p.tensions, c.m);
}

void velocity_calls(Digest &D, const Case &c) {
    const double *s_min = c.s_min_null ? nullptr : c.s_lo.data();
    digest_polytope(D, "tendon_velocity_polytope", c.d, c.first_cap, [&](tendon_polytope *p, tendon_error *e) {
        return tendon_velocity_polytope(c.m, c.n, c.A.data(), c.d, c.J.data(), s_min, c.s_hi.data(), &c.st, p, e);
    });
    std::vector<int> used(size_t(c.n), -7);
    digest_polytope(D, "tendon_tendon_polytope", c.n, c.first_cap, [&](tendon_polytope *p, tendon_error *e) {
        return tendon_tendon_polytope(c.m, c.n, c.A.data(), s_min, c.s_hi.data(),
                                      c.explicit_set ? c.independent.data() : nullptr, &c.st, used.data(), p, e);
    });
    D.is("independent_out", used.data(), c.n);
    tendon_error err{};
    double va = -7.0;
    int flat = -7;
    const int rc = tendon_dexterous_velocity(c.m, c.n, c.A.data(), c.d, c.J.data(), s_min, c.s_hi.data(), &c.st,
                                             &va, &flat, &err);
    D.status("tendon_dexterous_velocity", rc, err);
    D.d("v_a", va);
    D.i("flat", flat);
}

void force_calls(Digest &D, const Case &c) {
    force_polytope(D, c);
    const double *t_min = c.t_min_null ? nullptr : c.t_lo.data();
    tendon_error err{};
    double fa = -7.0;
    int origin = -7;
    int rc = tendon_dexterous_force(c.m, c.n, c.A.data(), c.d, c.J.data(), t_min, c.t_hi.data(), &c.st, &fa,
                                    &origin, &err);
    D.status("tendon_dexterous_force", rc, err);
    D.d("f_a", fa);
    D.i("origin", origin);
}

void ellipsoid_calls(Digest &D, const Case &c) {
    const size_t dd = size_t(c.d) * c.d;
    std::vector<double> radii(size_t(c.d), -7.0), axes(dd, -7.0), shape(dd, -7.0);
    tendon_ellipsoid_summary s{-7, -7.0, -7.0};
    tendon_error err{};
    const auto ellipsoid = [&] {  // the outputs both ellipsoid calls write
        D.ds("radii", radii.data(), c.d);
        D.ds("axes", axes.data(), (long long)dd);
        D.ds("shape", shape.data(), (long long)dd);
        D.i("rank", s.rank);
        D.d("volume", s.volume);
        D.d("condition", s.condition);
    };
    int rc = tendon_velocity_ellipsoid(c.m, c.n, c.A.data(), c.d, c.J.data(), &c.st, radii.data(), axes.data(),
                                       shape.data(), &s, &err);
    D.status("tendon_velocity_ellipsoid", rc, err);
    ellipsoid();
    tendon_isotropy_result iso{-7, -7.0, -7.0};
    rc = tendon_isotropy(c.m, c.n, c.A.data(), c.d, c.J.data(), &c.st, &iso, &err);
    D.status("tendon_isotropy", rc, err);
    D.i("isotropic", iso.isotropic);
    D.d("c", iso.c);
    D.d("residual", iso.residual);
    s = {-7, -7.0, -7.0};
    rc = tendon_force_ellipsoid(c.m, c.n, c.A.data(), c.d, c.J.data(), c.weights_null ? nullptr : c.weights.data(),
                                &c.st, radii.data(), axes.data(), shape.data(), &s, &err);
    D.status("tendon_force_ellipsoid", rc, err);
    ellipsoid();
}

void structure_calls(Digest &D, const Case &c) {
    std::vector<double> t(size_t(c.m), -7.0);
    tendon_structure_report rep{};
    tendon_error err{};
    int rc = tendon_structure_analyze(c.m, c.n, c.A.data(), &c.st, t.data(), &rep, &err);
    D.status("tendon_structure_analyze", rc, err);
    D.ds("tension", t.data(), c.m);
    D.i("rank", rep.rank);
    D.i("has_tension_vector", rep.has_tension_vector);
    D.d("tension_margin", rep.tension_margin);
    D.i("contiguous", rep.contiguous);
    D.i("pseudo_triangular", rep.pseudo_triangular);
    D.i("controllable", rep.controllable);
    D.i("reasons", rep.reasons);
    D.bytes(rep.reason_text, std::strlen(rep.reason_text));
    const int dep = c.m > c.n ? c.m - c.n : 0;
    std::vector<int> ind(size_t(c.n), -7), dept(size_t(dep) + 1, -7);
    std::vector<double> B(size_t(dep) * c.n + 1, -7.0);
    rc = tendon_coordination(c.m, c.n, c.A.data(), c.explicit_set ? c.independent.data() : nullptr, &c.st,
                             ind.data(), dept.data(), B.data(), &err);
    D.status("tendon_coordination", rc, err);
    D.is("independent", ind.data(), c.n);
    D.is("dependent", dept.data(), dep);
    D.ds("B", B.data(), (long long)dep * c.n);
}

void map_calls(Digest &D, const Case &c) {
    const tendon_kinematics kin{c.model, c.n, c.params.data()};
    const size_t k = size_t(c.k) + 1;
    std::vector<double> va(k, -7.0), vol(k, -7.0), cond(k, -7.0), iso(k, -7.0), fa(k, -7.0);
    tendon_error err{};
    const double *s_min = c.s_min_null ? nullptr : c.s_lo.data();
    int rc = tendon_dexterity_map(&kin, c.m, c.A.data(), s_min, c.s_hi.data(), c.k, c.Q.data(), 1, &c.st,
                                  va.data(), vol.data(), cond.data(), iso.data(), &err);
    D.status("tendon_dexterity_map", rc, err);
    D.ds("v_a", va.data(), c.k);
    D.ds("volume", vol.data(), c.k);
    D.ds("condition", cond.data(), c.k);
    D.ds("isotropy_residual", iso.data(), c.k);
    rc = tendon_force_map(&kin, c.m, c.A.data(), c.t_min_null ? nullptr : c.t_lo.data(), c.t_hi.data(), c.k,
                          c.Q.data(), 1, &c.st, fa.data(), &err);
    D.status("tendon_force_map", rc, err);
    D.ds("f_a", fa.data(), c.k);
    // The same configurations one by one: J(q), then the polytope calls at it.
    std::vector<double> J(size_t(c.d) * c.n, 0.0);
    for (int i = 0; i < std::min(c.k, 2); ++i) {
        rc = tendon_jacobian(&kin, c.Q.data() + size_t(i) * c.n, J.data(), &err);
        D.status("tendon_jacobian", rc, err);
        if (rc != TENDON_OK) continue;
        D.ds("J", J.data(), (long long)J.size());
        Case at = c;
        at.J = J;
        velocity_calls(D, at);
        force_calls(D, at);
    }
}

uint64_t run_case(const Case &c, FILE *text) {
    Digest D;
    D.text = text;
    D.i("m", c.m);
    D.i("n", c.n);
    D.i("d", c.d);
    if (c.model) {
        D.i("model", c.model);
        map_calls(D, c);
        return D.h;
    }
    velocity_calls(D, c);
    force_calls(D, c);
    ellipsoid_calls(D, c);
    structure_calls(D, c);
    return D.h;
}

std::vector<uint8_t> read_bytes(const char *path) {
    std::ifstream f(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

}  // namespace

int main(int argc, char **argv) {
    long long cases = 100000;
    std::vector<const char *> corpus;
    const char *dump = nullptr;
    double slow = 0.0;  // --slow S: name the random cases that take over S seconds (stderr)
    for (int a = 1; a < argc; ++a) {
        if (!std::strcmp(argv[a], "--cases") && a + 1 < argc) {
            cases = std::atoll(argv[++a]);
        } else if (!std::strcmp(argv[a], "--slow") && a + 1 < argc) {
            slow = std::atof(argv[++a]);
        } else if (!std::strcmp(argv[a], "--dump") && a + 1 < argc) {
            dump = argv[++a];
        } else if (!std::strcmp(argv[a], "--corpus")) {
            while (a + 1 < argc && std::strncmp(argv[a + 1], "--", 2) != 0) corpus.push_back(argv[++a]);
        } else {
            std::fprintf(stderr, "usage: %s [--cases N] [--corpus FILE...] [--dump CASE]\n", argv[0]);
            return 2;
        }
    }
    for (const char *path : corpus) {
        const std::string name = std::string("corpus:") + path;
        if (dump && name != dump) continue;
        const uint64_t h = run_case(corpus_case(read_bytes(path)), dump ? stdout : nullptr);
        if (!dump) std::printf("%s %016" PRIx64 "\n", name.c_str(), h);
    }
    for (long long k = 0; k < cases; ++k) {
        const std::string name = "r" + std::to_string(k);
        if (dump && name != dump) continue;
        const auto t0 = std::chrono::steady_clock::now();
        const uint64_t h = run_case(random_case(uint64_t(k)), dump ? stdout : nullptr);
        if (!dump) std::printf("%s %016" PRIx64 "\n", name.c_str(), h);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (slow > 0.0 && s > slow) std::fprintf(stderr, "%s took %.3f s\n", name.c_str(), s);
    }
    return 0;
}
