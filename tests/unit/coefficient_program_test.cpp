// The compiled coefficients of a surface (CoefficientProgram) give what the terms give summed one
// coefficient at a time, and a shared table axis gives what each table's own search gives.
#include <catch2/catch.hpp>

#include "components/aero/coefficient_program.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>

using namespace kestrel;

namespace {

CoefficientTerm table1(std::uint32_t table, std::uint32_t hint, CoefficientVariable::Kind of)
{
    CoefficientTerm t;
    t.kind = CoefficientTerm::Kind::table1;
    t.table = table;
    t.hint = hint;
    t.vars[0].kind = of;
    return t;
}

} // namespace

TEST_CASE("a table's locate and at give its lookup to the bit, ends, NaN and stale hints included", "[table]")
{
    const Table1D t({-10.0, -2.0, 0.0, 1.5, 4.0, 30.0}, {3.0, -1.0, 0.25, 2.0, 2.5, -7.0});
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> q(-40.0, 40.0);
    TableHint h1 = 0, h2 = 0;
    for (int i = 0; i < 20000; ++i) {
        const double x = i % 97 == 0 ? std::numeric_limits<double>::quiet_NaN() : i % 89 == 0 ? 1.5 : q(rng);
        if (i % 13 == 0)
            h2 = static_cast<TableHint>(i % 11); // a hint left by another query, even out of range
        const double a = t(x, h1), b = t.at(t.locate(x, h2));
        REQUIRE(std::memcmp(&a, &b, sizeof a) == 0);
    }
}

TEST_CASE("compiled coefficients equal the terms summed per coefficient, with shared axes and zero multipliers",
          "[aero]")
{
    CoefficientTables tables;
    const std::vector<double> alpha_x{-0.5, -0.1, 0.0, 0.1, 0.2, 0.3, 0.6};
    tables.t1.emplace_back(alpha_x, std::vector<double>{0.9, 0.05, 0.02, 0.03, 0.06, 0.12, 1.1});   // drag
    tables.t1.emplace_back(alpha_x, std::vector<double>{-0.8, -0.3, 0.2, 0.7, 1.2, 1.5, 0.9});     // lift
    tables.t1.emplace_back(std::vector<double>{-0.5, 0.0, 0.6}, std::vector<double>{0.4, 0.8, 0.1}); // flaps, own axis
    tables.t1.emplace_back(alpha_x, std::vector<double>{0.1, 0.0, -0.02, -0.05, -0.07, -0.08, -0.3}); // pitch
    tables.t1.emplace_back(alpha_x, std::vector<double>{0.3, 0.1, 0.0, -0.1, -0.2, -0.25, -0.4});      // x elevator
    tables.t1.emplace_back(std::vector<double>{-0.5, 0.0, 0.6}, std::vector<double>{-0.2, 0.1, 0.5}); // flaps' axis
    tables.t2.emplace_back(std::vector<double>{-0.3, 0.3}, std::vector<double>{0.0, 0.3},
                           std::vector<double>{0.01, 0.02, 0.03, 0.05});

    double signals[2] = {0.0, 0.35}; // [0] flaps, [1] elevator
    Coefficient c[6];
    c[0].terms = {table1(0, 0, CoefficientVariable::Kind::alpha)};
    CoefficientTerm drag_flaps = table1(2, 1, CoefficientVariable::Kind::alpha);
    drag_flaps.multiplied = true;
    drag_flaps.factor.kind = CoefficientVariable::Kind::signal;
    drag_flaps.factor.signal = 0;
    c[0].terms.push_back(drag_flaps);
    CoefficientTerm t2;
    t2.kind = CoefficientTerm::Kind::table2;
    t2.vars[0].kind = CoefficientVariable::Kind::alpha;
    t2.vars[1].kind = CoefficientVariable::Kind::mach;
    t2.hint = 2;
    c[0].terms.push_back(t2);
    c[2].terms = {table1(1, 4, CoefficientVariable::Kind::alpha)};
    // A second multiplier on the shared alpha axis (found by the unmultiplied tables' search), and a
    // second one on the flaps' own axis (no unmultiplied table there: each multiplier searches).
    CoefficientTerm lift_times_elevator = table1(4, 6, CoefficientVariable::Kind::alpha);
    lift_times_elevator.multiplied = true;
    lift_times_elevator.factor.kind = CoefficientVariable::Kind::signal;
    lift_times_elevator.factor.signal = 1;
    c[2].terms.push_back(lift_times_elevator);
    CoefficientTerm side_times_elevator = table1(5, 7, CoefficientVariable::Kind::alpha);
    side_times_elevator.multiplied = true;
    side_times_elevator.factor = lift_times_elevator.factor;
    c[1].terms = {side_times_elevator};
    CoefficientTerm elevator;
    elevator.kind = CoefficientTerm::Kind::derivative;
    elevator.gain = 3.2;
    elevator.vars[0].kind = CoefficientVariable::Kind::signal;
    elevator.vars[0].signal = 1;
    c[2].terms.push_back(elevator);
    CoefficientTerm constant;
    constant.gain = -0.04;
    CoefficientTerm damping;
    damping.kind = CoefficientTerm::Kind::damping;
    damping.rate_axis = 1;
    damping.gain = -12.0;
    c[4].terms = {constant, table1(3, 5, CoefficientVariable::Kind::alpha), damping};

    const CoefficientProgram program(c, tables);
    // The program reads the tables' breakpoints through pointers: more tables read afterwards (a wing's
    // per-half increments) move the Table1Ds as the vector grows, but not their arrays.
    const double* alpha_breakpoints = tables.t1[0].x().data();
    for (int k = 0; k < 100; ++k)
        tables.t1.emplace_back(alpha_x, std::vector<double>(alpha_x.size(), 1e9));
    REQUIRE(tables.t1[0].x().data() == alpha_breakpoints);
    static_assert(!std::is_copy_constructible_v<CoefficientTables>,
                  "a copy would leave programs pointing into the original");
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> a(-0.7, 0.7), m(0.0, 0.4), r(-0.02, 0.02);
    std::vector<TableHint> hints_program(8, 0), hints_terms(8, 0);
    REQUIRE(tables.t1[5].x() == tables.t1[2].x()); // the same breakpoints as the flaps' table
    for (int i = 0; i < 5000; ++i) {
        CoefficientInputs in;
        in.alpha = a(rng);
        in.mach = m(rng);
        in.rate_hat[1] = r(rng);
        signals[0] = i % 3 == 0 ? 0.0 : 0.3; // flaps up a third of the time
        signals[1] = i % 5 == 0 ? 0.0 : 0.35; // the elevator at zero a fifth of it
        in.signals = signals;
        double out[6] = {}, want[6] = {};
        program.add_to(in, tables, hints_program.data(), out);
        for (int k = 0; k < 6; ++k)
            want[k] = c[k].empty() ? 0.0 : c[k].evaluate(in, tables, hints_terms.data());
        for (int k = 0; k < 6; ++k) {
            INFO("coefficient " << k << " at alpha " << in.alpha);
            REQUIRE(out[k] == Approx(want[k]).margin(1e-15));
        }
    }
}

