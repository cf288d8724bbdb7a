// A plain binary file that knows when it is damaged: magic, format version, byte-order
// mark, payload length, payload, FNV-1a checksum of the payload. Written under a
// temporary name, flushed to disk and renamed into place, so the file on disk is
// always the previous whole record or the new whole record (checkpoints rely on it).
// Values are native-endian: a record is read back by the build that wrote it.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace mps {

class BinaryRecordWriter {
 public:
  template <typename T>
  void put(const T& value) {
    const auto* bytes = reinterpret_cast<const char*>(&value);
    payload_.insert(payload_.end(), bytes, bytes + sizeof(T));
  }
  // A length, then the elements' bytes (trivially copyable T only).
  template <typename T>
  void put_array(const std::vector<T>& values) {
    put<std::uint64_t>(values.size());
    const auto* bytes = reinterpret_cast<const char*>(values.data());
    payload_.insert(payload_.end(), bytes, bytes + values.size() * sizeof(T));
  }
  void put_text(const std::string& text);
  // Throws std::runtime_error naming the file when it cannot be written whole (full disk,
  // unwritable folder); the file that was there before is then left as it was.
  void save(const std::string& path, const char (&magic)[8], std::uint32_t version) const;

 private:
  std::vector<char> payload_;
};

class BinaryRecordReader {
 public:
  // Throws InputError naming the file and the problem (missing, truncated, wrong magic or
  // version, checksum mismatch).
  BinaryRecordReader(const std::string& path, const char (&magic)[8], std::uint32_t version);

  template <typename T>
  T get() {
    T value;
    std::memcpy(static_cast<void*>(&value), take(sizeof(T)), sizeof(T));
    return value;
  }
  template <typename T>
  std::vector<T> get_array() {
    const std::uint64_t count = get<std::uint64_t>();
    if (count > (payload_.size() - offset_) / sizeof(T)) fail("an array claims more elements than the file holds");
    std::vector<T> values(count);
    if (count > 0) std::memcpy(static_cast<void*>(values.data()), take(count * sizeof(T)), count * sizeof(T));
    return values;
  }
  std::string get_text();
  // The payload must have been read to its end: a record with bytes left over is not ours.
  void finish() const;
  [[noreturn]] void fail(const std::string& problem) const;

 private:
  const char* take(std::size_t bytes);

  std::string path_;
  std::vector<char> payload_;
  std::size_t offset_ = 0;
};

}  // namespace mps
