// A SmootherStore that spills its records to a file, so that a walk of
// millions of steps is smoothed holding a few megabytes of records at a time
// (written in 4 MB blocks, read back in windows of as much), plus 8 bytes of
// index per step. The file is private to the run: an unnamed temporary file
// in a directory the caller names, gone when the store is.
#pragma once

#include "wns/nav/smoother.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace wns::nav {

class FileSmootherStore : public SmootherStore {
 public:
  /// directory empty: the system's temporary directory. ok() says whether the file opened.
  explicit FileSmootherStore(const std::string& directory = {});
  ~FileSmootherStore() override;
  FileSmootherStore(const FileSmootherStore&) = delete;
  FileSmootherStore& operator=(const FileSmootherStore&) = delete;

  bool ok() const { return fd_ >= 0; }
  const std::string& open_error() const { return open_error_; }
  std::string push(const SmootherRecord& record) override;
  std::size_t size() const override { return offsets_.size(); }
  std::string read(std::size_t k, SmootherRecord& record) override;
  /// Bytes written so far.
  std::uint64_t bytes() const { return end_; }

 private:
  std::string flush();
  /// Loads records up to about kWindowBytes ending at record k into window_ (one read).
  std::string load_window(std::size_t k);

  int fd_ = -1;
  std::string open_error_;
  std::vector<std::uint64_t> offsets_;  ///< of each record; offsets_[k + 1] or end_ closes it
  std::uint64_t end_ = 0;
  bool reading_ = false;
  std::vector<char> write_buffer_;
  std::vector<char> window_;  ///< records [window_first_, window_last_] as on file
  std::size_t window_first_ = 0;
  std::size_t window_last_ = 0;
  bool window_valid_ = false;
  std::vector<double> buffer_;
};

}  // namespace wns::nav
