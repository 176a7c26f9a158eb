#include "bench/process_usage.h"

#include <sys/resource.h>

namespace sylva {

namespace {

rusage selfUsage()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u;
}

} // namespace

long minorPageFaults()
{
    return selfUsage().ru_minflt;
}

long peakResidentKiB()
{
    return selfUsage().ru_maxrss; // Linux reports kilobytes
}

} // namespace sylva
