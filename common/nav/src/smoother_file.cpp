#include "wns/nav/smoother_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace wns::nav {

namespace {

// A record on file: n (the state count, int64), then as doubles the filtered and the
// predicted nominal (13 each), the two augmented estimates (n - 9 each), the gain
// (n x n, column-major) and the upper triangle of M (n (n + 1) / 2, column by column).
constexpr int kNominalDoubles = 13;

void put_nominal(const WnsNominal& x, std::vector<double>& b) {
  b.insert(b.end(), {x.t_s, x.d_ne_m.x(), x.d_ne_m.y(), x.v_ne_mps.x(), x.v_ne_mps.y(), x.heading_rad,
                     x.step_length_correction_m, x.gyro_bias_radps, x.clock_bias_m, x.clock_drift_mps, x.step_length_m,
                     x.step_frequency_hz, x.step_duration_s});
}

/// The nominal at d; returns what follows it.
const double* get_nominal(const double* d, WnsNominal& x) {
  x.t_s = d[0];
  x.d_ne_m = Vec2(d[1], d[2]);
  x.v_ne_mps = Vec2(d[3], d[4]);
  x.heading_rad = d[5];
  x.step_length_correction_m = d[6];
  x.gyro_bias_radps = d[7];
  x.clock_bias_m = d[8];
  x.clock_drift_mps = d[9];
  x.step_length_m = d[10];
  x.step_frequency_hz = d[11];
  x.step_duration_s = d[12];
  return d + kNominalDoubles;
}

std::size_t record_doubles(std::int64_t n) {
  return static_cast<std::size_t>(2 * kNominalDoubles + 2 * (n - kStateSize) + n * n + n * (n + 1) / 2);
}

}  // namespace

FileSmootherStore::FileSmootherStore(const std::string& directory) {
  std::string dir = directory;
  if (dir.empty()) {
    const char* tmp = std::getenv("TMPDIR");
    dir = tmp && *tmp ? tmp : "/tmp";
  }
  std::string path = dir + "/wns-smoother-XXXXXX";
  const int fd = ::mkstemp(path.data());
  if (fd < 0) {
    open_error_ = dir + ": cannot create the smoother's record file: " + std::strerror(errno);
    return;
  }
  ::unlink(path.c_str());  // unnamed: removed when closed, whatever ends the run
  file_ = ::fdopen(fd, "w+b");
  if (!file_) {
    open_error_ = path + ": " + std::strerror(errno);
    ::close(fd);
  }
}

FileSmootherStore::~FileSmootherStore() {
  if (file_) std::fclose(file_);
}

std::string FileSmootherStore::push(const SmootherRecord& r) {
  if (!file_) return open_error_;
  if (reading_) return "smoother record file: a record pushed after reading began";
  const std::int64_t n = r.gain.rows();
  buffer_.clear();
  put_nominal(r.filtered, buffer_);
  put_nominal(r.predicted, buffer_);
  buffer_.insert(buffer_.end(), r.augmented_filtered.data(), r.augmented_filtered.data() + r.augmented_filtered.size());
  buffer_.insert(buffer_.end(), r.augmented_predicted.data(),
                 r.augmented_predicted.data() + r.augmented_predicted.size());
  buffer_.insert(buffer_.end(), r.gain.data(), r.gain.data() + r.gain.size());
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i <= j; ++i) buffer_.push_back(r.conditional(i, j));
  if (buffer_.size() != record_doubles(n)) return "smoother record: sizes disagree with its gain";
  if (std::fwrite(&n, sizeof n, 1, file_) != 1 ||
      std::fwrite(buffer_.data(), sizeof(double), buffer_.size(), file_) != buffer_.size()) {
    return std::string("smoother record file: write failed: ") + std::strerror(errno);
  }
  offsets_.push_back(end_);
  end_ += sizeof n + sizeof(double) * buffer_.size();
  return {};
}

std::string FileSmootherStore::read(std::size_t k, SmootherRecord& r) {
  if (!file_) return open_error_;
  if (k >= offsets_.size()) return "smoother record " + std::to_string(k) + " not stored";
  if (!reading_ && std::fflush(file_) != 0) return std::string("smoother record file: ") + std::strerror(errno);
  reading_ = true;
  std::int64_t n = 0;
  const std::string where = "smoother record file, record " + std::to_string(k);
  if (::fseeko(file_, static_cast<off_t>(offsets_[k]), SEEK_SET) != 0 || std::fread(&n, sizeof n, 1, file_) != 1 ||
      n < kStateSize || n > 4096) {
    return where + ": unreadable";
  }
  buffer_.resize(record_doubles(n));
  if (std::fread(buffer_.data(), sizeof(double), buffer_.size(), file_) != buffer_.size()) {
    return where + ": short read";
  }
  const double* d = get_nominal(buffer_.data(), r.filtered);
  d = get_nominal(d, r.predicted);
  const Eigen::Index k_aug = n - kStateSize;
  r.augmented_filtered = Eigen::Map<const Eigen::VectorXd>(d, k_aug);
  d += k_aug;
  r.augmented_predicted = Eigen::Map<const Eigen::VectorXd>(d, k_aug);
  d += k_aug;
  r.gain = Eigen::Map<const Eigen::MatrixXd>(d, n, n);
  d += n * n;
  r.conditional.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = 0; i <= j; ++i) r.conditional(i, j) = r.conditional(j, i) = *d++;
  return {};
}

}  // namespace wns::nav
