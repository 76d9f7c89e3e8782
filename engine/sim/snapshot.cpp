#include "sim/snapshot.h"

#include "io/record_io.h"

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
    s.k1_valid = in.integer("sim.k1-valid") != 0;
    s.k1 = in.doubles("sim.k1", like.k1.size());
    s.signals = in.doubles("sim.signals", like.signals.size());
    for (auto h : in.integers("sim.hints", like.hints.size())) {
        if (h > UINT32_MAX)
            in.fail("sim.hints", "a table hint of " + std::to_string(h) + " is out of range");
        s.hints.push_back(static_cast<TableHint>(h));
    }
    s.mass = in.doubles("sim.mass", like.mass.size());
    const auto anchor = in.doubles("sim.ground-anchor", 3), up = in.doubles("sim.ground-up", 3);
    s.ground_anchor_ecef = Vec3(anchor[0], anchor[1], anchor[2]);
    s.ground_up_ecef = Vec3(up[0], up[1], up[2]);
    return s;
}

} // namespace kestrel
