#include "runtime/quadrature.h"

#include <cmath>

namespace rt {

void gauss_legendre(int n, double a, double b, std::vector<double>& x, std::vector<double>& w) {
    x.resize(size_t(n));
    w.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
        // Newton iteration on P_n from Tricomi's first guess of the i-th root.
        double z = std::cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5)), dp = 1.0;
        for (int it = 0; it < 100; ++it) {
            double p1 = 1.0, p2 = 0.0;
            for (int j = 1; j <= n; ++j) {
                const double p3 = p2;
                p2 = p1;
                p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
            }
            dp = n * (z * p1 - p2) / (z * z - 1.0);
            const double z1 = z;
            z = z1 - p1 / dp;
            if (std::abs(z - z1) < 1e-15) break;
        }
        x[size_t(i)] = a + (b - a) * 0.5 * (z + 1.0);
        w[size_t(i)] = (b - a) / ((1.0 - z * z) * dp * dp);
    }
}

}  // namespace rt
