// Gauss–Legendre quadrature (runtime/quadrature.h): exact for polynomials of degree up to 2n - 1.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/quadrature.h"

namespace {

TEST(Quadrature, GaussLegendreIntegratesPolynomialsUpToDegree2nMinus1Exactly) {
    for (int n : {1, 2, 5, 16, 64}) {
        std::vector<double> x, w;
        rt::gauss_legendre(n, -0.5, 2.0, x, w);
        ASSERT_EQ(x.size(), size_t(n));
        for (int k = 0; k <= 2 * n - 1; ++k) {
            double q = 0;
            for (int i = 0; i < n; ++i) q += w[size_t(i)] * std::pow(x[size_t(i)], k);
            const double exact = (std::pow(2.0, k + 1) - std::pow(-0.5, k + 1)) / (k + 1);
            EXPECT_NEAR(q, exact, 1e-12 * std::max(1.0, std::abs(exact))) << "n " << n << " degree " << k;
        }
        for (double xi : x) {
            EXPECT_GT(xi, -0.5);
            EXPECT_LT(xi, 2.0);
        }
    }
}

}  // namespace
