#include "math/bounded_lm.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace kestrel {
namespace {

double clamp_to(const BoundedUnknown& u, double v) { return std::min(u.max, std::max(u.min, v)); }

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }

// Central differences where both sides lie within the bounds, one-sided otherwise.
void jacobian(const ResidualFunction& f, const std::vector<BoundedUnknown>& u, const Eigen::VectorXd& x,
              const Eigen::VectorXd& r, Eigen::MatrixXd& jac, int& evaluations)
{
    Eigen::VectorXd xp = x, rp(r.size()), rm(r.size());
    for (Eigen::Index j = 0; j < x.size(); ++j) {
        const double h = u[j].step;
        const bool up = x[j] + h <= u[j].max, down = x[j] - h >= u[j].min;
        bool ok_p = false, ok_m = false;
        if (up) {
            xp[j] = x[j] + h;
            ok_p = f(xp, rp) && finite(rp);
            ++evaluations;
        }
        if (down) {
            xp[j] = x[j] - h;
            ok_m = f(xp, rm) && finite(rm);
            ++evaluations;
        }
        xp[j] = x[j];
        if (ok_p && ok_m)
            jac.col(j) = (rp - rm) / (2.0 * h);
        else if (ok_p)
            jac.col(j) = (rp - r) / h;
        else if (ok_m)
            jac.col(j) = (r - rm) / h;
        else
            jac.col(j).setZero();
    }
}

void mark_limits(const std::vector<BoundedUnknown>& u, LmReport& rep)
{
    rep.at_limit.assign(u.size(), 0);
    for (std::size_t j = 0; j < u.size(); ++j) {
        const auto i = static_cast<Eigen::Index>(j);
        if (rep.x[i] <= u[j].min)
            rep.at_limit[j] = -1;
        else if (rep.x[i] >= u[j].max)
            rep.at_limit[j] = 1;
    }
}

} // namespace

LmReport solve_bounded_lm(const ResidualFunction& f, const std::vector<BoundedUnknown>& unknowns,
                          Eigen::Index residual_count, const LmOptions& options)
{
    const auto n = static_cast<Eigen::Index>(unknowns.size());
    LmReport rep;
    rep.x.resize(n);
    for (Eigen::Index j = 0; j < n; ++j)
        rep.x[j] = clamp_to(unknowns[j], unknowns[j].value);
    rep.r.resize(residual_count);
    ++rep.evaluations;
    if (!f(rep.x, rep.r) || !finite(rep.r)) {
        rep.stop = "the residual is not finite at the first guess";
        mark_limits(unknowns, rep);
        return rep;
    }

    Eigen::MatrixXd jac(residual_count, n);
    Eigen::VectorXd trial_x(n), trial_r(residual_count);
    double lambda = 1e-3;
    for (;;) {
        if (rep.r.size() == 0 || rep.r.cwiseAbs().maxCoeff() < options.tolerance) {
            rep.converged = true;
            break;
        }
        if (rep.iterations >= options.max_iterations) {
            rep.stop = "no convergence in " + std::to_string(options.max_iterations) + " iterations";
            break;
        }
        ++rep.iterations;
        jacobian(f, unknowns, rep.x, rep.r, jac, rep.evaluations);
        const Eigen::VectorXd grad = jac.transpose() * rep.r;

        // An unknown at a bound that the descent direction would push through stays there this step.
        std::vector<Eigen::Index> free;
        for (Eigen::Index j = 0; j < n; ++j) {
            const bool pinned = (rep.x[j] <= unknowns[j].min && grad[j] > 0.0) ||
                                (rep.x[j] >= unknowns[j].max && grad[j] < 0.0);
            if (!pinned)
                free.push_back(j);
        }
        if (free.empty()) {
            rep.stop = "every unknown is held at a limit";
            break;
        }
        const auto m = static_cast<Eigen::Index>(free.size());
        Eigen::MatrixXd jf(residual_count, m);
        for (Eigen::Index k = 0; k < m; ++k)
            jf.col(k) = jac.col(free[k]);
        const Eigen::MatrixXd a = jf.transpose() * jf;
        const Eigen::VectorXd g = jf.transpose() * rep.r;
        Eigen::VectorXd d = a.diagonal();
        const double dmax = d.maxCoeff();
        if (!(dmax > 0.0)) {
            rep.stop = "the residuals do not depend on the free unknowns";
            break;
        }
        // Marquardt's scaling, floored so that an unknown with no effect does not make it singular.
        d = d.cwiseMax(1e-12 * dmax);

        const double cost = rep.r.squaredNorm();
        bool accepted = false, negligible = false;
        while (lambda < 1e16) {
            Eigen::MatrixXd lhs = a;
            lhs.diagonal() += lambda * d;
            const Eigen::VectorXd delta = lhs.ldlt().solve(-g);
            trial_x = rep.x;
            for (Eigen::Index k = 0; k < m; ++k)
                trial_x[free[k]] = clamp_to(unknowns[free[k]], rep.x[free[k]] + delta[k]);
            negligible = true;
            for (Eigen::Index j = 0; j < n; ++j)
                negligible = negligible && std::abs(trial_x[j] - rep.x[j]) <=
                                               4e-16 * std::abs(rep.x[j]) + 1e-9 * unknowns[j].step;
            if (negligible)
                break;
            ++rep.evaluations;
            if (f(trial_x, trial_r) && finite(trial_r) && trial_r.squaredNorm() < cost) {
                rep.x = trial_x;
                rep.r = trial_r;
                lambda = std::max(lambda * 0.25, 1e-12);
                accepted = true;
                break;
            }
            lambda *= 5.0;
        }
        if (negligible) {
            rep.stop = "the residual cannot be reduced further (the steps became negligible)";
            break;
        }
        if (!accepted) {
            rep.stop = "the residual cannot be reduced further (no step lowers it)";
            break;
        }
    }
    mark_limits(unknowns, rep);
    return rep;
}

} // namespace kestrel
