#pragma once
// How far apart the cores this process runs on are: the round trip of a
// cache line between two threads (one flips a flag, the other answers),
// median of a few trials, in nanoseconds. A virtual machine's vCPUs can be
// moved by its host between runs; on this project's machine the round trip
// read 390–930 ns, and collocation on two threads gained less when it was
// slow (benchmarks/README.md, "Collocation on two threads"). The harness
// records it beside the results. NaN where there is one core.
namespace bench {

double core_round_trip_ns();

}  // namespace bench
