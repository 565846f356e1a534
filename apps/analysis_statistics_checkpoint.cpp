// The checkpoint file of a [statistics] study (analysis_statistics_checkpoint.hpp).
#include "analysis_statistics_checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bladerow/statistics/counter_random.hpp"
#include "bladerow/version.hpp"
#include "csv_writer.hpp"

namespace bladerow::cli {
namespace {

constexpr char kMagic[] = "bladerow-statistics-checkpoint 1 ";

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 14695981039346656037ull) {
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string header(std::uint64_t hash) {
  return kMagic + hex(hash) + "\n";
}

/// Tabs, newlines and backslashes of a message escaped (\t, \n, \\).
std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\t')
      out += "\\t";
    else if (c == '\n')
      out += "\\n";
    else if (c == '\\')
      out += "\\\\";
    else
      out += c;
  }
  return out;
}

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    const char n = s[++i];
    out += n == 't' ? '\t' : n == 'n' ? '\n' : n;
  }
  return out;
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> f;
  std::size_t start = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', start);
    f.push_back(line.substr(start, tab - start));
    if (tab == std::string::npos) return f;
    start = tab + 1;
  }
}

bool parse_long(const std::string& s, long& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtol(s.c_str(), &end, 10);
  return !s.empty() && *end == '\0' && errno == 0;
}

bool parse_double(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

/// One sample line's fields (CHECK removed and verified) into records; false if damaged.
bool parse_sample(const std::vector<std::string>& f, const StudySpec& spec, int& level_index,
                  int& sample, std::vector<SampleRecord>& records) {
  long li = 0, si = 0, count = 0;
  if (f.size() < 4 || !parse_long(f[1], li) || !parse_long(f[2], si) || !parse_long(f[3], count))
    return false;
  if (li < 0 || li >= static_cast<long>(spec.levels.size()) || si < 0 || si >= spec.samples ||
      count < 0 || f.size() != 4 + 8 * static_cast<std::size_t>(count))
    return false;
  level_index = static_cast<int>(li);
  sample = static_cast<int>(si);
  for (long i = 0; i < count; ++i) {
    const std::size_t b = 4 + 8 * static_cast<std::size_t>(i);
    SampleRecord r;
    long q = 0, R = 0, blade = 0, status = 0;
    if (!parse_long(f[b], q) || !parse_long(f[b + 1], R) || !parse_double(f[b + 2], r.k) ||
        !parse_double(f[b + 3], r.value) || !parse_long(f[b + 4], blade) ||
        !parse_double(f[b + 5], r.omega_ratio) || !parse_long(f[b + 6], status))
      return false;
    if (q < 0 || q > static_cast<long>(Quantity::FlutterSpeed) || status < 0 ||
        status > static_cast<long>(Status::Failed))
      return false;
    r.level = spec.levels[static_cast<std::size_t>(li)];
    r.sample = sample;
    r.seed = sample_seed(spec.seed, static_cast<std::uint64_t>(si));
    r.quantity = static_cast<Quantity>(q);
    r.R = static_cast<int>(R);
    r.blade = static_cast<int>(blade);
    r.status = static_cast<Status>(status);
    r.message = unescape(f[b + 7]);
    records.push_back(r);
  }
  return true;
}

std::string run_field(const std::string& run_name) {
  return run_name.empty() ? "." : run_name;
}

}  // namespace

std::uint64_t case_hash(const Case& c) {
  return fnv1a(bladerow::version(), fnv1a(std::string(1, '\0'), fnv1a(c.text)));
}

std::string checkpoint_path(const std::string& base, const std::string& target) {
  return (std::filesystem::path(base) /
          ("." + std::filesystem::path(target).filename().string() + ".statistics-checkpoint"))
      .string();
}

CheckpointState checkpoint_state(const std::string& path, std::uint64_t hash) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
    return CheckpointState::Absent;
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line)) return CheckpointState::OtherCase;
  return line + "\n" == header(hash) ? CheckpointState::SameCase : CheckpointState::OtherCase;
}

StudyCheckpoint::StudyCheckpoint(std::string path, std::uint64_t hash)
    : path_(std::move(path)), hash_(hash) {}

StudyCheckpoint::~StudyCheckpoint() {
  if (fd_ >= 0) ::close(fd_);
}

FinishedSamples StudyCheckpoint::load(const std::string& run_name, const StudySpec& spec) {
  FinishedSamples done;
  const CheckpointState state = checkpoint_state(path_, hash_);
  if (state == CheckpointState::Absent) return done;
  if (state == CheckpointState::OtherCase)
    throw std::runtime_error(path_ + " belongs to another case (not used, not changed)");
  std::ifstream in(path_, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  std::size_t pos = header(hash_).size(), good = pos;
  while (pos < all.size()) {
    const std::size_t nl = all.find('\n', pos);
    if (nl == std::string::npos) break;  // torn: no newline
    const std::string line = all.substr(pos, nl - pos);
    const std::size_t tab = line.rfind('\t');
    if (tab == std::string::npos || line.substr(tab + 1) != hex(fnv1a(line.substr(0, tab))))
      break;  // torn or damaged: the rest is dropped
    const std::vector<std::string> f = split_tabs(line.substr(0, tab));
    pos = good = nl + 1;
    if (f.empty() || f[0] != run_field(run_name)) continue;
    int li = 0, sample = 0;
    std::vector<SampleRecord> records;
    if (!parse_sample(f, spec, li, sample, records))
      throw std::runtime_error(path_ + ": a sample line that does not fit the case (not used)");
    done[{li, sample}] = std::move(records);
  }
  if (good < all.size() && ::truncate(path_.c_str(), static_cast<off_t>(good)) != 0)
    throw std::runtime_error("cannot cut the torn end of " + path_ + ": " + std::strerror(errno));
  return done;
}

void StudyCheckpoint::append(const std::string& run_name, int level_index, int sample,
                             const std::vector<SampleRecord>& records) {
  if (fd_ < 0) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0)
      throw std::runtime_error("cannot write the checkpoint " + path_ + ": " +
                               std::strerror(errno));
    if (::lseek(fd_, 0, SEEK_END) == 0) {
      const std::string h = header(hash_);
      if (::write(fd_, h.data(), h.size()) != static_cast<ssize_t>(h.size()))
        throw std::runtime_error("write error on " + path_);
    }
  }
  std::string line = run_field(run_name) + "\t" + std::to_string(level_index) + "\t" +
                     std::to_string(sample) + "\t" + std::to_string(records.size());
  for (const SampleRecord& r : records) {
    line += "\t" + std::to_string(static_cast<int>(r.quantity)) + "\t" + std::to_string(r.R) +
            "\t" + format_double(r.k) + "\t" + format_double(r.value) + "\t" +
            std::to_string(r.blade) + "\t" + format_double(r.omega_ratio) + "\t" +
            std::to_string(static_cast<int>(r.status)) + "\t" + escape(r.message);
  }
  line += "\t" + hex(fnv1a(line)) + "\n";
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
    throw std::runtime_error("write error on " + path_ + ": " + std::strerror(errno));
}

}  // namespace bladerow::cli
