// Little-endian encoding of MCAP fields, and a bounds-checked cursor that
// throws McapError naming the field and the file offset instead of reading
// past its buffer.
#pragma once

#include "wns/mcap/records.hpp"

#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace wns::mcap::detail {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    out_.insert(out_.end(), p, p + size);
  }
  /// uint32 length, then the bytes.
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
  /// A map: uint32 byte length, then key, value, key, value ... (uint16,
  /// uint64 or string each).
  template <class K, class V>
  void map(const std::map<K, V>& m) {
    const std::size_t at = begin_length32();
    for (const auto& [k, v] : m) {
      field(k);
      field(v);
    }
    end_length32(at);
  }
  /// Reserves a uint32 byte length to be filled by end_length32.
  std::size_t begin_length32() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void end_length32(std::size_t at) { patch(at, out_.size() - at - 4, 4); }
  /// Starts a record: opcode and a uint64 length filled by end_record.
  std::size_t begin_record(Opcode op) {
    u8(static_cast<std::uint8_t>(op));
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t at) { patch(at, out_.size() - at - 8, 8); }

 private:
  void field(std::uint16_t v) { u16(v); }
  void field(std::uint64_t v) { u64(v); }
  void field(const std::string& s) { str(s); }
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void patch(std::size_t at, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
  }
  std::vector<std::uint8_t>& out_;
};

/// Reads fields of one record's content. base is the file offset of data[0],
/// what names the record ("Chunk at byte 1234") for error messages.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size, std::uint64_t base, std::string what)
      : data_(data), size_(size), base_(base), what_(std::move(what)) {}

  std::uint8_t u8(const char* field) { return static_cast<std::uint8_t>(le(field, 1)); }
  std::uint16_t u16(const char* field) { return static_cast<std::uint16_t>(le(field, 2)); }
  std::uint32_t u32(const char* field) { return static_cast<std::uint32_t>(le(field, 4)); }
  std::uint64_t u64(const char* field) { return le(field, 8); }
  std::string str(const char* field) {
    const std::uint32_t n = u32(field);
    need(field, n);
    if (n == 0) return {};
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  /// A uint32 (or uint64) length prefix, checked against what is left; returns
  /// a cursor over those bytes and moves past them.
  Cursor sub32(const char* field) { return sub(field, u32(field)); }
  Cursor sub64(const char* field) { return sub(field, u64(field)); }
  /// A map as ByteWriter::map writes it, into out; field names the map and
  /// each of its keys and values. A repeated key keeps its last value.
  template <class K, class V>
  void map(const char* field, std::map<K, V>& out) {
    Cursor c = sub32(field);
    std::map<K, V> m;
    while (!c.done()) {
      K k = c.read<K>(field);
      m[k] = c.read<V>(field);
    }
    out = std::move(m);
  }
  const std::uint8_t* here() const { return data_ + pos_; }
  std::size_t left() const { return size_ - pos_; }
  std::uint64_t offset() const { return base_ + pos_; }
  bool done() const { return pos_ == size_; }
  void skip_rest() { pos_ = size_; }
  const std::string& what() const { return what_; }

  void need(const char* field, std::uint64_t n) const {
    if (n > size_ - pos_) {
      throw McapError(ErrorKind::kBadLength, what_ + ": field '" + field + "' at byte " + std::to_string(base_ + pos_) +
                                                 " needs " + std::to_string(n) + " bytes but only " +
                                                 std::to_string(size_ - pos_) + " are left in the record");
    }
  }

 private:
  template <class T>
  T read(const char* field) {
    if constexpr (std::is_same_v<T, std::string>) {
      return str(field);
    } else if constexpr (std::is_same_v<T, std::uint16_t>) {
      return u16(field);
    } else {
      static_assert(std::is_same_v<T, std::uint64_t>, "a map holds uint16, uint64 or string");
      return u64(field);
    }
  }
  Cursor sub(const char* field, std::uint64_t n) {
    need(field, n);
    Cursor c(data_ + pos_, static_cast<std::size_t>(n), base_ + pos_, what_);
    pos_ += static_cast<std::size_t>(n);
    return c;
  }
  std::uint64_t le(const char* field, int n) {
    need(field, static_cast<std::uint64_t>(n));
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::uint64_t base_;
  std::string what_;
};

}  // namespace wns::mcap::detail
