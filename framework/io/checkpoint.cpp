#include "framework/io/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "framework/core/abi_version.hpp"  // generated (framework/core/abi_version.hpp.in)
#include "framework/io/atomic_file.hpp"

namespace xefg::checkpoint {

namespace {

constexpr std::array<char, 8> magic{'X', 'E', 'F', 'G', 'C', 'K', 'P', 'T'};
/// The per-run formats before this one (SPH up to version 4, forming up to version 3).
constexpr std::array<std::array<char, 8>, 2> earlier_magics{
    {{'X', 'E', 'F', 'G', 'S', 'P', 'H', '1'}, {'X', 'E', 'F', 'G', 'F', 'R', 'M', '2'}}};
/// magic, version, payload length, checksum.
constexpr std::size_t frame_bytes = magic.size() + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);

RunIdentity& run_identity() {
  static RunIdentity run;
  return run;
}

bool starts_with(const std::string& bytes, const std::array<char, 8>& m) {
  return bytes.size() >= m.size() && std::memcmp(bytes.data(), m.data(), m.size()) == 0;
}

/// The header as a restart of `kind` in the current run must find it.
void check_header(const std::filesystem::path& path, const Header& h, const Kind& kind) {
  const std::string file = "restart: " + path.string();
  if (h.kind != kind.name)
    throw InputError(file + " is not the checkpoint of " + std::string(kind.what) + " (it is the checkpoint of " +
                     h.what + ")");
  const RunIdentity& run = current_run();
  if (!h.app.empty() && !run.app.empty() && h.app != run.app)
    throw InputError(file + " is the checkpoint of the app '" + h.app + "', not of this scene's app '" + run.app + "'");
  if (!h.scene_hash.empty() && !run.scene_hash.empty() && h.scene_hash != run.scene_hash)
    throw InputError(file + " is the checkpoint of another scene (its scene hash " + h.scene_hash + ", this scene's " +
                     run.scene_hash + "): a restart continues the run that wrote it");
}

}  // namespace

const RunIdentity& current_run() {
  return run_identity();
}

RunScope::RunScope(RunIdentity run) : previous_(std::move(run_identity())) {
  run_identity() = std::move(run);
}
RunScope::~RunScope() {
  run_identity() = std::move(previous_);
}

std::string build_id() {
  std::string id = "xefg plugin ABI " + std::to_string(XEFG_ABI_VERSION) + ", ";
#if defined(__clang__)
  id += "clang " __clang_version__;
#elif defined(__GNUC__)
  id += "gcc " __VERSION__;
#else
  id += "unknown compiler";
#endif
#ifdef NDEBUG
  id += ", optimised";
#else
  id += ", with assertions";
#endif
  return id;
}

Writer::Writer(const Kind& kind)
    : header_{std::string(kind.name), std::string(kind.what), current_run().app, current_run().scene_hash, build_id()} {
}

void Writer::section(std::string name, const std::function<void(std::ostream&)>& records) {
  if (std::any_of(sections_.begin(), sections_.end(), [&](const auto& s) { return s.first == name; }))
    throw std::logic_error("checkpoint: section '" + name + "' written twice");
  std::ostringstream buffer(std::ios::binary);
  records(buffer);
  sections_.emplace_back(std::move(name), std::move(buffer).str());
}

void Writer::write(const std::filesystem::path& path) const {
  std::ostringstream buffer(std::ios::binary);
  for (const std::string* s : {&header_.kind, &header_.what, &header_.app, &header_.scene_hash, &header_.build_id})
    binary::put_string(buffer, *s);
  binary::put(buffer, static_cast<std::uint64_t>(sections_.size()));
  for (const auto& [name, bytes] : sections_) binary::put_string(buffer, name), binary::put_string(buffer, bytes);
  const std::string payload = std::move(buffer).str();
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(magic.data(), static_cast<std::streamsize>(magic.size()));
    binary::put(out, format_version);
    binary::put(out, static_cast<std::uint64_t>(payload.size()));
    binary::put(out, binary::fnv1a_64(payload));
    out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  });
}

Reader::Reader(const std::filesystem::path& path, const Kind& kind) : file_(path), payload_(path, {}) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("restart: no checkpoint " + path.string() + " (" + std::string(kind.missing_hint) + ")");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string file = "restart: " + path.string();
  for (const auto& earlier : earlier_magics)
    if (starts_with(bytes, earlier))
      throw InputError(file + " is a checkpoint of an earlier xefg (format " + std::string(earlier.data(), 8) +
                       "); this xefg reads format version " + std::to_string(format_version) + " (run it again)");
  if (!starts_with(bytes, magic))
    throw InputError(file + " is not the checkpoint of " + std::string(kind.what) + " (no xefg checkpoint)");
  binary::CheckpointReader frame(path, bytes.substr(0, frame_bytes));
  frame.skip(magic.size(), "the magic");
  const auto version = frame.get<std::uint32_t>("the format version");
  if (version != format_version)
    throw InputError(file + " is a checkpoint of format version " + std::to_string(version) +
                     "; this xefg reads version " + std::to_string(format_version) + " (run it again)");
  const auto length = frame.get<std::uint64_t>("the payload length");
  const auto checksum = frame.get<std::uint64_t>("the checksum");
  frame.require(length == bytes.size() - frame_bytes, "the payload is " + std::to_string(bytes.size() - frame_bytes) +
                                                          " bytes, the header says " + std::to_string(length) +
                                                          ": truncated or extended");
  bytes.erase(0, frame_bytes);
  frame.require(binary::fnv1a_64(bytes) == checksum, "the checksum does not match the contents");
  payload_ = binary::CheckpointReader(path, std::move(bytes));
  for (std::string* s : {&header_.kind, &header_.what, &header_.app, &header_.scene_hash, &header_.build_id})
    *s = payload_.get_string("the header");
  check_header(path, header_, kind);
  const std::uint64_t n = payload_.get_count(2 * sizeof(std::uint64_t), "the section table");
  for (std::uint64_t k = 0; k < n; ++k) {
    Section s;
    s.name = payload_.get_string("a section name");
    if (std::any_of(sections_.begin(), sections_.end(), [&](const Section& t) { return t.name == s.name; }))
      payload_.corrupt("section '" + s.name + "' appears twice");
    s.size = static_cast<std::size_t>(payload_.get<std::uint64_t>("a section length"));
    s.offset = payload_.position();
    payload_.skip(s.size, ("section '" + s.name + "'").c_str());
    sections_.push_back(std::move(s));
  }
  payload_.expect_end();
}

binary::CheckpointReader Reader::section(std::string_view name) {
  const auto it = std::find_if(sections_.begin(), sections_.end(), [&](const Section& s) { return s.name == name; });
  if (it == sections_.end()) payload_.corrupt("no section '" + std::string(name) + "'");
  if (it->taken) throw std::logic_error("checkpoint: section '" + it->name + "' read twice");
  it->taken = true;
  return {file_, std::string(payload_.read_bytes(it->offset, it->size))};
}

void Reader::finish() const {
  for (const Section& s : sections_)
    if (!s.taken)
      payload_.corrupt("section '" + s.name + "' is not one that " + header_.what +
                       " of this xefg reads: a checkpoint of another layout");
}

}  // namespace xefg::checkpoint
