#include "parallel/ranks.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <numeric>

// The C interface only (Open MPI and MPICH would otherwise pull in their removed C++ bindings).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

namespace gustwb::parallel {

namespace {

bool mpiRunning() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}

}  // namespace

const Ranks& Ranks::world() {
  static const Ranks world = [] {
    if (!mpiRunning()) return Ranks(0, 1, false);
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return Ranks(rank, size, true);
  }();
  return world;
}

const Ranks& Ranks::single() {
  static const Ranks one(0, 1, false);
  return one;
}

namespace {

// Each rank's count of doubles in a gather of per-block data and where its section begins in the
// rank-ordered whole (each rank's section holds its blocks in block order).
struct RankSections {
  std::vector<int> counts, displacements;
  std::size_t total = 0;
};

RankSections rankSections(const std::vector<int>& owner,
                          const std::vector<std::vector<double>>& data, int ranks) {
  RankSections s;
  s.counts.assign(std::size_t(ranks), 0);
  s.displacements.assign(std::size_t(ranks), 0);
  for (std::size_t b = 0; b < data.size(); ++b)
    s.counts[std::size_t(owner[b])] += int(data[b].size());
  for (int r = 1; r < ranks; ++r)
    s.displacements[std::size_t(r)] =
        s.displacements[std::size_t(r - 1)] + s.counts[std::size_t(r - 1)];
  s.total = std::size_t(s.displacements.back() + s.counts.back());
  return s;
}

// This rank's blocks in block order in one buffer; with `release`, each block's own freed as it is
// packed (so that it is held once, not twice).
std::vector<double> packOwn(const std::vector<int>& owner, std::vector<std::vector<double>>& data,
                            int rank, bool release) {
  std::size_t n = 0;
  for (std::size_t b = 0; b < data.size(); ++b)
    if (owner[b] == rank) n += data[b].size();
  std::vector<double> mine;
  mine.reserve(n);
  for (std::size_t b = 0; b < data.size(); ++b) {
    if (owner[b] != rank) continue;
    mine.insert(mine.end(), data[b].begin(), data[b].end());
    if (release) std::vector<double>().swap(data[b]);
  }
  return mine;
}

// Each block's data from the rank-ordered whole.
void unpackBlocks(const std::vector<int>& owner, const std::vector<double>& all,
                  const RankSections& sections, std::vector<std::vector<double>>& data) {
  std::vector<std::size_t> at(sections.displacements.begin(), sections.displacements.end());
  for (std::size_t b = 0; b < data.size(); ++b) {
    std::size_t& from = at[std::size_t(owner[b])];
    std::copy_n(all.begin() + std::ptrdiff_t(from), data[b].size(), data[b].begin());
    from += data[b].size();
  }
}

}  // namespace

