#include "components/component.h"

namespace kestrel {

void Component::initial_state(double*) const {}

void Component::fill_cache(const double*, TableHint*, double*) const {}

void Component::add_mass(const double*, const double*, MassSum&) const {}

void Component::update_discrete(double, const double*, double*, const double*) const {}

void Component::initial_discrete(double*) const {}

void SignalMap::evaluate(const FlightView&, const ComponentIo& io, ForceMoment&) const
{
    evaluate_signals(io.signals, io.z, io.hints);
}

} // namespace kestrel
