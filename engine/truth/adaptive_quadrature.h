// Globally adaptive quadrature on [0, 1] or [0, 1]^2, for integrands with discontinuities (an
// area light's visibility inside its integral), where a tensor Gauss-Legendre rule of growing
// order converges only like 1/order.
//
// Cells are intervals or squares. Each leaf holds the sum of the kAdaptiveOrder-point (per axis)
// Gauss-Legendre rule over its 2 (or 4) halves (quarters) and, as its error estimate, the largest
// channel of |that sum - the same rule over the whole cell|. The leaf with the largest estimate is
// split until the estimates add up to at most `tolerance`, or until `max_cells` leaves: then the
// integral is reported unconverged. Deterministic: the same integrand gives the same cells.
#pragma once

#include <glint/scene.h>

#include <functional>

namespace glint {

inline constexpr int kAdaptiveOrder = 3;

struct AdaptiveResult {
    dvec3 value{0.0};
    double error = 0;       // the sum of the leaves' estimates
    size_t cells = 0;       // leaves
    size_t evaluations = 0; // calls of the integrand
    bool converged = false;
};

// The integral over [0, 1]^dims (dims 1 or 2) of f(s, t) (dims 1: t is 0).
AdaptiveResult adaptive_integrate(int dims, const std::function<dvec3(double, double)>& f, double tolerance,
                                  size_t max_cells);

} // namespace glint
