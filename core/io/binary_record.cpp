#include "io/binary_record.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "model/errors.hpp"

namespace mps {

namespace {

// Marks the byte order of the machine that wrote the record.
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
// magic (8) + version (4) + byte-order mark (4) + payload length (8).
constexpr std::size_t kHeaderBytes = 24;

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= static_cast<unsigned char>(data[i]);
    hash *= 1099511628211ull;
  }
  return hash;
}

std::string system_error_text() { return std::strerror(errno); }

// write() until all is written: a full disk shows as a short write or ENOSPC.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t done = ::write(fd, data, size);
    if (done < 0 && errno == EINTR) continue;
    if (done <= 0) return false;
    data += done;
    size -= static_cast<std::size_t>(done);
  }
  return true;
}

template <typename T>
void append(std::vector<char>& bytes, const T& value) {
  const auto* p = reinterpret_cast<const char*>(&value);
  bytes.insert(bytes.end(), p, p + sizeof(T));
}

}  // namespace

void BinaryRecordWriter::put_text(const std::string& text) {
  put<std::uint64_t>(text.size());
  payload_.insert(payload_.end(), text.begin(), text.end());
}

void BinaryRecordWriter::save(const std::string& path, const char (&magic)[8], std::uint32_t version) const {
  std::vector<char> file(magic, magic + 8);
  append(file, version);
  append(file, kByteOrderMark);
  append(file, static_cast<std::uint64_t>(payload_.size()));
  file.insert(file.end(), payload_.begin(), payload_.end());
  append(file, fnv1a(payload_.data(), payload_.size()));

  const std::filesystem::path target(path);
  const std::string temporary = (target.parent_path() / ("." + target.filename().string() + ".tmp")).string();
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + system_error_text());
  // fsync before the rename: after a crash the name points at a whole record, never at a hole.
  const bool written = write_all(fd, file.data(), file.size()) && ::fsync(fd) == 0;
  const std::string why = written ? "" : system_error_text();
  if (::close(fd) != 0 || !written) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + path + ": " + (why.empty() ? system_error_text() : why) +
                             " (an earlier one, if any, is kept)");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string rename_why = system_error_text();
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + path + ": " + rename_why + " (an earlier one, if any, is kept)");
  }
}

BinaryRecordReader::BinaryRecordReader(const std::string& path, const char (&magic)[8], std::uint32_t version)
    : path_(path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (missing or unreadable)");
  const std::vector<char> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (file.size() < kHeaderBytes + sizeof(std::uint64_t)) fail("truncated (shorter than its header)");
  if (std::memcmp(file.data(), magic, 8) != 0) fail("not a file of this kind (wrong magic bytes)");
  std::uint32_t file_version = 0, mark = 0;
  std::uint64_t length = 0;
  std::memcpy(&file_version, file.data() + 8, 4);
  std::memcpy(&mark, file.data() + 12, 4);
  std::memcpy(&length, file.data() + 16, 8);
  if (mark != kByteOrderMark) fail("written on a machine of the other byte order");
  if (file_version != version) {
    fail("format version " + std::to_string(file_version) + ", this build reads version " + std::to_string(version));
  }
  if (length != file.size() - kHeaderBytes - sizeof(std::uint64_t)) {
    fail("truncated or padded (the header announces " + std::to_string(length) + " bytes of payload, the file holds " +
         std::to_string(file.size() - kHeaderBytes - sizeof(std::uint64_t)) + ")");
  }
  payload_.assign(file.begin() + kHeaderBytes, file.begin() + static_cast<long>(kHeaderBytes + length));
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, file.data() + kHeaderBytes + length, sizeof(checksum));
  if (checksum != fnv1a(payload_.data(), payload_.size())) fail("damaged (checksum mismatch)");
}

const char* BinaryRecordReader::take(std::size_t bytes) {
  if (bytes > payload_.size() - offset_) fail("ends early at byte " + std::to_string(kHeaderBytes + offset_));
  const char* p = payload_.data() + offset_;
  offset_ += bytes;
  return p;
}

std::string BinaryRecordReader::get_text() {
  const std::vector<char> chars = get_array<char>();
  return std::string(chars.begin(), chars.end());
}

void BinaryRecordReader::finish() const {
  if (offset_ != payload_.size()) fail("has " + std::to_string(payload_.size() - offset_) + " unread bytes at its end");
}

void BinaryRecordReader::fail(const std::string& problem) const { throw InputError(path_ + ": " + problem); }

}  // namespace mps
