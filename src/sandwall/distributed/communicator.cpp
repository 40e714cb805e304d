#include "sandwall/distributed/communicator.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#if SANDWALL_HAVE_MPI
#include <mpi.h>
#endif

namespace sandwall {

bool Communicator::launched_by_mpi_launcher() {
  // Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE, PMIx-based launchers PMIX_RANK,
  // MPICH's Hydra PMI_SIZE.
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}

int Communicator::launcher_process_count() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) return std::max(1, std::atoi(value));
  return 1;
}

#if SANDWALL_HAVE_MPI

namespace {
int checked_count(std::size_t bytes) {
  if (bytes > static_cast<std::size_t>(2147483647))
    throw std::length_error("a message between ranks exceeds 2 GiB; use more ranks");
  return static_cast<int>(bytes);
}
}  // namespace

Communicator::Communicator(int& argc, char**& argv) {
  int provided = 0;
  // Each rank runs its own OpenMP team; only the main thread calls MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Communicator::~Communicator() { MPI_Finalize(); }

void Communicator::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

double Communicator::max(double local) const {
  double global = local;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return global;
}

double Communicator::min(double local) const {
  double global = local;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return global;
}

bool Communicator::any(bool local) const {
  int l = local ? 1 : 0, g = 0;
  MPI_Allreduce(&l, &g, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return g != 0;
}

std::uint64_t Communicator::sum(std::uint64_t local) const {
  std::uint64_t global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  return global;
}

std::vector<std::vector<char>> Communicator::all_to_all(const std::vector<std::vector<char>>& send) const {
  std::vector<int> send_counts(size_), receive_counts(size_), send_offsets(size_), receive_offsets(size_);
  std::vector<char> flat;
  for (int r = 0; r < size_; ++r) {
    send_counts[r] = checked_count(send[r].size());
    send_offsets[r] = checked_count(flat.size());
    flat.insert(flat.end(), send[r].begin(), send[r].end());
  }
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    receive_offsets[r] = checked_count(total);
    total += static_cast<std::size_t>(receive_counts[r]);
  }
  std::vector<char> received(total);
  MPI_Alltoallv(flat.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, received.data(), receive_counts.data(),
                receive_offsets.data(), MPI_BYTE, MPI_COMM_WORLD);
  std::vector<std::vector<char>> by_rank(size_);
  for (int r = 0; r < size_; ++r)
    by_rank[r].assign(received.begin() + receive_offsets[r], received.begin() + receive_offsets[r] + receive_counts[r]);
  return by_rank;
}

std::vector<std::vector<char>> Communicator::all_gather(const std::vector<char>& local) const {
  int count = checked_count(local.size());
  std::vector<int> counts(size_), offsets(size_);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[r] = checked_count(total);
    total += static_cast<std::size_t>(counts[r]);
  }
  std::vector<char> gathered(total);
  MPI_Allgatherv(local.data(), count, MPI_BYTE, gathered.data(), counts.data(), offsets.data(), MPI_BYTE,
                 MPI_COMM_WORLD);
  std::vector<std::vector<char>> by_rank(size_);
  for (int r = 0; r < size_; ++r)
    by_rank[r].assign(gathered.begin() + offsets[r], gathered.begin() + offsets[r] + counts[r]);
  return by_rank;
}

void Communicator::exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& receive) const {
  constexpr int kGhostTag = 17;
  std::vector<MPI_Request> requests;
  for (int r = 0; r < size_; ++r)
    if (!receive[r].empty()) {
      requests.emplace_back();
      MPI_Irecv(receive[r].data(), checked_count(receive[r].size()), MPI_BYTE, r, kGhostTag, MPI_COMM_WORLD,
                &requests.back());
    }
  for (int r = 0; r < size_; ++r)
    if (!send[r].empty()) {
      requests.emplace_back();
      MPI_Isend(send[r].data(), checked_count(send[r].size()), MPI_BYTE, r, kGhostTag, MPI_COMM_WORLD,
                &requests.back());
    }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
}

void Communicator::abort(const std::string& message, int code) const {
  std::fprintf(stderr, "sandwall (rank %d of %d): %s\n", rank_, size_, message.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#endif  // SANDWALL_HAVE_MPI

}  // namespace sandwall
