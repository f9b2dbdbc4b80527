// The processes that share a batch of independent runs (a study's cases, a tune's
// evaluations). Without MPI there is one; `mpirun -np N contourlab-cli ...` gives N
// (app/cli/mpi_ranks.cpp). The core only needs this one exchange, so it stays free
// of MPI: every rank computes the items it owns (item i belongs to rank i % size),
// packs them into bytes, and allGather() hands everyone every rank's bytes, after
// which all ranks hold the same results and continue identically.
#pragma once

#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

namespace cl {

class Ranks {
 public:
  virtual ~Ranks() = default;
  virtual int rank() const { return 0; }
  virtual int size() const { return 1; }
  // Called by every rank with its bytes; returns all ranks' bytes in rank order.
  virtual std::vector<std::string> allGather(const std::string& mine) const { return {mine}; }
  bool owns(std::size_t item) const { return static_cast<int>(item % static_cast<std::size_t>(size())) == rank(); }
};

// Bytes for allGather(): numbers bit for bit (infinities and NaN included) and strings.
class Packer {
 public:
  void num(double v) { out_.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void str(const std::string& s) {
    num(static_cast<double>(s.size()));
    out_ += s;
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::string& bytes) : in_(bytes) {}
  bool done() const { return at_ >= in_.size(); }
  double num() {
    double v = 0;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string str() {
    const auto n = static_cast<std::size_t>(num());
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace cl
