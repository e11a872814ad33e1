// The most memory this process has held (its peak resident set, VmHWM of /proc/self/status on
// Linux) [bytes]; 0 where the system does not say. The per-rank line at the end of a run under
// mpirun reports it: a rank's share of the grid's storage.
#pragma once

#include <cstddef>

namespace gustwb {

std::size_t peakResidentBytes();

}  // namespace gustwb
