#include "wns/mcap/source.hpp"

#include "wns/mcap/records.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wns::mcap {

FileSource::FileSource(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw McapError(ErrorKind::kIo, "cannot open " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw McapError(ErrorKind::kIo, path + " is not a regular file");
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

FileSource::~FileSource() {
  if (fd_ >= 0) ::close(fd_);
}

void FileSource::read(std::uint64_t offset, std::size_t n, std::uint8_t* out) {
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, out + done, n - done, static_cast<off_t>(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      throw McapError(ErrorKind::kIo, "cannot read " + std::to_string(n) + " bytes at byte " + std::to_string(offset) +
                                          " of " + path_ +
                                          (got < 0 ? std::string(": ") + std::strerror(errno) : ": file shrank"));
    }
    done += static_cast<std::size_t>(got);
  }
}

void MemorySource::read(std::uint64_t offset, std::size_t n, std::uint8_t* out) {
  if (offset > size_ || n > size_ - offset) {
    throw McapError(ErrorKind::kIo, "read of " + std::to_string(n) + " bytes at byte " + std::to_string(offset) +
                                        " past the end of a " + std::to_string(size_) + "-byte buffer");
  }
  if (n > 0) std::memcpy(out, data_ + offset, n);
}

}  // namespace wns::mcap
