#include "parallel/block_threads.hpp"

#include <algorithm>
#include <exception>
#include <numeric>
#include <thread>

#include <omp.h>

namespace gustwb::parallel {

BlockThreads::BlockThreads(const std::vector<std::size_t>& block_cells, int threads) {
  if (threads <= 1) return;
  // Greedy longest-processing-time assignment: the largest block first, each to the least
  // loaded slot (ties to the lower slot, so the assignment is the same on every run).
  std::vector<std::size_t> order(block_cells.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return block_cells[a] > block_cells[b]; });
  blocks_of_slot_.assign(std::size_t(threads), {});
  std::vector<std::size_t> load(std::size_t(threads), 0);
  for (std::size_t bi : order) {
    const auto slot = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());
    load[slot] += block_cells[bi];
    blocks_of_slot_[slot].push_back(bi);
  }
  for (auto& blocks : blocks_of_slot_) std::sort(blocks.begin(), blocks.end());
}

void BlockThreads::forEach(std::size_t blocks,
                           const std::function<void(std::size_t, int)>& work) const {
  std::vector<std::exception_ptr> error(blocks);
  if (blocks_of_slot_.empty()) {
    for (std::size_t bi = 0; bi < blocks; ++bi) try {
        work(bi, 0);
      } catch (...) {
        error[bi] = std::current_exception();
      }
    for (const auto& e : error)
      if (e) std::rethrow_exception(e);
    return;
  }
  const int n = int(blocks_of_slot_.size());
#pragma omp parallel num_threads(n)
  {
    const int slot = omp_get_thread_num();
    // A team smaller than asked for (OMP_THREAD_LIMIT) leaves the rest of the slots to thread 0.
    const int team = omp_get_num_threads();
    for (int s = slot; s < n; s += team)
      for (std::size_t bi : blocks_of_slot_[std::size_t(s)]) {
        if (bi >= blocks) continue;
        try {
          work(bi, s);
        } catch (...) {
          error[bi] = std::current_exception();
        }
      }
  }
  for (const auto& e : error)
    if (e) std::rethrow_exception(e);
}

double sumOverBlocks(const BlockThreads& threads, std::size_t blocks,
                     const std::function<double(std::size_t)>& part) {
  std::vector<double> parts(blocks, 0.0);
  threads.forEach(blocks, [&](std::size_t bi, int) { parts[bi] = part(bi); });
  double sum = 0.0;
  for (double p : parts) sum += p;
  return sum;
}

int hardwareThreads() {
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace gustwb::parallel
