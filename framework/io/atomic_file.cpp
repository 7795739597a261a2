#include "framework/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

#include "framework/core/error.hpp"

namespace xefg {
namespace {

// Built with append: GCC 12 reports a false -Wrestrict for "'" + std::string (GCC PR 105329).
std::string quoted(const std::filesystem::path& path) {
  std::string q(1, '\'');
  q.append(path.string()).push_back('\'');
  return q;
}

// The reason for the last failed stream operation; streams keep no error of their own, so
// errno is the best information there is (zero means the library did not set it).
std::string errno_text(int saved_errno) {
  return saved_errno != 0 ? std::strerror(saved_errno) : "unknown I/O error";
}

void remove_quietly(const std::filesystem::path& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

// Temporaries in flight, for the interrupt handler: a slot is claimed (state 1), filled, then
// published (state 2); the handler reads only published slots. Lock-free atomics and unlink
// are async-signal-safe. A path too long for a slot, or a 65th writer at once, goes unlisted.
struct InFlightSlot {
  std::atomic<int> state{0};
  std::array<char, 4096> path{};
};
static_assert(std::atomic<int>::is_always_lock_free);
std::array<InFlightSlot, 64> in_flight;

class InFlightTemporary {
 public:
  explicit InFlightTemporary(const std::filesystem::path& tmp) {
    const std::string& text = tmp.native();
    if (text.size() >= InFlightSlot{}.path.size()) return;
    for (std::size_t k = 0; k < in_flight.size(); ++k) {
      int expected = 0;
      if (!in_flight[k].state.compare_exchange_strong(expected, 1)) continue;
      std::memcpy(in_flight[k].path.data(), text.c_str(), text.size() + 1);
      in_flight[k].state.store(2);
      slot_ = static_cast<int>(k);
      return;
    }
  }
  InFlightTemporary(const InFlightTemporary&) = delete;
  InFlightTemporary& operator=(const InFlightTemporary&) = delete;
  ~InFlightTemporary() {
    if (slot_ >= 0) in_flight[static_cast<std::size_t>(slot_)].state.store(0);
  }

 private:
  int slot_ = -1;
};

// The output folders being recorded, with the files already noted in each.
struct Recording {
  std::filesystem::path folder;  // absolute, normalised
  int fd = -1;
  std::set<std::string> noted;
};
struct Recordings {
  std::mutex mutex;
  std::vector<Recording> folders;
};
Recordings& recordings() {
  static Recordings r;
  return r;
}

std::filesystem::path normalised(const std::filesystem::path& path) {
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(path, ec);
  return (ec ? path : absolute).lexically_normal();
}

bool all_digits(std::string_view s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace

bool is_temporary_name(std::string_view name) {
  const auto at = name.rfind(".tmp.");
  if (name.size() < 2 || name.front() != '.' || at == std::string_view::npos || at < 2) return false;
  std::string_view rest = name.substr(at + 5);
  const auto dot = rest.find('.');
  if (dot == std::string_view::npos) return all_digits(rest);
  return all_digits(rest.substr(0, dot)) && all_digits(rest.substr(dot + 1));
}

void remove_in_flight_temporaries() noexcept {
  for (auto& slot : in_flight)
    if (slot.state.load() == 2) ::unlink(slot.path.data());
}

void record_written_files(const std::filesystem::path& folder) {
  const auto dir = normalised(folder);
  const auto manifest = dir / manifest_name;
  const int fd = ::open(manifest.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot write " + quoted(manifest) + ": " + errno_text(errno));
  Recording r{dir, fd, {}};
  for (const auto& p : read_manifest(dir)) r.noted.insert(p.string());
  const std::lock_guard lock(recordings().mutex);
  recordings().folders.push_back(std::move(r));
}

void stop_recording_written_files(const std::filesystem::path& folder) {
  const auto dir = normalised(folder);
  const std::lock_guard lock(recordings().mutex);
  auto& folders = recordings().folders;
  for (auto it = folders.begin(); it != folders.end(); ++it)
    if (it->folder == dir) {
      ::close(it->fd);
      folders.erase(it);
      return;
    }
}

void note_written_file(const std::filesystem::path& path) {
  const std::lock_guard lock(recordings().mutex);
  if (recordings().folders.empty()) return;
  const auto file = normalised(path);
  for (auto& r : recordings().folders) {
    const auto relative = file.lexically_relative(r.folder);
    if (relative.empty() || *relative.begin() == "..") continue;
    if (!r.noted.insert(relative.string()).second) continue;
    const std::string line = relative.string() + "\n";
    // One write(2) per line: an interrupted run leaves whole lines.
    if (::write(r.fd, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
      throw Error("cannot note " + quoted(file) + " in " + quoted(r.folder / manifest_name) + ": " + errno_text(errno));
  }
}

std::size_t files_noted(const std::filesystem::path& folder) {
  const auto dir = normalised(folder);
  const std::lock_guard lock(recordings().mutex);
  for (const auto& r : recordings().folders)
    if (r.folder == dir) return r.noted.size();
  return 0;
}

std::vector<std::filesystem::path> read_manifest(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> out;
  std::ifstream in(folder / manifest_name);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.emplace_back(line);
  return out;
}

std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  static std::atomic<unsigned long long> counter{0};
  const std::filesystem::path name = path.filename();
  if (name.empty() || name == "." || name == "..") {
    throw Error("temporary_sibling: " + quoted(path) + " does not name a file");
  }
  std::string tmp_name(1, '.');
  tmp_name.append(name.string()).append(".tmp.").append(std::to_string(::getpid())).append(".");
  tmp_name.append(std::to_string(counter.fetch_add(1)));
  return path.parent_path() / tmp_name;
}

void create_parent_directories(const std::filesystem::path& path) {
  const std::filesystem::path parent = path.parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    throw Error("cannot create directory " + quoted(parent) + " for " + quoted(path) + ": " + ec.message());
  }
}

void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  create_parent_directories(path);
  const std::filesystem::path tmp = temporary_sibling(path);
  // The text is formed in memory and written with write(2): streams lose errno, and a full
  // disk must say "No space left on device", not "unknown I/O error". (These files are small:
  // summaries, tables; VTK writes its own.)
  std::ostringstream buffer;
  write(buffer);
  const std::string text = std::move(buffer).str();
  const InFlightTemporary in_flight_tmp(tmp);
  try {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw Error("cannot write " + quoted(path) + " (temporary " + quoted(tmp) + "): " + errno_text(errno));
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int e = n < 0 ? errno : ENOSPC;
        ::close(fd);
        throw Error("error while writing " + quoted(path) + ": " + errno_text(e) + " (after " + std::to_string(done) +
                    " of " + std::to_string(text.size()) + " bytes)");
      }
      done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0) throw Error("error closing " + quoted(path) + ": " + errno_text(errno));
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  rename_atomically_from(tmp, path);
}

void rename_atomically_from(const std::filesystem::path& tmp, const std::filesystem::path& final_path) {
  std::error_code ec;
  std::filesystem::rename(tmp, final_path, ec);
  if (ec) {
    remove_quietly(tmp);
    throw Error("cannot move " + quoted(tmp) + " onto " + quoted(final_path) + ": " + ec.message());
  }
  note_written_file(final_path);
}

void write_via_temporary(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write) {
  create_parent_directories(path);
  const std::filesystem::path tmp = temporary_sibling(path);
  const InFlightTemporary in_flight_tmp(tmp);
  try {
    write(tmp);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(tmp, ec)) {
    throw Error("writing " + quoted(path) + ": the writer did not create " + quoted(tmp));
  }
  rename_atomically_from(tmp, path);
}

}  // namespace xefg
