#pragma once
// How far apart the cores this process runs on are: the round trip of a
// cache line between two threads (one flips a flag, the other answers),
// median of a few trials, in nanoseconds. A virtual machine's vCPUs can be
// placed on neighbouring cores (about 50–100 ns) or on cores that share no
// cache (300 ns and more) and moved between the two; the second halves
// what fine-grained parallel work (collocation on 2 threads) gains. The
// harness records it beside the results. NaN where there is one core.
namespace bench {

double core_round_trip_ns();

}  // namespace bench
