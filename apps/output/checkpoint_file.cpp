#include "nwt/output/checkpoint_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "nwt/bem/error.h"
#include "nwt/output/atomic_file.h"

namespace nwt::app {
namespace {

constexpr char kMagic[] = "NWTCKPT1";
constexpr char kEnd[] = "NWTCKEND";
static_assert(sizeof(double) == 8 && sizeof(long long) == 8, "8-byte doubles and integers");

bool littleEndian() {
  const std::uint32_t one = 1;
  unsigned char b;
  std::memcpy(&b, &one, 1);
  return b == 1;
}

template <class T>
void putRaw(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : b_(bytes), path_(path) {}
  template <class T>
  T raw() {
    T v;
    need(sizeof v);
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::string bytes(std::uint64_t n) {
    need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void need(std::uint64_t n) const {
    if (n > b_.size() - pos_) fail("the file is truncated");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError("restart", "checkpoint `" + path_ + "`: " + why);
  }

 private:
  const std::string& b_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

}  // namespace

void CheckpointFile::putDoubles(const std::string& key, std::vector<double> v) {
  Record r;
  r.type = 'd';
  r.d = std::move(v);
  records_[key] = std::move(r);
}

void CheckpointFile::putInts(const std::string& key, std::vector<long long> v) {
  Record r;
  r.type = 'i';
  r.i = std::move(v);
  records_[key] = std::move(r);
}

void CheckpointFile::putString(const std::string& key, std::string v) {
  Record r;
  r.type = 's';
  r.s = std::move(v);
  records_[key] = std::move(r);
}

const CheckpointFile::Record& CheckpointFile::get(const std::string& key, char type) const {
  const auto it = records_.find(key);
  const std::string where = "checkpoint `" + (origin_.empty() ? std::string("(memory)") : origin_) + "`";
  if (it == records_.end()) throw InputError("restart", where + " has no record `" + key + "`");
  if (it->second.type != type)
    throw InputError("restart", where + ": record `" + key + "` has type '" + it->second.type + "', expected '" +
                                    type + "'");
  return it->second;
}

const std::vector<double>& CheckpointFile::getDoubles(const std::string& key) const { return get(key, 'd').d; }
const std::vector<long long>& CheckpointFile::getInts(const std::string& key) const { return get(key, 'i').i; }
const std::string& CheckpointFile::getString(const std::string& key) const { return get(key, 's').s; }

double CheckpointFile::getDouble(const std::string& key) const {
  const auto& v = getDoubles(key);
  if (v.size() != 1) throw InputError("restart", "checkpoint record `" + key + "` holds " + std::to_string(v.size()) + " values, expected 1");
  return v[0];
}

long long CheckpointFile::getInt(const std::string& key) const {
  const auto& v = getInts(key);
  if (v.size() != 1) throw InputError("restart", "checkpoint record `" + key + "` holds " + std::to_string(v.size()) + " values, expected 1");
  return v[0];
}

void CheckpointFile::write(const std::string& path) const {
  NWT_ASSERT(littleEndian(), "checkpoint files are written on little-endian machines");
  std::string out(kMagic, 8);
  putRaw(out, static_cast<std::uint64_t>(records_.size()));
  for (const auto& [name, r] : records_) {
    putRaw(out, static_cast<std::uint32_t>(name.size()));
    out += name;
    out.push_back(r.type);
    if (r.type == 'd') {
      putRaw(out, static_cast<std::uint64_t>(r.d.size()));
      out.append(reinterpret_cast<const char*>(r.d.data()), 8 * r.d.size());
    } else if (r.type == 'i') {
      putRaw(out, static_cast<std::uint64_t>(r.i.size()));
      out.append(reinterpret_cast<const char*>(r.i.data()), 8 * r.i.size());
    } else {
      putRaw(out, static_cast<std::uint64_t>(r.s.size()));
      out += r.s;
    }
  }
  out.append(kEnd, 8);
  writeFileAtomic(path, out);
}

CheckpointFile CheckpointFile::read(const std::string& path) {
  NWT_ASSERT(littleEndian(), "checkpoint files are read on little-endian machines");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("restart", "cannot read checkpoint `" + path + "`");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  Reader rd(bytes, path);
  if (rd.bytes(8) != std::string(kMagic, 8)) rd.fail("not an nwt checkpoint (bad magic)");
  CheckpointFile f;
  f.origin_ = path;
  const auto n = rd.raw<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto len = rd.raw<std::uint32_t>();
    const std::string name = rd.bytes(len);
    Record r;
    r.type = rd.raw<char>();
    const auto count = rd.raw<std::uint64_t>();
    if (r.type == 'd' || r.type == 'i') {
      if (count > bytes.size() / 8) rd.fail("the file is truncated");
      const std::string payload = rd.bytes(8 * count);
      if (r.type == 'd') {
        r.d.resize(count);
        if (count > 0) std::memcpy(r.d.data(), payload.data(), payload.size());  // data() of an empty vector may be null
      } else {
        r.i.resize(count);
        if (count > 0) std::memcpy(r.i.data(), payload.data(), payload.size());
      }
    } else if (r.type == 's') {
      r.s = rd.bytes(count);
    } else {
      rd.fail("record `" + name + "` has an unknown type");
    }
    f.records_[name] = std::move(r);
  }
  if (rd.bytes(8) != std::string(kEnd, 8)) rd.fail("the file is truncated (no end marker)");
  return f;
}

}  // namespace nwt::app
