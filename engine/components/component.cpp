#include "components/component.h"

namespace kestrel {

void Component::add_mass(const double*, const double*, MassSum&) const {}

void Component::update_discrete(double, const double*, double*, const double*) const {}

void Component::evaluate_signals(double*, const double*, TableHint*) const {}

void SignalMap::evaluate(const FlightView&, const ComponentIo& io, ForceMoment&) const
{
    evaluate_signals(io.signals, io.z, io.hints);
}

} // namespace kestrel
