// Checkpoint files: named records of doubles, integers and text in one binary
// file, written atomically. Doubles are stored as their 8 IEEE-754 bytes, so a
// state read back is bit-for-bit the state written (docs/restart.md).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace nwt::app {

/// An in-memory checkpoint: records by name. The file layout (little-endian):
///   "NWTCKPT1" | uint64 record count | per record: uint32 name length, name,
///   uint8 type ('d' doubles, 'i' int64, 's' bytes), uint64 count, payload | "NWTCKEND".
class CheckpointFile {
 public:
  void putDoubles(const std::string& key, std::vector<double> v);
  void putDouble(const std::string& key, double v) { putDoubles(key, {v}); }
  void putInts(const std::string& key, std::vector<long long> v);
  void putInt(const std::string& key, long long v) { putInts(key, {v}); }
  void putString(const std::string& key, std::string v);

  bool has(const std::string& key) const { return records_.count(key) > 0; }
  /// The record `key`. Throws nwt::InputError (key "restart") naming the file and
  /// the record when it is missing or of another type (or, for the scalar getters,
  /// does not hold exactly one value).
  const std::vector<double>& getDoubles(const std::string& key) const;
  double getDouble(const std::string& key) const;
  const std::vector<long long>& getInts(const std::string& key) const;
  long long getInt(const std::string& key) const;
  const std::string& getString(const std::string& key) const;

  /// Writes the file atomically (writeFileAtomic). Throws std::runtime_error on I/O failure.
  void write(const std::string& path) const;
  /// Reads a file written by write(). Throws nwt::InputError (key "restart") for a
  /// missing, unreadable, truncated or foreign file.
  static CheckpointFile read(const std::string& path);
  /// The file it was read from ("" when built in memory).
  const std::string& origin() const { return origin_; }

 private:
  struct Record {
    char type = 'd';
    std::vector<double> d;
    std::vector<long long> i;
    std::string s;
  };
  const Record& get(const std::string& key, char type) const;
  std::map<std::string, Record> records_;
  std::string origin_;
};

}  // namespace nwt::app
