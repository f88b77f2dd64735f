#pragma once
// The process-wide thread count (--threads N; default all cores), applied to TBB, OpenCV and GDAL.

namespace aerial_lift {

// n <= 0 means every core of the machine.
void setThreadCount(int n);
int threadCount();

}  // namespace aerial_lift
