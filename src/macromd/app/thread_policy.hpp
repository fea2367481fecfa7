#pragma once
// How OpenMP threads wait, chosen before OpenMP starts (docs/performance.md, "Threads on a
// shared machine").
//
// By default libgomp's threads spin at every barrier for a while before they sleep. On a
// machine where other processes want the same cores, a spinning thread holds a core its
// partner needs to reach the barrier, and a step costs many scheduler time slices: fig2 at
// 2.4e4 particles on 2 threads took 7-30 s instead of 0.9-1.1 s for 300 steps beside other
// builds. OMP_WAIT_POLICY=PASSIVE (threads sleep at once) removes that. libgomp reads its
// environment when it is loaded, before main, so macromd sets the variable and executes itself
// again, once, before anything else happens; a user's own OMP_WAIT_POLICY (or GOMP_SPINCOUNT)
// is always kept.
namespace macromd {

// Returns only if no re-execution was needed or it failed (then the run goes on as it is).
void apply_thread_policy(char** argv);

}  // namespace macromd
