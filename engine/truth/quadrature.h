// Gauss-Legendre quadrature on [0, 1], for integrating area lights in the ground truth.
#pragma once

#include <vector>

namespace glint {

struct QuadratureRule {
    std::vector<double> nodes;   // in (0, 1)
    std::vector<double> weights; // sum to 1
};

// The n-point Gauss-Legendre rule mapped to [0, 1]; nodes by Newton's iteration on P_n from the
// Chebyshev guesses (Numerical Recipes' gauleg scheme), accurate to ~1e-15. Cached per n.
const QuadratureRule& gauss_legendre(int n);

} // namespace glint
