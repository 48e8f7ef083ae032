// The file `motive run --checkpoint-at T FILE` writes and `--restart FILE`
// reads (issue 17): a header that says which run it belongs to, then named
// sections of doubles (the kernel's state block, each subsystem's own
// states, the run loop's position), then a checksum of everything before it.
//
// Layout (little-endian, as the host writes it; the build fingerprint says
// which host):
//   "MOTIVECK"                        8 bytes
//   format version                    u32
//   build                             string (u32 length, bytes)
//   scenario path, scenario hash      string, u64 (FNV-1a of its text)
//   --set options                     string ("KEY=VALUE" lines)
//   config files                      u32 count, then per file: string path, u64 hash of its bytes
//   time, step                        f64 (s), i64 (the run loop's step index)
//   sections                          u32 count, then per section: string name, u64 count, count x f64
//   checksum                          u64, FNV-1a of every byte before it
// A reader refuses a file with another magic or version, a checksum that
// does not match (a file cut short or changed), fields that do not fit,
// and (compare_runs) a header of another build, scenario or config file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace motive::cli {

inline constexpr char kCheckpointMagic[8] = {'M', 'O', 'T', 'I', 'V', 'E', 'C', 'K'};
inline constexpr std::uint32_t kCheckpointVersion = 2;

// FNV-1a, 64 bits (Fowler, Noll, Vo; the IETF draft draft-eastlake-fnv).
std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed = 14695981039346656037ull);

// What identifies the run a checkpoint belongs to.
struct CheckpointHeader {
  std::string build;                 // compiler, libraries, version and the executable's hash
  std::string scenario;              // the scenario's path as given (for messages only)
  std::uint64_t scenario_hash = 0;   // of its text
  std::string options;               // the --set options, "KEY=VALUE\n" each
  std::vector<std::pair<std::string, std::uint64_t>> files;  // every config file read, its bytes' hash
  double time = 0;                   // s, the state's time
  std::int64_t step = 0;             // the run loop's step index at that time
};

struct CheckpointSection {
  std::string name;  // "kernel", "Tire:HMMWV_TMeasyTire_FL", "run"
  std::vector<double> values;
};

struct Checkpoint {
  CheckpointHeader header;
  std::vector<CheckpointSection> sections;
  const CheckpointSection* find(std::string_view name) const;
};

// The file's bytes.
std::string encode_checkpoint(const Checkpoint& c);
// The checkpoint in `bytes`, or nullopt with `error` saying what is wrong
// (never reads past the end).
std::optional<Checkpoint> decode_checkpoint(std::string_view bytes, std::string& error);

bool write_checkpoint(const std::string& path, const Checkpoint& c, std::string& error);
// Whether a checkpoint can be written at `path` (tried before the run).
bool checkpoint_writable(const std::string& path, std::string& error);
std::optional<Checkpoint> read_checkpoint(const std::string& path, std::string& error);

// Empty when `file` (the checkpoint's header) belongs to the run `now`
// describes; else what differs (the build, the scenario, a config file),
// one line each.
std::string compare_runs(const CheckpointHeader& file, const CheckpointHeader& now);

}  // namespace motive::cli
