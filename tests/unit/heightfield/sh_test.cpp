// Height-field GI math (shaders/shared/heightfield_sh.h, heightfield_tables.h) against independent quadrature:
// SH basis, NLP basis and the analytic projection of step functions, the NLP->SH matrix and operator, the SH
// triple products and the diffuse lobe.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "shared/heightfield.h"
#include "shared/heightfield_march.h"
#include "shared/heightfield_tables.h"
#include "tests/unit/heightfield/quadrature.h"

namespace {

using hftest::k_pi;

glm::vec3 sh_dir(double s, double phi) {
    const double c = std::sqrt(std::max(0.0, 1.0 - s * s));
    return glm::vec3(float(c * std::cos(phi)), float(c * std::sin(phi)), float(s));
}

// ∫ f(ω) dω over the sphere: Gauss–Legendre in s x uniform in φ (exact for polynomials of degree < 2n_s, < n_phi).
template <class F>
double sphere_integral(F f, int n_s = 32, int n_phi = 64, double s_min = -1.0) {
    std::vector<double> x, w;
    hftest::gauss_legendre(n_s, s_min, 1.0, x, w);
    double acc = 0.0;
    for (size_t i = 0; i < x.size(); ++i)
        for (int k = 0; k < n_phi; ++k) {
            const double phi = 2.0 * k_pi * (k + 0.5) / n_phi;
            acc += w[i] * (2.0 * k_pi / n_phi) * f(x[i], phi);
        }
    return acc;
}

double trig(int m, double phi) {
    if (m == 0) return 1.0;
    return m > 0 ? std::sqrt(2.0) * std::cos(m * phi) : std::sqrt(2.0) * std::sin(-m * phi);
}

TEST(HeightfieldSh, BasisIsOrthonormal) {
    for (int i = 0; i < 16; ++i)
        for (int j = i; j < 16; ++j) {
            const double v = sphere_integral([&](double s, double phi) {
                const shared::HfSh y = shared::hf_sh_eval(sh_dir(s, phi));
                return double(y.c[i]) * y.c[j];
            });
            EXPECT_NEAR(v, i == j ? 1.0 : 0.0, 2e-6) << i << "," << j;
        }
}

// Y_lm(s, φ) = E_l|m|(s) · T_m(φ), E_l|m|(s) = Y_l|m|(s, 0) / T_|m|(0): the separation the NLP->SH operator uses.
TEST(HeightfieldSh, BasisSeparatesIntoElevationAndAzimuth) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> us(-1.0, 1.0), up(0.0, 2.0 * k_pi);
    for (int trial = 0; trial < 200; ++trial) {
        const double s = us(rng), phi = up(rng);
        const shared::HfSh y = shared::hf_sh_eval(sh_dir(s, phi));
        const shared::HfSh y0 = shared::hf_sh_eval(sh_dir(s, 0.0));
        for (int l = 0; l < 4; ++l)
            for (int m = -l; m <= l; ++m) {
                const int am = std::abs(m);
                const double e = y0.c[l * l + l + am] / trig(am, 0.0);
                EXPECT_NEAR(y.c[l * l + l + m], e * trig(m, phi), 2e-6) << "l " << l << " m " << m;
            }
    }
}

TEST(HeightfieldSh, NlpBasisIsOrthonormalAndMatchesLegendre) {
    std::vector<double> x, w;
    hftest::gauss_legendre(32, -1.0, 1.0, x, w);
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
            double acc = 0.0;
            for (size_t i = 0; i < x.size(); ++i) {
                const shared::HfNlp p = shared::hf_nlp_basis(float(x[i]));
                acc += w[i] * p.c[a] * p.c[b];
                if (a == b) {
                    EXPECT_NEAR(p.c[a], hftest::nlp(a, x[i]), 2e-6);
                }
            }
            EXPECT_NEAR(acc, a == b ? 1.0 : 0.0, 2e-6);
        }
}

