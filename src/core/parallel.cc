#include "aerial_lift/core/parallel.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <memory>
#include <opencv2/core.hpp>

namespace aerial_lift {
namespace {
std::unique_ptr<tbb::global_control> g_control;
int g_threads = 0;
}  // namespace

void setThreadCount(int n) {
  const int cores = tbb::info::default_concurrency();
  g_threads = n <= 0 ? cores : n;
  g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                    static_cast<size_t>(g_threads));
  cv::setNumThreads(g_threads);
}

int threadCount() { return g_threads > 0 ? g_threads : tbb::info::default_concurrency(); }

}  // namespace aerial_lift
