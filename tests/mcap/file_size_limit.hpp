// A full disk on a plain file: the file size limit of the process
// (RLIMIT_FSIZE) makes write(2) stop short at a chosen byte and then fail
// (EFBIG), as a filling disk does (ENOSPC).
#pragma once

#include <gtest/gtest.h>

#include <csignal>
#include <cstdint>

#include <sys/resource.h>

namespace wns::test {

/// Limits the size of the files this process writes while in scope.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(std::uint64_t bytes) {
    std::signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails instead of killing the process
    getrlimit(RLIMIT_FSIZE, &saved_);
    rlimit limit = saved_;
    limit.rlim_cur = static_cast<rlim_t>(bytes);
    EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &limit), 0);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &saved_); }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
};

}  // namespace wns::test
