#include "escapade/io/atomic_file.hpp"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace escapade {

namespace fs = std::filesystem;

namespace {

// The temporaries open now, for the signal handler: a fixed table of paths, each slot claimed and
// released atomically, so that the handler reads only complete strings and calls only unlink.
// (Process-wide by nature: a signal reaches the process, not an object.)
constexpr int slots = 64;
constexpr std::size_t path_max = 4096;
struct Slot {
  std::atomic<bool> used{false};
  char path[path_max] = {};
};
Slot table[slots];

void remove_at_exit() { remove_temporaries(); }

int claim(const std::string& path) {
  // A process that ends by exit() mid-run (a library's fatal error, not a return from main, which
  // has destroyed every AtomicFile) leaves no temporary either.
  static const bool registered = std::atexit(remove_at_exit) == 0;
  (void)registered;
  if (path.size() >= path_max) return -1;
  for (int i = 0; i < slots; ++i) {
    bool expected = false;
    if (table[i].used.load() || !table[i].used.compare_exchange_strong(expected, true)) continue;
    std::memcpy(table[i].path, path.c_str(), path.size() + 1);
    return i;
  }
  return -1;  // a full table: that temporary is only removed by its destructor
}

void release(int slot) {
  if (slot >= 0) table[slot].used.store(false);
}

std::string temporary_name(const std::string& path) {
  const fs::path p(path);
  const std::string name = "." + p.filename().string() + ".tmp-" + std::to_string(::getpid());
  return (p.parent_path() / name).string();
}

// What an existing path is, when it is not a regular file: "" for a regular file or none.
std::string irregular(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return "";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISFIFO(st.st_mode)) return "a FIFO";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "a device";
  return "not a regular file";
}

// Temporaries of this output left by runs that were killed: their process is gone.
void remove_stale(const std::string& path) {
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string prefix = "." + p.filename().string() + ".tmp-";
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    const pid_t owner = pid_t(std::stol(pid));
    if (owner == ::getpid() || (::kill(owner, 0) == 0 || errno == EPERM)) continue;  // alive
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

fs::path absolute_of(const std::string& path) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? fs::absolute(path) : a;
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), temporary_(temporary_name(path_)) {
  if (path_.empty()) throw std::runtime_error("empty output path");
  const std::string kind = irregular(path_);
  if (!kind.empty()) throw std::runtime_error("cannot write " + path_ + ": it exists and is " + kind + ", not a regular file");
  remove_stale(path_);
  out_.open(temporary_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  slot_ = claim(temporary_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
  release(slot_);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = bool(out_);
  out_.close();
  if (!ok || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    std::remove(temporary_.c_str());
    committed_ = true;  // nothing left to clean up
    release(slot_);
    slot_ = -1;
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  committed_ = true;
  release(slot_);
  slot_ = -1;
}

void remove_temporaries() noexcept {
  for (Slot& s : table)
    if (s.used.load()) ::unlink(s.path);
}

void check_outputs(const std::vector<std::string>& paths, const std::vector<std::string>& labels,
                   const std::vector<std::string>& inputs) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::string label = i < labels.size() ? labels[i] : "an output";
    if (paths[i].empty()) throw std::invalid_argument(label + " needs a path");
    const std::string kind = irregular(paths[i]);
    if (!kind.empty())
      throw std::invalid_argument(label + " " + paths[i] + " exists and is " + kind + ", not a regular file: refusing to replace it");
    for (std::size_t j = 0; j < i; ++j)
      if (absolute_of(paths[i]) == absolute_of(paths[j]))
        throw std::invalid_argument((j < labels.size() ? labels[j] : "an output") + " and " + label + " name the same file " +
                                    paths[i]);
    for (const std::string& in : inputs)
      if (absolute_of(paths[i]) == absolute_of(in))
        throw std::invalid_argument(label + " " + paths[i] + " is an input of this run: refusing to overwrite it");
  }
  for (const std::string& path : paths) remove_stale(path);  // a killed run's, even if this one never writes it
}

}  // namespace escapade
