#include "sim/snapshot.h"

#include "io/record_io.h"
#include "sim/simulation.h"

#include <algorithm>
#include <stdexcept>

namespace kestrel {

void write_snapshot(RecordWriter& out, const SimulationSnapshot& s)
{
    out.doubles("sim.start-time", &s.start_time, 1);
    out.integer("sim.steps", s.steps);
    out.doubles("sim.x", s.x);
    out.doubles("sim.z", s.z);
    out.integer("sim.k1-valid", s.k1_valid ? 1 : 0);
    out.doubles("sim.k1", s.k1);
    out.doubles("sim.signals", s.signals);
    out.integers("sim.hints", std::vector<std::uint64_t>(s.hints.begin(), s.hints.end()));
    out.doubles("sim.held", s.cache); // the step caches' record since format version 2
    out.doubles("sim.mass", s.mass);
    out.doubles("sim.ground-anchor", s.ground_anchor_ecef.data(), 3);
    out.doubles("sim.ground-up", s.ground_up_ecef.data(), 3);
}

SimulationSnapshot read_snapshot(RecordReader& in, const SimulationSnapshot& like)
{
    SimulationSnapshot s;
    s.start_time = in.doubles("sim.start-time", 1)[0];
    s.steps = in.integer("sim.steps");
    s.x = in.doubles("sim.x", like.x.size());
    s.z = in.doubles("sim.z", like.z.size());
    const auto k1_valid = in.integer("sim.k1-valid");
    if (k1_valid > 1)
        in.fail("sim.k1-valid", "expected 0 or 1, found " + std::to_string(k1_valid));
    s.k1_valid = k1_valid == 1;
    s.k1 = in.doubles("sim.k1", like.k1.size());
    s.signals = in.doubles("sim.signals", like.signals.size());
    for (auto h : in.integers("sim.hints", like.hints.size())) {
        if (h > UINT32_MAX)
            in.fail("sim.hints", "a table hint of " + std::to_string(h) + " is out of range");
        s.hints.push_back(static_cast<TableHint>(h));
    }
    s.cache = in.doubles("sim.held", like.cache.size());
    s.mass = in.doubles("sim.mass", like.mass.size());
    const auto anchor = in.doubles("sim.ground-anchor", 3), up = in.doubles("sim.ground-up", 3);
    s.ground_anchor_ecef = Vec3(anchor[0], anchor[1], anchor[2]);
    s.ground_up_ecef = Vec3(up[0], up[1], up[2]);
    return s;
}

SimulationSnapshot Simulation::snapshot() const
{
    SimulationSnapshot s;
    s.start_time = start_time_;
    s.steps = steps_;
    s.x = x_;
    s.z = z_;
    s.k1 = k1_;
    s.k1_valid = k1_valid_;
    s.signals = signals_;
    s.hints = hints_;
    s.cache = cache_;
    s.mass.push_back(mass_.mass);
    for (const auto* block : {mass_.first_moment_bas.data(), mass_.cm_bas.data()})
        s.mass.insert(s.mass.end(), block, block + 3);
    s.mass.insert(s.mass.end(), mass_.inertia_o.data(), mass_.inertia_o.data() + 9);
    s.mass.insert(s.mass.end(), mass_.inverse.data(), mass_.inverse.data() + 36);
    s.ground_anchor_ecef = ground_anchor_ecef_;
    s.ground_up_ecef = ground_up_ecef_;
    return s;
}

void Simulation::restore(const SimulationSnapshot& s)
{
    const auto check = [](const char* what, std::size_t have, std::size_t want) {
        if (have != want)
            throw std::invalid_argument(std::string("restore: the snapshot has ") + std::to_string(have) + " " +
                                        what + ", this vehicle " + std::to_string(want));
    };
    check("states", s.x.size(), x_.size());
    check("derivatives", s.k1.size(), k1_.size());
    check("discrete states", s.z.size(), z_.size());
    check("signals", s.signals.size(), signals_.size());
    check("table hints", s.hints.size(), hints_.size());
    check("step cache values", s.cache.size(), cache_.size());
    check("mass values", s.mass.size(), 52);
    start_time_ = s.start_time;
    steps_ = s.steps;
    x_ = s.x;
    z_ = s.z;
    k1_ = s.k1;
    input_mass_valid_ = false; // the inputs are the snapshot's
    // Copied into place: the stage plan points into these arrays.
    std::copy(s.signals.begin(), s.signals.end(), signals_.begin());
    std::copy(s.hints.begin(), s.hints.end(), hints_.begin());
    std::copy(s.cache.begin(), s.cache.end(), cache_.begin());
    const double* m = s.mass.data();
    mass_.mass = m[0];
    mass_.first_moment_bas = Eigen::Map<const Vec3>(m + 1);
    mass_.cm_bas = Eigen::Map<const Vec3>(m + 4);
    mass_.inertia_o = Eigen::Map<const Mat3>(m + 7);
    mass_.inverse = Eigen::Map<const Mat6>(m + 16);
    ground_anchor_ecef_ = s.ground_anchor_ecef;
    ground_up_ecef_ = s.ground_up_ecef;
    status_ = SimStatus::ok;
    failure_.clear();
    k1_valid_ = s.k1_valid;
    derived_valid_ = false;
    full_valid_ = false; // the snapshot's signals may be those of a step_end evaluation
    if (!vehicle_->limits.empty())
        k1_valid_ = false; // the evaluation gives the ground plane the limits need (and the same signals)
    ensure_evaluated();
    check_vehicle_limits();
}

} // namespace kestrel
