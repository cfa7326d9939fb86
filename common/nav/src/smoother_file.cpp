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

constexpr std::size_t kBlockBytes = 4u << 20;

/// Writes all of [data, data + size) at the file's end; an empty string, or what went wrong.
std::string write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::string("smoother record file: write failed: ") + std::strerror(errno);
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return {};
}

}  // namespace

FileSmootherStore::FileSmootherStore(const std::string& directory) {
  std::string dir = directory;
  if (dir.empty()) {
    const char* tmp = std::getenv("TMPDIR");
    dir = tmp && *tmp ? tmp : "/tmp";
  }
  std::string path = dir + "/wns-smoother-XXXXXX";
  fd_ = ::mkstemp(path.data());
  if (fd_ < 0) {
    open_error_ = dir + ": cannot create the smoother's record file: " + std::strerror(errno);
    return;
  }
  ::unlink(path.c_str());  // unnamed: removed when closed, whatever ends the run
  write_buffer_.reserve(kBlockBytes);
}

FileSmootherStore::~FileSmootherStore() {
  if (fd_ >= 0) ::close(fd_);
}

std::string FileSmootherStore::flush() {
  const std::string error = write_all(fd_, write_buffer_.data(), write_buffer_.size());
  write_buffer_.clear();
  return error;
}

std::string FileSmootherStore::push(const SmootherRecord& r) {
  if (fd_ < 0) return open_error_;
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
  const std::size_t bytes = sizeof n + sizeof(double) * buffer_.size();
  if (write_buffer_.size() + bytes > kBlockBytes && !write_buffer_.empty()) {
    const std::string error = flush();
    if (!error.empty()) return error;
  }
  const char* head = reinterpret_cast<const char*>(&n);
  write_buffer_.insert(write_buffer_.end(), head, head + sizeof n);
  const char* body = reinterpret_cast<const char*>(buffer_.data());
  write_buffer_.insert(write_buffer_.end(), body, body + sizeof(double) * buffer_.size());
  offsets_.push_back(end_);
  end_ += bytes;
  return {};
}

std::string FileSmootherStore::load_window(std::size_t k) {
  // Backward reading: the window ends at k and reaches back as far as kBlockBytes allows.
  const auto record_end = [&](std::size_t i) { return i + 1 < offsets_.size() ? offsets_[i + 1] : end_; };
  std::size_t first = k;
  while (first > 0 && record_end(k) - offsets_[first - 1] <= kBlockBytes) --first;
  const std::uint64_t begin = offsets_[first];
  const std::size_t size = static_cast<std::size_t>(record_end(k) - begin);
  window_.resize(size);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t got = ::pread(fd_, window_.data() + done, size - done, static_cast<off_t>(begin + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      window_valid_ = false;
      return "smoother record file, record " + std::to_string(k) + ": short read";
    }
    done += static_cast<std::size_t>(got);
  }
  window_first_ = first;
  window_last_ = k;
  window_valid_ = true;
  return {};
}

std::string FileSmootherStore::read(std::size_t k, SmootherRecord& r) {
  if (fd_ < 0) return open_error_;
  if (k >= offsets_.size()) return "smoother record " + std::to_string(k) + " not stored";
  if (!reading_) {
    const std::string error = flush();
    if (!error.empty()) return error;
    reading_ = true;
  }
  if (!window_valid_ || k < window_first_ || k > window_last_) {
    const std::string error = load_window(k);
    if (!error.empty()) return error;
  }
  const char* at = window_.data() + (offsets_[k] - offsets_[window_first_]);
  std::int64_t n = 0;
  std::memcpy(&n, at, sizeof n);
  if (n < kStateSize || n > 4096) return "smoother record file, record " + std::to_string(k) + ": unreadable";
  buffer_.resize(record_doubles(n));
  std::memcpy(buffer_.data(), at + sizeof n, sizeof(double) * buffer_.size());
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
