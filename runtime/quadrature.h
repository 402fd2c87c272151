// Gauss–Legendre quadrature (double precision): n nodes and weights on [a, b], exact for polynomials of degree up
// to 2n - 1. Used by the height-field GI (environment SH projection, the Embree reference) and its tests.
#pragma once
#include <vector>

namespace rt {

void gauss_legendre(int n, double a, double b, std::vector<double>& x, std::vector<double>& w);

}  // namespace rt
