// Which components each kind of evaluation runs, and which signals it keeps current.
//
//  - inner: RK4 stages 2-4. Only the components that run there (Component::in_stages: not constant over
//    the step, with a force, a state or an output read by another that runs there), and only the
//    signals those read (Vehicle::read_in_stages).
//  - step_end: the evaluation at a step's new state (and after a reset or set_state), the one outputs,
//    events and limits see. The signals components read, inputs, the core signals, the derived
//    signals computed on demand, and whatever was watched; the rest may be left unwritten.
//  - full: the same state again with every signal written, run when a signal that step_end does not
//    keep current is read (Simulation::signal). It gives the same derivatives, to the bit.
#pragma once

#include "sim/vehicle.h"

#include <cstdint>
#include <vector>

namespace kestrel {

enum class StageKind { full, step_end, inner };

// One component as the stage loop walks it: one flat array, read in order, no pointer chasing.
struct StageSlot {
    const Component* component;
    std::uint32_t state_offset;    // into the whole state vector
    std::uint32_t discrete_offset; // into z
    TableHint* hints;              // its own (they must outlive the plan)
    double* held;                  // its own held values (ComponentIo::held; the same)
    ForceGroup group;
    bool maps_signals;             // Component::maps_signals: called through evaluate_signals
    bool outputs_wanted;           // ComponentIo::outputs_wanted
};

class StagePlan {
public:
    StagePlan() = default;
    // `hints`: the simulation's table hints, the components' first; `held`: its held values;
    // `state_base`: where the components' states start in the state vector.
    StagePlan(const Vehicle& vehicle, TableHint* hints, double* held, std::uint32_t state_base);

    const std::vector<StageSlot>& slots(StageKind kind) const
    {
        return kind == StageKind::inner ? inner_ : kind == StageKind::step_end ? step_end_ : full_;
    }
    // FlightView::wanted for that kind.
    const std::uint8_t* wanted(StageKind kind) const
    {
        return kind == StageKind::inner      ? vehicle_->read_in_stages.data()
               : kind == StageKind::step_end ? kept_.data()
                                             : vehicle_->every_signal.data();
    }
    // True if a step_end evaluation (with refresh_derived for the derived signals) leaves `id` current.
    bool kept(SignalId id) const { return kept_[id] != 0; }
    // Keeps `id` current from the next step_end evaluation on. Returns false if it was already.
    bool watch(SignalId id);

private:
    void set_outputs_wanted();

    const Vehicle* vehicle_ = nullptr;
    std::vector<StageSlot> full_, step_end_, inner_;
    std::vector<std::uint8_t> kept_; // by SignalId
};

} // namespace kestrel
