#include "parallel/block_threads.hpp"

#include <algorithm>
#include <exception>

#include <omp.h>

namespace gustwb::parallel {

BlockThreads::BlockThreads(const std::vector<std::size_t>& block_cells, int threads,
                           const Ranks& ranks, std::vector<int> owner)
    : threads_(std::max(threads, 1)), ranks_(&ranks), owner_(std::move(owner)) {
  if (ranks.distributed() && owner_.empty()) owner_ = balanceBlocks(block_cells, ranks.size());
  if (!ranks.distributed()) owner_.clear();
  if (threads_ == 1 && owner_.empty()) return;
  const std::vector<int> slot = threadSlots(block_cells, threads_, owner_);
  blocks_of_slot_.assign(std::size_t(threads_), {});
  for (std::size_t bi = 0; bi < block_cells.size(); ++bi)
    if (owns(bi)) blocks_of_slot_[std::size_t(slot[bi])].push_back(bi);
}

std::vector<int> threadSlots(const std::vector<std::size_t>& block_cells, int threads,
                             const std::vector<int>& owner) {
  std::vector<int> slot(block_cells.size(), 0);
  const int ranks = owner.empty() ? 1 : *std::max_element(owner.begin(), owner.end()) + 1;
  for (int r = 0; r < ranks; ++r) {
    // Rank r's blocks, in block order, balanced over its threads as the ranks are.
    std::vector<std::size_t> mine, cells;
    for (std::size_t bi = 0; bi < block_cells.size(); ++bi)
      if (owner.empty() || owner[bi] == r) {
        mine.push_back(bi);
        cells.push_back(block_cells[bi]);
      }
    const std::vector<int> s = balanceBlocks(cells, threads);
    for (std::size_t n = 0; n < mine.size(); ++n) slot[mine[n]] = s[n];
  }
  return slot;
}

void BlockThreads::forEach(std::size_t blocks,
                           const std::function<void(std::size_t, int)>& work) const {
  std::vector<std::exception_ptr> error(blocks);
  auto run = [&](std::size_t bi, int slot) {
    try {
      work(bi, slot);
    } catch (...) {
      error[bi] = std::current_exception();
    }
  };
  if (blocks_of_slot_.empty()) {
    for (std::size_t bi = 0; bi < blocks; ++bi) run(bi, 0);
  } else if (threads_ == 1) {
    for (std::size_t bi : blocks_of_slot_.front())
      if (bi < blocks) run(bi, 0);
  } else {
    const int n = threads_;
#pragma omp parallel num_threads(n)
    {
      // A team smaller than asked for (OMP_THREAD_LIMIT) leaves the rest of the slots to the
      // threads it has; a slot is still worked by one thread only.
      const int team = omp_get_num_threads();
      for (int s = omp_get_thread_num(); s < n; s += team)
        for (std::size_t bi : blocks_of_slot_[std::size_t(s)])
          if (bi < blocks) run(bi, s);
    }
  }
  for (const auto& e : error)
    if (e) std::rethrow_exception(e);
}

double sumOverBlocks(const BlockThreads& threads, std::size_t blocks,
                     const std::function<double(std::size_t)>& part) {
  std::vector<std::vector<double>> parts(blocks, std::vector<double>(1, 0.0));
  threads.forEach(blocks, [&](std::size_t bi, int) { parts[bi][0] = part(bi); });
  threads.ranks().shareBlocks(threads.owner(), parts);
  double sum = 0.0;
  for (const auto& p : parts) sum += p[0];
  return sum;
}

}  // namespace gustwb::parallel
