// What this process has cost the machine so far, from getrusage: for the benchmarks' cold figures and
// the memory that `sylva render --json` reports.
#pragma once

namespace sylva {

long minorPageFaults();   // minor page faults since the process started
long peakResidentKiB();   // the most resident memory the process has held, KiB (VmHWM)

} // namespace sylva
