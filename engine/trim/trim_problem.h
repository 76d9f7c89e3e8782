// The trim as a set of bounded unknowns and residuals over a simulation (see trim/trim.h for the
// definition of "steady" and the two parametrizations of a flight). Internal to trim.cpp; a header of its own so it can be tested and read apart
// from the result's reporting.
#pragma once

#include "math/bounded_lm.h"
#include "trim/trim.h"

#include "math/rotation.h"

#include <Eigen/Core>

#include <vector>

namespace kestrel {

class Simulation;

// A flight condition built from the unknowns: the initial conditions that put a simulation there,
// and what the residuals need of it.
struct TrimFlight {
    InitialConditions ic;
    Mat3 ned2bas = Mat3::Identity();
    Vec3 vel_ned = Vec3::Zero();  // relative to the Earth
    Vec3 wind_bas = Vec3::Zero();
    double alpha = 0.0, beta = 0.0, turn_rate = 0.0;
    double track = 0.0; // χ: the air-relative velocity's horizontal direction relative to the heading
};

class TrimProblem {
public:
    TrimProblem(Simulation& sim, const InitialConditions& base, const TrimTarget& target, double start_time);

    const std::vector<BoundedUnknown>& unknowns() const { return unknowns_; }
    const std::vector<TrimVariable>& variables() const { return variables_; }
    const std::vector<TrimResidual>& residual_names() const { return residuals_; }
    Eigen::Index residual_count() const { return static_cast<Eigen::Index>(residuals_.size()); }
    double airspeed() const { return airspeed_; }
    double tolerance() const { return tolerance_; }
    // What residual i is multiplied by in the solve (1 but for large states); divide to report it in SI.
    double residual_scale(Eigen::Index i) const;
    TrimTarget::Unknowns unknowns_kind() const { return attitude_ ? TrimTarget::Unknowns::attitude
                                                                  : TrimTarget::Unknowns::air_angles; }

    TrimFlight flight(const Eigen::VectorXd& z) const;
    // Puts the simulation at z (reset and inputs) and evaluates the residuals there.
    bool residual(const Eigen::VectorXd& z, Eigen::VectorXd& r);
    // The inputs set at z: the controls, then the settings.
    std::vector<TrimSetting> inputs(const Eigen::VectorXd& z) const;
    // On the ground: moves the height guess to where the vertical force changes sign, so the solve
    // starts with the gear in contact.
    void bracket_ground_height(Eigen::VectorXd& z);

private:
    void add_unknown(std::string name, const Dimension& dim, double value, double min, double max, double step);

    Simulation& sim_;
    const TrimTarget& target_;
    InitialConditions base_;
    double start_time_;
    double airspeed_ = 0.0; // true
    double height_ = 0.0, heading_ = 0.0, tolerance_ = 1e-8;
    std::vector<double> base_states_; // every component state at the base
    std::vector<BoundedUnknown> unknowns_;
    std::vector<TrimVariable> variables_;
    std::vector<TrimResidual> residuals_;
    bool attitude_ = false; // the attitude parametrization (no α)
    // Positions in z (-1: not an unknown in this mode); trimmed component states follow.
    int alpha_ = -1, pitch_ = -1, roll_ = -1, track_ = -1, turn_rate_ = -1, height_index_ = -1;
    int first_state_ = 0;
    std::vector<std::size_t> trimmed_states_; // component-state indices
    bool climb_constraint_ = false, beta_constraint_ = false;
    std::vector<int> rows_; // which of u̇ v̇ ẇ ṗ q̇ ṙ are residuals
    std::vector<double> xdot_;
    std::vector<double> state_scale_; // of each trimmed state's residual (see the constructor)
};

} // namespace kestrel