// ∫_a^b P̃_k = G_k(b) - G_k(a) (the analytic projection of a constant band).
TEST(HeightfieldSh, NlpAntiderivativeIntegratesTheBasis) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 100; ++trial) {
        double a = u(rng), b = u(rng);
        if (a > b) std::swap(a, b);
        std::vector<double> x, w;
        hftest::gauss_legendre(16, a, b, x, w);
        const shared::HfNlp ga = shared::hf_nlp_antiderivative(float(a)), gb = shared::hf_nlp_antiderivative(float(b));
        for (int k = 0; k < 6; ++k) {
            double q = 0.0;
            for (size_t i = 0; i < x.size(); ++i) q += w[i] * hftest::nlp(k, x[i]);
            EXPECT_NEAR(double(gb.c[k]) - ga.c[k], q, 2e-6) << "k " << k;
        }
    }
}

// The visibility step (1 above the horizon) and the casting set's piecewise-constant radiance, projected
// analytically, against quadrature of the same functions.
TEST(HeightfieldSh, NlpProjectionOfStepFunctionsMatchesQuadrature) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 2.0);
    for (int trial = 0; trial < 50; ++trial) {
        // Visibility above s0.
        const double s0 = u(rng);
        const shared::HfNlp v = shared::hf_nlp_visible_above(shared::hf_nlp_antiderivative(float(s0)));
        std::vector<double> x, w;
        hftest::gauss_legendre(24, s0, 1.0, x, w);
        for (int k = 0; k < 6; ++k) {
            double q = 0.0;
            for (size_t i = 0; i < x.size(); ++i) q += w[i] * hftest::nlp(k, x[i]);
            EXPECT_NEAR(v.c[k], q, 2e-6);
        }
        // A casting set: blocking sines s_i with radiances u_i; members are the running maxima.
        std::vector<double> s(8), rad(8);
        for (size_t i = 0; i < s.size(); ++i) {
            s[i] = u(rng);
            rad[i] = pos(rng);
        }
        shared::HfCast st = shared::hf_cast_begin();
        std::vector<std::pair<double, double>> bands;  // (upper end, radiance) of each band, from s = -1 up
        double run = -1.0;
        for (size_t i = 0; i < s.size(); ++i) {
            shared::hf_cast_step(st, float(s[i]), glm::vec3(float(rad[i])));
            if (s[i] > run) {
                bands.emplace_back(s[i], rad[i]);
                run = s[i];
            }
        }
        EXPECT_FLOAT_EQ(st.s_max, float(run));
        for (int k = 0; k < 6; ++k) {
            double q = 0.0, lo = -1.0;
            for (auto [hi, r] : bands) {
                hftest::gauss_legendre(16, lo, hi, x, w);
                for (size_t i = 0; i < x.size(); ++i) q += w[i] * r * hftest::nlp(k, x[i]);
                lo = hi;
            }
            EXPECT_NEAR(st.c.c[k].x, q, 2e-5) << "k " << k;
        }
    }
}

// The precomputed matrix A[(l,|m|)][k] = ∫ E_l|m| P̃_k ds, recomputed (θ substitution: smooth integrand).
TEST(HeightfieldSh, NlpToShMatrixMatchesQuadrature) {
    std::vector<double> x, w;
    hftest::gauss_legendre(96, 0.0, k_pi, x, w);
    for (int l = 0; l < 4; ++l)
        for (int am = 0; am <= l; ++am)
            for (int k = 0; k < 6; ++k) {
                double q = 0.0;
                for (size_t i = 0; i < x.size(); ++i) {
                    const double s = std::cos(x[i]);
                    const shared::HfSh y = shared::hf_sh_eval(sh_dir(s, 0.0));
                    q += w[i] * std::sin(x[i]) * (y.c[l * l + l + am] / trig(am, 0.0)) * hftest::nlp(k, s);
                }
                EXPECT_NEAR(shared::k_hf_nlp_to_sh[(l * (l + 1) / 2 + am) * 6 + k], q, 1e-6)
                    << "l " << l << " |m| " << am << " k " << k;
            }
}

