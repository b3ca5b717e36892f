#pragma once
/// The replications of a stochastic run (time_model.stochastic): every simulated method driven
/// again through the event kernel, N times, with each manoeuvre's time the model's plus a draw of
/// the measured scatter (timing/noise.hpp).

#include "tillsim/run/run.hpp"
#include "tillsim/scenario/scenario.hpp"
#include "tillsim/timing/time_model.hpp"

namespace tillsim::run {

/// The rule, as the outputs state it.
inline constexpr const char* kReplicationRule =
    "each turn, corner, reverse run and arc takes the time model's time plus a draw of the calibration data's residuals "
    "about the model's line for its type (centred to mean 0; an arc's are of speed; turn types without data draw from "
    "every turn's), never less than its path at the machine's top speed; passes and transfers are deterministic; the "
    "k-th operation of a type takes the same draw in every method (common random numbers); one std::mt19937_64 stream per "
    "replication, machine and type";

/// Runs the replications of every method in `r` on up to `jobs` threads (0: one a core) and sets
/// each MethodResult::replications. Replication k's draws depend only on the seed and k, so the
/// results do not depend on `jobs`.
void replicate(const scenario::Scenario& s, const timing::TimeModel& model, RunResult& r, unsigned jobs);

}  // namespace tillsim::run
