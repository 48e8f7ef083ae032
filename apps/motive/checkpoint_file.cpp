// The checkpoint file's format (checkpoint_file.h).
#include "checkpoint_file.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace motive::cli {

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

const CheckpointSection* Checkpoint::find(std::string_view name) const {
  for (const CheckpointSection& s : sections)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

class Writer {
 public:
  template <class T>
  void raw(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void string(const std::string& s) {
    raw(static_cast<std::uint32_t>(s.size()));
    out_ += s;
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Reads with a bound check on every field: a short file is an error naming
// the field and the offset, never a read past the end.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : in_(bytes) {}
  template <class T>
  T raw(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string string(const char* what) {
    const auto n = raw<std::uint32_t>(what);
    need(n, what);
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  void doubles(std::vector<double>& out, std::uint64_t n, const char* what) {
    if (n > (in_.size() - at_) / sizeof(double)) need(n * sizeof(double), what);  // (no overflow in n * 8)
    out.resize(static_cast<std::size_t>(n));
    if (n) std::memcpy(out.data(), in_.data() + at_, static_cast<std::size_t>(n) * sizeof(double));
    at_ += static_cast<std::size_t>(n) * sizeof(double);
  }
  std::size_t at() const { return at_; }
  std::size_t left() const { return in_.size() - at_; }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > in_.size() - at_)
      throw std::runtime_error("the file is truncated: it ends at byte " + std::to_string(in_.size()) +
                               " inside " + what + " (at byte " + std::to_string(at_) + ", " +
                               std::to_string(n) + " more bytes needed)");
  }
  std::string_view in_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode_checkpoint(const Checkpoint& c) {
  Writer w;
  w.bytes().append(kCheckpointMagic, sizeof kCheckpointMagic);
  w.raw(kCheckpointVersion);
  w.string(c.header.build);
  w.string(c.header.scenario);
  w.raw(c.header.scenario_hash);
  w.string(c.header.options);
  w.raw(static_cast<std::uint32_t>(c.header.files.size()));
  for (const auto& [path, hash] : c.header.files) w.string(path), w.raw(hash);
  w.raw(c.header.time);
  w.raw(c.header.step);
  w.raw(static_cast<std::uint32_t>(c.sections.size()));
  for (const CheckpointSection& s : c.sections) {
    w.string(s.name);
    w.raw(static_cast<std::uint64_t>(s.values.size()));
    w.bytes().append(reinterpret_cast<const char*>(s.values.data()), s.values.size() * sizeof(double));
  }
  w.raw(fnv1a(w.bytes()));
  return std::move(w.bytes());
}

std::optional<Checkpoint> decode_checkpoint(std::string_view bytes, std::string& error) {
  try {
    if (bytes.size() < sizeof kCheckpointMagic || std::memcmp(bytes.data(), kCheckpointMagic, sizeof kCheckpointMagic))
      throw std::runtime_error("not a Motive checkpoint (it does not start with \"MOTIVECK\")");
    Reader r(bytes.substr(sizeof kCheckpointMagic));
    const auto version = r.raw<std::uint32_t>("the format version");
    if (version != kCheckpointVersion)
      throw std::runtime_error("format version " + std::to_string(version) + ", this build reads version " +
                               std::to_string(kCheckpointVersion));
    // the checksum before any field: a cut or changed file is refused as
    // such, not by what its garbled lengths would read
    if (bytes.size() < sizeof kCheckpointMagic + 4 + 8)
      throw std::runtime_error("the file is truncated: " + std::to_string(bytes.size()) + " bytes");
    std::uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    if (stored != fnv1a(bytes.substr(0, bytes.size() - 8)))
      throw std::runtime_error("the file is truncated or corrupt: its last 8 bytes are not the checksum of the " +
                               std::to_string(bytes.size() - 8) + " before them");
    Checkpoint c;
    c.header.build = r.string("the build");
    c.header.scenario = r.string("the scenario's path");
    c.header.scenario_hash = r.raw<std::uint64_t>("the scenario's hash");
    c.header.options = r.string("the --set options");
    const auto files = r.raw<std::uint32_t>("the number of config files");
    for (std::uint32_t k = 0; k < files; ++k) {
      std::string path = r.string("a config file's path");
      c.header.files.emplace_back(std::move(path), r.raw<std::uint64_t>("a config file's hash"));
    }
    c.header.time = r.raw<double>("the time");
    c.header.step = r.raw<std::int64_t>("the step");
    const auto sections = r.raw<std::uint32_t>("the number of sections");
    for (std::uint32_t k = 0; k < sections; ++k) {
      CheckpointSection s;
      s.name = r.string("a section's name");
      const auto n = r.raw<std::uint64_t>("a section's length");
      r.doubles(s.values, n, ("section '" + s.name + "'").c_str());
      c.sections.push_back(std::move(s));
    }
    const std::size_t body = sizeof kCheckpointMagic + r.at();
    const auto checksum = r.raw<std::uint64_t>("the checksum");
    if (checksum != fnv1a(bytes.substr(0, body)))
      throw std::runtime_error("the checksum does not match: the file is corrupt");
    if (r.left() > 0)
      throw std::runtime_error(std::to_string(r.left()) + " bytes after the checksum: the file is corrupt");
    return c;
  } catch (const std::exception& e) {
    error = e.what();
    return std::nullopt;
  }
}

bool write_checkpoint(const std::string& path, const Checkpoint& c, std::string& error) {
  // into a file beside it, renamed when whole: a run stopped while writing
  // leaves the last checkpoint as it was
  const std::string bytes = encode_checkpoint(c), part = path + ".part";
  {
    std::ofstream f(part, std::ios::binary | std::ios::trunc);
    if (f) f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (f) f.close();
    if (!f) {
      error = "cannot write the checkpoint '" + path + "'";
      std::remove(part.c_str());
      return false;
    }
  }
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    error = "cannot write the checkpoint '" + path + "' (renaming '" + part + "' to it failed)";
    std::remove(part.c_str());
    return false;
  }
  return true;
}

bool checkpoint_writable(const std::string& path, std::string& error) {
  const std::string part = path + ".part";
  const bool ok = static_cast<bool>(std::ofstream(part, std::ios::binary | std::ios::trunc));
  std::remove(part.c_str());
  if (!ok) error = "cannot write the checkpoint '" + path + "'";
  return ok;
}

std::optional<Checkpoint> read_checkpoint(const std::string& path, std::string& error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    error = "cannot read the checkpoint '" + path + "'";
    return std::nullopt;
  }
  std::ostringstream text;
  text << f.rdbuf();
  std::optional<Checkpoint> c = decode_checkpoint(text.str(), error);
  if (!c) error = "checkpoint '" + path + "': " + error;
  return c;
}

std::string compare_runs(const CheckpointHeader& file, const CheckpointHeader& now) {
  std::string diff;
  if (file.build != now.build)
    diff += "the build differs: the checkpoint was written by '" + file.build + "', this is '" + now.build + "'\n";
  if (file.scenario_hash != now.scenario_hash)
    diff += "the scenario differs: the checkpoint is of '" + file.scenario + "', this run is of '" + now.scenario +
            "'" + (file.scenario == now.scenario ? " (the file changed since)" : "") + "\n";
  if (file.options != now.options) {
    auto listed = [](const std::string& o) { return o.empty() ? std::string("none") : o.substr(0, o.size() - 1); };
    std::string a = listed(file.options), b = listed(now.options);
    for (std::string* t : {&a, &b})
      for (char& c : *t)
        if (c == '\n') c = ';';
    diff += "the --set options differ: the checkpoint's run had " + a + ", this run has " + b + "\n";
  }
  for (const auto& [path, hash] : file.files) {
    bool found = false;
    for (const auto& [p, h] : now.files)
      if (p == path) {
        found = true;
        if (h != hash) diff += "config file '" + path + "' changed since the checkpoint\n";
      }
    if (!found) diff += "config file '" + path + "' of the checkpoint's run is not read by this run\n";
  }
  for (const auto& [p, h] : now.files) {
    bool found = false;
    for (const auto& f : file.files) found |= f.first == p;
    if (!found) diff += "config file '" + p + "' is read by this run but not by the checkpoint's\n";
  }
  return diff;
}

}  // namespace motive::cli