// The NLP->SH operator (matrix + tent factors) against brute-force spherical quadrature of the tent-blended
// function it represents, for full swaths (m = 8, 32) and a restricted swath of 3 azimuths.
void check_operator(int m, double delta, double phi_first, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::array<double, 6>> c(static_cast<size_t>(m));
    for (auto& v : c)
        for (double& x : v) x = u(rng);
    shared::HfTrigNlp acc = shared::hf_trig_nlp_zero();
    for (int j = 0; j < m; ++j) {
        shared::HfNlp cj;
        for (int k = 0; k < 6; ++k) cj.c[k] = float(c[size_t(j)][size_t(k)]);
        shared::hf_trig_accumulate(acc, shared::hf_tent_factors(float(phi_first + j * delta), float(delta)), cj);
    }
    const shared::HfSh y = shared::hf_nlp_to_sh(acc);
    // Brute force: each tent's support [φ_j - Δ, φ_j + Δ] in two linear pieces, 12 Gauss points each; 48 in the
    // polar angle θ (s = cos θ, ds = sin θ dθ: the odd-|m| basis functions carry sin θ factors, smooth in θ).
    std::vector<double> xs, ws, xp, wp;
    hftest::gauss_legendre(48, 0.0, k_pi, xs, ws);
    for (size_t b = 0; b < xs.size(); ++b) {
        ws[b] *= std::sin(xs[b]);
        xs[b] = std::cos(xs[b]);
    }
    double ref[16] = {};
    for (int j = 0; j < m; ++j)
        for (int half = 0; half < 2; ++half) {
            const double phi_j = phi_first + j * delta;
            hftest::gauss_legendre(12, phi_j + (half - 1) * delta, phi_j + half * delta, xp, wp);
            for (size_t a = 0; a < xp.size(); ++a) {
                const double tent = 1.0 - std::abs(xp[a] - phi_j) / delta;
                for (size_t b = 0; b < xs.size(); ++b) {
                    double f = 0.0;
                    for (int k = 0; k < 6; ++k) f += c[size_t(j)][size_t(k)] * hftest::nlp(k, xs[b]);
                    const shared::HfSh yb = shared::hf_sh_eval(sh_dir(xs[b], xp[a]));
                    for (int i = 0; i < 16; ++i) ref[i] += wp[a] * ws[b] * tent * f * yb.c[i];
                }
            }
        }
    for (int i = 0; i < 16; ++i) EXPECT_NEAR(y.c[i], ref[i], 1e-4) << "m " << m << " coefficient " << i;
}

TEST(HeightfieldSh, NlpToShOperatorMatchesSphericalQuadrature) {
    check_operator(8, 2.0 * k_pi / 8, 0.0, 1);
    check_operator(32, 2.0 * k_pi / 32, 0.3, 2);
    check_operator(3, 0.25, 1.1, 3);  // restricted swath (key light)
}

TEST(HeightfieldSh, TentFactorsAreFourierCoefficients) {
    const double delta = 0.4, phi = 0.9;
    const shared::HfTrig z = shared::hf_tent_factors(float(phi), float(delta));
    std::vector<double> x, w;
    for (int m = -3; m <= 3; ++m) {
        double q = 0.0;
        for (int half = 0; half < 2; ++half) {
            hftest::gauss_legendre(16, phi + (half - 1) * delta, phi + half * delta, x, w);
            for (size_t i = 0; i < x.size(); ++i) q += w[i] * (1.0 - std::abs(x[i] - phi) / delta) * trig(m, x[i]);
        }
        EXPECT_NEAR(z.z[m + 3], q, 1e-6) << "m " << m;
    }
}

