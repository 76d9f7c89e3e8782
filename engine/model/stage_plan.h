// Which components each kind of evaluation runs, and which signals it keeps current.
//
//  - inner: RK4 stages 2-4. Only the components that run there (ComponentLayout::in_stages: not
//    constant over the step, with loads, a state, a shaft link or an output read by another that runs
//    there), and only the signals those read (Vehicle::read_in_stages). Step caches are not refilled.
//  - step_end: the evaluation at a step's new state (and after a reset or set_state), the one outputs,
//    events and limits see. The signals components read, inputs, the core signals, the derived
//    signals computed on demand, and whatever was watched; the rest may be left unwritten. Step caches
//    are filled before each component's evaluation.
//  - full: the same state again with every signal written, run when a signal that step_end does not
//    keep current is read (Simulation::signal). It gives the same derivatives, to the bit.
#pragma once

#include "model/vehicle.h"

#include <cstdint>
#include <vector>

namespace kestrel {

enum class StageKind { full, step_end, inner };

// How the schedule is applied. `unscheduled` evaluates every component at every stage (but sampled
// laws, which hold their outputs through a step by definition), with every signal written and every
// step cache filled afresh: the reference against which the suite checks that the derived schedule
// and each component's step cache change nothing, to the bit.
enum class Schedule { derived, unscheduled };

// One component as the stage loop walks it: one flat array, read in order, no pointer chasing. Its
// ComponentIo is built once; an evaluation sets only the parts that move (states, derivatives, z).
struct StageSlot {
    const Component* component;
    std::uint32_t state_offset;    // into the whole state vector
    std::uint32_t discrete_offset; // into z
    Loads loads;
    bool signal_map;               // Needs::signals: called through SignalMap::evaluate_signals
    bool fill_cache;               // call Component::fill_cache before evaluate
    double* cache;                 // its step cache, to fill (io.cache; the same)
    ComponentIo io;                // its hints, signals, step cache and shaft links (they outlive the plan)
};

class StagePlan {
public:
    StagePlan() = default;
    // `hints`: the simulation's table hints, the components' first; `signals`, `cache` and `links`: its
    // signals, step caches and shaft links; `state_base`: where the components' states start in the
    // state vector.
    StagePlan(const Vehicle& vehicle, TableHint* hints, double* signals, double* cache, ShaftLink* links,
              std::uint32_t state_base, Schedule schedule = Schedule::derived);

    std::vector<StageSlot>& slots(StageKind kind)
    {
        return kind == StageKind::inner ? inner_ : kind == StageKind::step_end ? step_end_ : full_;
    }
    // By SignalId, the signals that kind of evaluation must write.
    const std::uint8_t* wanted(StageKind kind) const
    {
        return kind == StageKind::inner      ? inner_kept_->data()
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
    const std::vector<std::uint8_t>* inner_kept_ = nullptr; // Vehicle::read_in_stages, or every signal
};

} // namespace kestrel
