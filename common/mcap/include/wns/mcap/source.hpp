// Where a reader's bytes come from: a file, or memory (tests, the fuzzer).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wns::mcap {

class Source {
 public:
  virtual ~Source() = default;
  virtual std::uint64_t size() const = 0;
  /// Reads exactly n bytes at offset (the caller keeps offset + n <= size()); throws McapError kIo.
  virtual void read(std::uint64_t offset, std::size_t n, std::uint8_t* out) = 0;
};

class FileSource : public Source {
 public:
  /// Throws McapError kIo when the file cannot be opened.
  explicit FileSource(const std::string& path);
  ~FileSource() override;
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;
  std::uint64_t size() const override { return size_; }
  void read(std::uint64_t offset, std::size_t n, std::uint8_t* out) override;

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

class MemorySource : public Source {
 public:
  /// Does not copy: data must outlive the source.
  MemorySource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint64_t size() const override { return size_; }
  void read(std::uint64_t offset, std::size_t n, std::uint8_t* out) override;

 private:
  const std::uint8_t* data_;
  std::size_t size_;
};

}  // namespace wns::mcap
