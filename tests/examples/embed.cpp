// Embedding Kestrel: load a vehicle once, fly it in a simulation of your own, read signals by id.
#include "sim/simulation.h"

#include <cstdio>
#include <numbers>

int main(int argc, char** argv)
{
    const char* aircraft = argc > 1 ? argv[1] : "aircraft/nasa/sphere.xml";
    try {
        // Immutable and shareable: any number of simulations, on any threads, may use it.
        std::shared_ptr<const kestrel::Vehicle> vehicle = kestrel::load_vehicle(aircraft);

        kestrel::Environment world;              // WGS-84, J2 gravity, US 1976, calm
        kestrel::Simulation sim(vehicle, world, 0.01);

        kestrel::InitialConditions ic;
        ic.position = {0.0, 0.0, 9144.0};        // latitude, longitude [rad], height [m]
        sim.reset(ic);

        // Names resolve once, to ids; the loop reads by id.
        const auto height = *vehicle->signals.find("position/height");
        const auto speed = *vehicle->signals.find("velocity/true-airspeed");
        while (sim.time() < 10.0)
            if (!sim.step()) {
                std::fprintf(stderr, "stopped: %s\n", sim.failure().c_str());
                return 1;
            }
        std::printf("t = %.2f s  height %.1f m  airspeed %.2f m/s\n", sim.time(), sim.signal(height),
                    sim.signal(speed));
    } catch (const kestrel::LoadError& e) {
        std::fprintf(stderr, "%s\n", e.what()); // file:line: error: <element>: message
        return 1;
    }
    return 0;
}
