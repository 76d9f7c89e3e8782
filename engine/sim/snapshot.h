// Everything about a simulation that changes while it flies, copied out. Restored into a simulation
// of the same vehicle and environment it continues bit for bit as the one it was taken from would
// have: continuous and discrete states, the last derivative, every signal (inputs included, so the
// random seed too), table hints (they only speed lookups up, but a restored simulation then does the
// very same work), the values components hold through a step's stages, the mass model and the ground
// plane. Simulation::snapshot and ::restore live in snapshot.cpp.
#pragma once

#include "math/rotation.h"
#include "math/table.h"

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace kestrel {

class RecordReader;
class RecordWriter;

struct SimulationSnapshot {
    double start_time = 0.0;
    std::uint64_t steps = 0;
    std::vector<double> x, z, k1, signals;
    std::vector<TableHint> hints;
    std::vector<double> cache; // the components' step caches (ComponentIo::cache), which k1 was found with
    bool k1_valid = false;
    std::vector<double> mass; // MassModel: mass, S, CM, I_O, M⁻¹ (52 values)
    Vec3 ground_anchor_ecef = Vec3::Zero(), ground_up_ecef = Vec3::Zero();
};

// As records (see io/record_io.h). The reader checks the sizes against `like`, a snapshot of a
// simulation of the vehicle it is meant for, and names the record that differs.
void write_snapshot(RecordWriter& out, const SimulationSnapshot& s);
SimulationSnapshot read_snapshot(RecordReader& in, const SimulationSnapshot& like);

} // namespace kestrel
