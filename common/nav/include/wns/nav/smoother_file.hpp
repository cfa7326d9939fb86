// A SmootherStore that spills its records to a file, so that a walk of
// millions of steps is smoothed holding one record at a time (plus 8 bytes of
// index per step). The file is private to the run: an unnamed temporary file
// in a directory the caller names, gone when the store is.
#pragma once

#include "wns/nav/smoother.hpp"

#include <cstdint>
#include <cstdio>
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

  bool ok() const { return file_ != nullptr; }
  const std::string& open_error() const { return open_error_; }
  std::string push(const SmootherRecord& record) override;
  std::size_t size() const override { return offsets_.size(); }
  std::string read(std::size_t k, SmootherRecord& record) override;
  /// Bytes written so far.
  std::uint64_t bytes() const { return end_; }

 private:
  std::FILE* file_ = nullptr;
  std::string open_error_;
  std::vector<std::uint64_t> offsets_;
  std::uint64_t end_ = 0;
  bool reading_ = false;
  std::vector<double> buffer_;
};

}  // namespace wns::nav
