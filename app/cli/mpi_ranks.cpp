// The CLI's processes: one, or the MPI ranks when contourlab-cli was started by
// mpirun (and built with CONTOURLAB_MPI). MPI is initialised only under a launcher
// (its environment says so), so a plain `contourlab-cli` never starts MPI.
#include "commands.h"

#include <cstdio>
#include <cstdlib>

#ifdef CONTOURLAB_HAVE_MPI
#include <mpi.h>

#include <limits>
#include <stdexcept>
#endif

namespace cl::cli {

namespace {

#ifdef CONTOURLAB_HAVE_MPI
class MpiRanks : public Ranks {
 public:
  MpiRanks() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::vector<std::string> allGather(const std::string& mine) const override {
    if (mine.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::length_error("an MPI message beyond 2 GB");
    int n = static_cast<int>(mine.size());
    std::vector<int> sizes(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
    MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = static_cast<int>(total);
      total += sizes[r];
    }
    std::string all(static_cast<std::size_t>(total), '\0');
    MPI_Allgatherv(mine.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
    std::vector<std::string> out;
    for (int r = 0; r < size_; ++r) out.push_back(all.substr(static_cast<std::size_t>(offsets[r]), sizes[r]));
    return out;
  }

 private:
  int rank_ = 0, size_ = 1;
};

bool underLauncher() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

MpiRanks* g_mpi = nullptr;

void finishMpi() {
  delete g_mpi;
  g_mpi = nullptr;
  MPI_Finalize();
}
#endif

}  // namespace

void startRanks(int& argc, char**& argv) {
#ifdef CONTOURLAB_HAVE_MPI
  if (!underLauncher()) return;
  MPI_Init(&argc, &argv);
  g_mpi = new MpiRanks();
  std::atexit(finishMpi);
  // Rank 0 speaks for all: the others compute the same results silently.
  if (g_mpi->rank() != 0) {
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) {
      // Nothing to do: the rank still computes; it only cannot be silenced.
    }
  }
#else
  (void)argc;
  (void)argv;
#endif
}

const Ranks& cliRanks() {
#ifdef CONTOURLAB_HAVE_MPI
  if (g_mpi) return *g_mpi;
#endif
  static const Ranks one;
  return one;
}

}  // namespace cl::cli
