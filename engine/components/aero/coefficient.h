// One aerodynamic coefficient as a sum of terms: constants, tables of α, β, Mach or any signal,
// rate-damping derivatives (C_lp·p·b/2V, C_mq·q·c/2V, …) and derivatives with respect to a signal.
// A table or derivative may carry multiply="X": the term times X, for control increments such as
// dC_L/dδ_flaps(α)·δ_flaps.
#pragma once

#include "components/registry.h"
#include "math/table.h"

#include <cstdint>
#include <vector>

namespace kestrel {

// Everything a term may depend on at one evaluation.
struct CoefficientInputs {
    double alpha = 0.0, beta = 0.0, mach = 0.0;
    double rate_hat[3] = {0.0, 0.0, 0.0}; // p·b/2V, q·c/2V, r·b/2V [rad], V floored
    const double* signals = nullptr;
};

// What a term, or a table axis, is a function of.
struct CoefficientVariable {
    enum class Kind : std::uint8_t { alpha, beta, mach, signal } kind = Kind::alpha;
    SignalId signal = 0;
    double value(const CoefficientInputs& in) const
    {
        // One branch and an offset load rather than a four-way switch (kinds in the order of `local`).
        static constexpr double CoefficientInputs::* local[3] = {&CoefficientInputs::alpha, &CoefficientInputs::beta,
                                                                 &CoefficientInputs::mach};
        return kind == Kind::signal ? in.signals[signal] : in.*local[static_cast<int>(kind)];
    }
};

class CoefficientTables;

struct CoefficientTerm {
    enum class Kind : std::uint8_t { constant, damping, derivative, table1, table2, table3 } kind = Kind::constant;
    double gain = 0.0;                // constant value, damping or derivative gain
    std::uint8_t rate_axis = 0;       // damping: 0 p, 1 q, 2 r
    CoefficientVariable vars[3];      // derivative: vars[0]; tables: one per axis
    bool multiplied = false;          // table or derivative: the term times `factor`
    CoefficientVariable factor;
    std::uint32_t table = 0;          // index into the kind's table list
    std::uint32_t hint = 0;           // first hint, relative to the component
};

// Not copyable: compiled coefficients (CoefficientProgram) point into its tables' arrays, which a move
// of the whole, or of the vectors as they grow, leaves where they are.
class CoefficientTables {
public:
    CoefficientTables() = default;
    CoefficientTables(const CoefficientTables&) = delete;
    CoefficientTables& operator=(const CoefficientTables&) = delete;
    CoefficientTables(CoefficientTables&&) = default;
    CoefficientTables& operator=(CoefficientTables&&) = default;
    std::vector<Table1D> t1;
    std::vector<Table2D> t2;
    std::vector<Table3D> t3;
};

struct Coefficient {
    std::vector<CoefficientTerm> terms;
    // Set by read_coefficient: all terms constant (a drag constant), their sum taken once at load.
    bool constant_only = false;
    double constant_sum = 0.0;

    bool empty() const { return terms.empty(); }
    double evaluate(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints) const
    {
        return constant_only ? constant_sum : sum_terms(in, tables, hints);
    }
    bool uses(CoefficientVariable::Kind kind) const;

private:
    double sum_terms(const CoefficientInputs& in, const CoefficientTables& tables, TableHint* hints) const;
};

// Reads the terms of one coefficient element (<drag>, <roll>, …) into `out`; hints are reserved in `ctx`
// and numbered from `next_hint`, which is advanced.
Coefficient read_coefficient(const XmlNode& node, BuildContext& ctx, CoefficientTables& tables,
                             std::uint32_t& next_hint);

} // namespace kestrel
