// Quadrature helpers for the height-field GI tests (double precision, independent of the code under test).
#pragma once
#include <cmath>
#include <vector>

#include "runtime/quadrature.h"

namespace hftest {

constexpr double k_pi = 3.14159265358979323846;

// Gauss–Legendre nodes and weights on [a, b] (runtime/quadrature.h; checked on polynomials in tests/unit/runtime).
inline void gauss_legendre(int n, double a, double b, std::vector<double>& x, std::vector<double>& w) {
    rt::gauss_legendre(n, a, b, x, w);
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
