#include "framework/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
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

}  // namespace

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
}

void write_via_temporary(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write) {
  create_parent_directories(path);
  const std::filesystem::path tmp = temporary_sibling(path);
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