void Ranks::shareBlocks(const std::vector<int>& owner,
                        std::vector<std::vector<double>>& data) const {
  if (!distributed()) return;
  const double t0 = MPI_Wtime();
  const RankSections sections = rankSections(owner, data, size_);
  const std::vector<double> mine = packOwn(owner, data, rank_, false);
  std::vector<double> all(sections.total);
  MPI_Allgatherv(mine.data(), int(mine.size()), MPI_DOUBLE, all.data(), sections.counts.data(),
                 sections.displacements.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  unpackBlocks(owner, all, sections, data);
  shared_seconds_ += MPI_Wtime() - t0;
}

void Ranks::gatherBlocks(const std::vector<int>& owner,
                         std::vector<std::vector<double>>& data) const {
  if (!distributed()) return;
  const double t0 = MPI_Wtime();
  const bool root = rank_ == 0;
  // Rank 0 sizes the gather by its blocks' sizes; the others send theirs and keep nothing.
  RankSections sections;
  if (root) sections = rankSections(owner, data, size_);
  const std::vector<double> mine = packOwn(owner, data, rank_, !root);
  std::vector<double> all(sections.total);
  MPI_Gatherv(mine.data(), int(mine.size()), MPI_DOUBLE, all.data(), sections.counts.data(),
              sections.displacements.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (root) unpackBlocks(owner, all, sections, data);
  shared_seconds_ += MPI_Wtime() - t0;
}

std::vector<double> Ranks::gather(double value) const {
  std::vector<std::vector<double>> each(std::size_t(size_), std::vector<double>(1, 0.0));
  std::vector<int> owner(static_cast<std::size_t>(size_));
  std::iota(owner.begin(), owner.end(), 0);
  each[std::size_t(rank_)][0] = value;
  shareBlocks(owner, each);
  std::vector<double> out;
  for (const auto& v : each) out.push_back(v[0]);
  return out;
}

void Ranks::exchange(const std::vector<std::vector<double>>& send,
                     std::vector<std::vector<double>>& recv) const {
  if (!distributed()) return;
  const double t0 = MPI_Wtime();
  std::vector<MPI_Request> requests;
  requests.reserve(2 * std::size_t(size_));
  for (int r = 0; r < size_; ++r) {
    auto& in = recv[std::size_t(r)];
    if (r == rank_ || in.empty()) continue;
    requests.emplace_back();
    MPI_Irecv(in.data(), int(in.size()), MPI_DOUBLE, r, 0, MPI_COMM_WORLD, &requests.back());
  }
  for (int r = 0; r < size_; ++r) {
    const auto& out = send[std::size_t(r)];
    if (r == rank_ || out.empty()) continue;
    requests.emplace_back();
    MPI_Isend(out.data(), int(out.size()), MPI_DOUBLE, r, 0, MPI_COMM_WORLD, &requests.back());
  }
  MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  halo_seconds_ += MPI_Wtime() - t0;
}

void Ranks::barrier() const {
  if (!distributed()) return;
  const double t0 = MPI_Wtime();
  MPI_Barrier(MPI_COMM_WORLD);
  shared_seconds_ += MPI_Wtime() - t0;
}

bool Ranks::any(bool flag) const {
  if (!distributed()) return flag;
  const double t0 = MPI_Wtime();
  int mine = flag ? 1 : 0, result = 0;
  MPI_Allreduce(&mine, &result, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  shared_seconds_ += MPI_Wtime() - t0;
  return result != 0;
}

void Ranks::broadcast(std::vector<double>& values) const {
  if (!distributed()) return;
  const double t0 = MPI_Wtime();
  MPI_Bcast(values.data(), int(values.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  shared_seconds_ += MPI_Wtime() - t0;
}

void Ranks::broadcast(std::string& text) const {
  if (!distributed()) return;
  const double t0 = MPI_Wtime();
  unsigned long long length = text.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(std::size_t(length));
  MPI_Bcast(text.data(), int(length), MPI_CHAR, 0, MPI_COMM_WORLD);
  shared_seconds_ += MPI_Wtime() - t0;
}

void Ranks::abort(int status) const {
  std::fflush(nullptr);  // what this rank said last (the error) before MPI ends every rank
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

MpiSession::MpiSession(int& argc, char**& argv) {
  // Started by a launcher (Open MPI's mpirun, or a PMI/PMIx one: MPICH, Slurm's srun): one rank
  // of many. Otherwise MPI is not started at all, and the run is one rank without it.
  const bool launched =
      std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (!launched || mpiRunning()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started_ = true;
}

MpiSession::~MpiSession() {
  if (started_ && mpiRunning()) MPI_Finalize();
}

std::vector<int> balanceBlocks(const std::vector<std::size_t>& block_cells, int parts) {
  std::vector<int> owner(block_cells.size(), 0);
  if (parts <= 1) return owner;
  std::vector<std::size_t> order(block_cells.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return block_cells[a] > block_cells[b]; });
  std::vector<std::size_t> load(std::size_t(parts), 0);
  for (std::size_t bi : order) {
    const auto part = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());
    load[part] += block_cells[bi];
    owner[bi] = int(part);
  }
  return owner;
}

}  // namespace gustwb::parallel
