// A Levenberg–Marquardt least-squares solver with box bounds on the unknowns (projected steps, with
// the unknowns pinned at a bound that the gradient pushes outward left out of the step). The Jacobian
// is taken by central differences. Used by the trim; it knows nothing of flight.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace kestrel {

struct BoundedUnknown {
    double value = 0.0;
    double min = 0.0, max = 0.0; // min < max; may be ±infinity
    double step = 1e-6;          // finite-difference step
};

struct LmOptions {
    double tolerance = 1e-8; // converged when every |r_i| < tolerance
    int max_iterations = 100;
};

struct LmReport {
    bool converged = false;
    int iterations = 0;  // Jacobians taken
    int evaluations = 0; // residual evaluations
    Eigen::VectorXd x, r;
    std::vector<signed char> at_limit; // per unknown: -1 at its minimum, +1 at its maximum, 0 inside
    std::string stop;                  // why it stopped without converging
};

// Returns false when the residual cannot be evaluated there (it is then treated as infinitely bad).
using ResidualFunction = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& r)>;

LmReport solve_bounded_lm(const ResidualFunction& f, const std::vector<BoundedUnknown>& unknowns,
                          Eigen::Index residual_count, const LmOptions& options);

} // namespace kestrel
