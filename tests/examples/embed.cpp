// Embedding Kestrel: load a vehicle once, fly it in a simulation of your own, set inputs and read
// signals by id, save its state and go back to it.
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

        // Names resolve once, to ids; the loop reads and writes by id. Inputs are the aircraft's
        // <inputs> (controls/throttle on the C172) and the engine's own, such as the random seed.
        const auto height = *vehicle->signals.find("position/height");
        const auto speed = *vehicle->signals.find("velocity/true-airspeed");
        sim.set_input(*vehicle->signals.find("random/seed"), 7.0);

        const auto fly_to = [&](double t) {
            while (sim.time() < t - 0.005)
                if (!sim.step()) { // non-finite: the state before the step is kept
                    std::fprintf(stderr, "stopped: %s\n", sim.failure().c_str());
                    return false;
                }
            return true;
        };
        if (!fly_to(5.0))
            return 1;
        const kestrel::SimulationSnapshot saved = sim.snapshot(); // everything that changes in flight
        if (!fly_to(10.0))
            return 1;
        const double first = sim.signal(height);
        sim.restore(saved); // back to t = 5 s: the same steps give the same bits
        if (!fly_to(10.0) || sim.signal(height) != first)
            return 1;
        std::printf("t = %.2f s  height %.1f m  airspeed %.2f m/s\n", sim.time(), sim.signal(height),
                    sim.signal(speed));
    } catch (const kestrel::LoadError& e) {
        std::fprintf(stderr, "%s\n", e.what()); // file:line: error: <element>: message
        return 1;
    }
    return 0;
}
