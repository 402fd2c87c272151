// Quadrature helpers for the height-field GI tests (double precision, independent of the code under test).
#pragma once
#include <cmath>
#include <vector>

namespace hftest {

constexpr double k_pi = 3.14159265358979323846;

// Gauss–Legendre nodes and weights on [a, b].
inline void gauss_legendre(int n, double a, double b, std::vector<double>& x, std::vector<double>& w) {
    x.resize(size_t(n));
    w.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
        double z = std::cos(k_pi * (i + 0.75) / (n + 0.5)), pp = 1.0;
        for (int it = 0; it < 100; ++it) {
            double p1 = 1.0, p2 = 0.0;
            for (int j = 1; j <= n; ++j) {
                const double p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
            }
            pp = n * (z * p1 - p2) / (z * z - 1.0);
            const double z1 = z;
            z = z1 - p1 / pp;
            if (std::abs(z - z1) < 1e-15) break;
        }
        x[size_t(i)] = a + (b - a) * 0.5 * (z + 1.0);
        w[size_t(i)] = (b - a) / ((1.0 - z * z) * pp * pp);
    }
}

// Legendre P_k(s) (recurrence in double) and the normalised P̃_k.
inline double legendre(int k, double s) {
    double p0 = 1.0, p1 = s;
    if (k == 0) return 1.0;
    for (int j = 1; j < k; ++j) {
        const double p2 = ((2.0 * j + 1.0) * s * p1 - j * p0) / (j + 1.0);
        p0 = p1;
        p1 = p2;
    }
    return p1;
}
inline double nlp(int k, double s) { return std::sqrt((2.0 * k + 1.0) / 2.0) * legendre(k, s); }

}  // namespace hftest