TEST(HeightfieldSh, TripleProductTableIsCompleteAndExact) {
    int present = 0;
    for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 16; ++j)
            for (int k = j; k < 16; ++k) {
                const double g = sphere_integral([&](double s, double phi) {
                    const shared::HfSh y = shared::hf_sh_eval(sh_dir(s, phi));
                    return double(y.c[i]) * y.c[j] * y.c[k];
                });
                double table = 0.0;
                for (uint32_t e = 0; e < shared::k_hf_gaunt_count; ++e) {
                    const uint32_t p = shared::k_hf_gaunt_index[e];
                    if (int(p & 15u) == i && int((p >> 4) & 15u) == j && int((p >> 8) & 15u) == k)
                        table = shared::k_hf_gaunt_value[e];
                }
                EXPECT_NEAR(table, g, 1e-6) << i << " " << j << " " << k;
                if (std::abs(g) > 1e-6) ++present;
            }
    EXPECT_EQ(present, int(shared::k_hf_gaunt_count));
}

TEST(HeightfieldSh, ProductMatchesBruteForce) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    shared::HfSh a;
    shared::HfShRgb b;
    for (int i = 0; i < 16; ++i) {
        a.c[i] = u(rng);
        b.c[i] = glm::vec3(u(rng), u(rng), u(rng));
    }
    const shared::HfShRgb p = shared::hf_sh_product_diffuse(a, b);
    for (int i = 0; i < 16; ++i)
        for (int ch = 0; ch < 3; ++ch) {
            const double ref = i >= 9 ? 0.0 : sphere_integral([&](double s, double phi) {
                const shared::HfSh y = shared::hf_sh_eval(sh_dir(s, phi));
                double fa = 0.0, fb = 0.0;
                for (int k = 0; k < 16; ++k) {
                    fa += a.c[k] * y.c[k];
                    fb += b.c[k][ch] * y.c[k];
                }
                return fa * fb * y.c[i];
            });
            EXPECT_NEAR(p.c[i][ch], ref, 2e-5) << "coefficient " << i;
        }
}

// The product with a fixed function as a matrix (what the shaders apply) equals the product itself.
TEST(HeightfieldSh, ProductMatrixEqualsProduct) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    shared::HfSh a;
    shared::HfShRgb b;
    for (int i = 0; i < 16; ++i) {
        a.c[i] = u(rng);
        b.c[i] = glm::vec3(u(rng), u(rng), u(rng));
    }
    glm::vec3 m[144];
    shared::hf_sh_product_matrix(b, m);
    const shared::HfShRgb p = shared::hf_sh_product_diffuse(a, b);
    for (int i = 0; i < 9; ++i) {
        glm::vec3 v(0.0f);
        for (int j = 0; j < 16; ++j) v += m[i * 16 + j] * a.c[j];
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(v[ch], p.c[i][ch], 1e-5) << i;
    }
}

// Irradiance through the diffuse lobe: uniform radiance L gives πL at any normal; the upper hemisphere alone
// (visibility ⊗ uniform sky) gives πL at the up normal and 0 at the down normal (exact at order 3).
TEST(HeightfieldSh, DiffuseLobeIrradiance) {
    shared::HfShRgb uniform = shared::hf_sh_rgb_zero();
    uniform.c[0] = glm::vec3(float(std::sqrt(4.0 * k_pi)));  // L = 1 everywhere
    for (glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(0.6f, 0, 0.8f), glm::vec3(0, -1, 0)})
        EXPECT_NEAR(shared::hf_sh_irradiance_rgb(shared::hf_sh_diffuse_lobe(n), uniform).x, k_pi, 1e-4);
    shared::HfSh hemi;
    for (int i = 0; i < 16; ++i)
        hemi.c[i] = float(sphere_integral([&](double s, double phi) {
            return double(shared::hf_sh_eval(sh_dir(s, phi)).c[i]);
        }, 32, 64, 0.0));
    auto params = std::make_unique<shared::HfParams>();
    shared::hf_sh_product_matrix(uniform, params->sky_matrix);
    shared::HfData data;
    data.params = params.get();
    const shared::HfSh9Rgb sky = shared::hf_sky_product(hemi, data);
    EXPECT_NEAR(shared::hf_irradiance(sky, glm::vec3(0, 1, 0)).x, k_pi, 1e-3);
    EXPECT_NEAR(shared::hf_irradiance(sky, glm::vec3(0, -1, 0)).x, 0.0, 1e-3);
}

}  // namespace