TEST_CASE("terms of step-constant signals alone are held: summed when asked, reused in the stages", "[aero]")
{
    CoefficientTables tables;
    const std::vector<double> alpha_x{-0.5, 0.0, 0.5};
    tables.t1.emplace_back(alpha_x, std::vector<double>{0.9, 0.02, 1.1});                          // drag of alpha
    tables.t1.emplace_back(std::vector<double>{-0.4, 0.0, 0.4}, std::vector<double>{0.2, 0.0, 0.15}); // of elevator
    double signals[2] = {0.1, 0.3}; // [0] elevator (step-constant), [1] a signal that is not
    CoefficientVariable elevator, other;
    elevator.kind = other.kind = CoefficientVariable::Kind::signal;
    elevator.signal = 0;
    other.signal = 1;
    Coefficient c[6];
    c[0].terms = {table1(0, 0, CoefficientVariable::Kind::alpha), table1(1, 1, CoefficientVariable::Kind::alpha)};
    c[0].terms[1].vars[0] = elevator;
    CoefficientTerm lift_elevator; // dC_L/d elevator, held
    lift_elevator.kind = CoefficientTerm::Kind::derivative;
    lift_elevator.gain = 3.0;
    lift_elevator.vars[0] = elevator;
    CoefficientTerm lift_other = lift_elevator; // the same times a varying signal: not held
    lift_other.multiplied = true;
    lift_other.factor = other;
    CoefficientTerm damping; // reads the rates: never held
    damping.kind = CoefficientTerm::Kind::damping;
    damping.gain = -2.0;
    c[2].terms = {lift_elevator, lift_other, damping};

    const auto constant = [](SignalId id) { return id == 0; };
    const CoefficientProgram program(c, tables, constant);
    REQUIRE(program.cache_count() == 6);
    CHECK(CoefficientProgram(c, tables).cache_count() == 0); // no predicate, nothing held
    Coefficient alpha_only[6];
    alpha_only[0].terms = {table1(0, 0, CoefficientVariable::Kind::alpha)};
    alpha_only[2].terms = {damping};
    CHECK(CoefficientProgram(alpha_only, tables, [](SignalId) { return true; }).cache_count() == 0);

    std::vector<TableHint> hints(2, 0), hints_terms(2, 0);
    const auto terms = [&](const CoefficientInputs& in, int k) { return c[k].evaluate(in, tables, hints_terms.data()); };
    CoefficientInputs in;
    in.signals = signals;
    in.alpha = 0.2;
    in.rate_hat[0] = 0.01;
    double held[6], out[6] = {};
    program.fill_cache(signals, tables, hints.data(), held);
    program.add_to(in, tables, hints.data(), held, out);
    CHECK(out[0] == Approx(terms(in, 0)).margin(1e-15));
    CHECK(out[2] == Approx(terms(in, 2)).margin(1e-15));
    CHECK(held[2] == Approx(3.0 * 0.1).margin(1e-15));

    // A stage reuses the held sums: had the elevator changed (it cannot in a step), the stage would still
    // add the old terms, while the alpha table, the varying product and the damping follow their inputs.
    const double old_drag_elevator = 0.15 * 0.1 / 0.4, old_lift_elevator = 3.0 * 0.1;
    signals[0] = 0.4;
    signals[1] = -0.5;
    in.alpha = -0.1;
    in.rate_hat[0] = 0.02;
    double stage[6] = {};
    program.add_to(in, tables, hints.data(), held, stage);
    const double drag_alpha = 0.02 + (0.9 - 0.02) * 0.2; // alpha = -0.1 on [-0.5, 0]
    CHECK(stage[0] == Approx(drag_alpha + old_drag_elevator).margin(1e-15));
    CHECK(stage[2] == Approx(old_lift_elevator + 3.0 * 0.4 * -0.5 + -2.0 * 0.02).margin(1e-15));
    // Filled afresh, the cache holds the new elevator's terms.
    double fresh[6] = {};
    program.fill_cache(signals, tables, hints.data(), held);
    program.add_to(in, tables, hints.data(), held, fresh);
    CHECK(fresh[0] == Approx(terms(in, 0)).margin(1e-15));
    CHECK(fresh[2] == Approx(terms(in, 2)).margin(1e-15));
    CHECK(held[2] == Approx(3.0 * 0.4).margin(1e-15));
}
