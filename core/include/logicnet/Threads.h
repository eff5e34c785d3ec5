#pragma once
// Scheduling priority of the threads that run blocks.

namespace inet {

/// Gives the calling thread at least the scheduling niceness `niceness` (0 .. 19; higher is
/// nicer: the thread gets the cores only when threads of lower niceness do not want them). A
/// thread already as nice or nicer is left alone. An unprivileged process cannot make a thread
/// less nice again, so call it on threads that only compute. Returns false where threads have
/// no niceness of their own (systems other than Linux) or the call was refused.
bool lowerThisThreadPriority(int niceness);

}  // namespace inet
