// What the located values of one config file share: the file's name, its
// interned member keys and its path table, from which a value's JSON pointer
// (RFC 6901) is built when a message needs it (issue 17: a stored pointer
// string per value was most of a large file's memory).
//
// The readers (registry/src/json_reader.cpp, yaml_reader.cpp) build one per
// file; SourceLocation holds a counted reference.  Once the file is read it
// is not changed, so locations may be read from any thread.
#pragma once

#include "motive/plugin_api/config.h"

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace motive {

class SourceFile {
 public:
  // (as a location's parent) the value is the file's root: pointer ""
  static constexpr std::uint32_t kRoot = 0xFFFFFFFFu;
  // (as a location's parent) the location carries its pointer text; the
  // token is its index in the explicit pointers
  static constexpr std::uint32_t kExplicit = 0xFFFFFFFEu;

  // `named` false: the locations have no file (only a pointer).
  explicit SourceFile(std::string name, bool named = true) : name_(std::move(name)), named_(named) {}

  const std::string& name() const { return name_; }
  bool named() const { return named_; }

  // While the file is read (one thread).  A container (array or object) at
  // (parent, token): its entry, the parent of its children.
  std::uint32_t add_container(std::uint32_t parent, std::uint32_t token, bool is_array) {
    containers_.push_back({parent, token, is_array});
    return static_cast<std::uint32_t>(containers_.size() - 1);
  }
  // A key (the reader interns: one entry per distinct key): its id.
  std::uint32_t add_key(ConfigKey key) {
    keys_.push_back(std::move(key));
    return static_cast<std::uint32_t>(keys_.size() - 1);
  }
  const ConfigKey& key(std::uint32_t id) const { return keys_[id]; }
  std::uint32_t add_pointer(std::string text) {
    pointers_.push_back(std::move(text));
    return static_cast<std::uint32_t>(pointers_.size() - 1);
  }
  std::size_t containers() const { return containers_.size(); }

  // The pointer of the value whose parent is `parent` and token `token`.
  std::string pointer(std::uint32_t parent, std::uint32_t token) const;
  bool has_pointer(std::uint32_t parent, std::uint32_t token) const {
    return parent == kRoot ? false : parent == kExplicit ? !pointers_[token].empty() : true;
  }

  void add_ref() const { refs_.fetch_add(1, std::memory_order_relaxed); }
  void release() const;

 private:
  struct Container {
    std::uint32_t parent;
    std::uint32_t token;
    bool is_array;
  };
  mutable std::atomic<std::size_t> refs_{0};
  std::string name_;
  bool named_;
  std::vector<Container> containers_;
  std::vector<ConfigKey> keys_;
  std::vector<std::string> pointers_;
};

// A counted reference to a SourceFile, for a reader while it builds one.
class SourceFileRef {
 public:
  explicit SourceFileRef(SourceFile* f) : f_(f) { f_->add_ref(); }
  SourceFileRef(const SourceFileRef&) = delete;
  SourceFileRef& operator=(const SourceFileRef&) = delete;
  ~SourceFileRef() { f_->release(); }
  SourceFile* get() const { return f_; }
  SourceFile* operator->() const { return f_; }

 private:
  SourceFile* f_;
};

}  // namespace motive
