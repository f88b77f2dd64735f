#include "mpi_block_queue.h"

#include <mpi.h>

#include <chrono>
#include <deque>
#include <mutex>
#include <thread>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr int kRequestTag = 1;  // worker -> rank 0: {block finished or -1, length of its failure message}
constexpr int kFailureTag = 2;  // worker -> rank 0: the failure message
constexpr int kAssignTag = 3;   // rank 0 -> worker: the next block, or -1

// Waits for `request` without spinning a core (Open MPI's blocking calls poll at full speed, and
// rank 0 trains blocks on the same cores as its dispatcher).
void waitIdly(MPI_Request& request, MPI_Status& status) {
  for (int done = 0;;) {
    MPI_Test(&request, &done, &status);
    if (done) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

class MpiBlockQueue : public BlockQueue {
 public:
  MpiBlockQueue() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw Error("MPI: this MPI library does not allow a dispatcher thread (MPI_THREAD_SERIALIZED)");
    }
  }
  ~MpiBlockQueue() override {
    // Left before wait() (an exception): the other ranks would wait for this one forever.
    if (!finalized_) MPI_Abort(MPI_COMM_WORLD, 1);
  }

  bool leads() const override { return rank_ == 0; }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  bool start(const std::vector<int>& blocks, bool cancelled) override {
    int count = cancelled ? -1 : static_cast<int>(blocks.size());
    MPI_Bcast(&count, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (count < 0) {
      finalize();
      return false;
    }
    if (rank_ == 0) {
      blocks_.assign(blocks.begin(), blocks.end());
      if (size_ > 1) dispatcher_ = std::thread([this] { dispatch(); });
    }
    return true;
  }

  int next() override {
    if (rank_ == 0) return take();
    int request[2] = {last_block_, static_cast<int>(last_failure_.size())};
    MPI_Send(request, 2, MPI_INT, 0, kRequestTag, MPI_COMM_WORLD);
    if (!last_failure_.empty())
      MPI_Send(last_failure_.data(), request[1], MPI_CHAR, 0, kFailureTag, MPI_COMM_WORLD);
    last_block_ = -1, last_failure_.clear();
    int block = -1;
    MPI_Recv(&block, 1, MPI_INT, 0, kAssignTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return block;
  }

  void finished(int block, const std::string& failure) override {
    if (rank_ == 0) {
      record(block, failure);
    } else {
      last_block_ = block, last_failure_ = failure;  // reported with the next request
    }
  }

  std::map<int, std::string> wait() override {
    if (dispatcher_.joinable()) dispatcher_.join();
    finalize();
    std::lock_guard<std::mutex> lock(mutex_);
    return failures_;
  }

 private:
  int take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (blocks_.empty()) return -1;
    const int block = blocks_.front();
    blocks_.pop_front();
    return block;
  }
  void record(int block, const std::string& failure) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure.empty()) failures_[block] = failure;
  }
  // Rank 0's dispatcher thread: answers requests until every other rank was told there is no more.
  void dispatch() {
    for (int released = 0; released < size_ - 1;) {
      int request[2];
      MPI_Request pending;
      MPI_Status status;
      MPI_Irecv(request, 2, MPI_INT, MPI_ANY_SOURCE, kRequestTag, MPI_COMM_WORLD, &pending);
      waitIdly(pending, status);
      if (request[1] > 0) {
        std::string failure(static_cast<std::size_t>(request[1]), '\0');
        MPI_Recv(failure.data(), request[1], MPI_CHAR, status.MPI_SOURCE, kFailureTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        record(request[0], failure);
      }
      int block = take();
      MPI_Send(&block, 1, MPI_INT, status.MPI_SOURCE, kAssignTag, MPI_COMM_WORLD);
      released += block < 0;
    }
  }
  void finalize() {
    MPI_Finalize();
    finalized_ = true;
  }

  int rank_ = 0, size_ = 1;
  bool finalized_ = false;
  std::thread dispatcher_;
  std::mutex mutex_;
  std::deque<int> blocks_;
  std::map<int, std::string> failures_;
  int last_block_ = -1;
  std::string last_failure_;
};

}  // namespace

std::unique_ptr<BlockQueue> makeMpiBlockQueue() { return std::make_unique<MpiBlockQueue>(); }

}  // namespace aerial_lift
