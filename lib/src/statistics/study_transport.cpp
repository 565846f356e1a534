// A rank's share of a study as bytes (study_transport.hpp).
#include "statistics/study_transport.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace bladerow::detail {

namespace {

class Writer {
 public:
  template <class T>
  void put(T value) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string get_string() {
    const std::uint64_t n = get<std::uint64_t>();
    need(n);
    std::string s(bytes_.data() + at_, bytes_.data() + at_ + n);
    at_ += n;
    return s;
  }
  /// A count of items of at least `min_bytes` each that must fit into the rest.
  std::uint64_t get_count(std::size_t min_bytes) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / min_bytes) fail();
    return n;
  }
  bool at_end() const { return at_ == bytes_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail();
  }
  [[noreturn]] static void fail() {
    throw std::runtime_error("study transport: truncated or malformed rank payload");
  }
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

void put_record(Writer& w, const SampleRecord& r) {
  w.put(r.level);
  w.put<std::int32_t>(r.sample);
  w.put<std::uint64_t>(r.seed);
  w.put<std::int32_t>(static_cast<std::int32_t>(r.quantity));
  w.put<std::int32_t>(r.R);
  w.put(r.k);
  w.put(r.value);
  w.put<std::int32_t>(r.blade);
  w.put(r.omega_ratio);
  w.put<std::int32_t>(static_cast<std::int32_t>(r.status));
  w.put_string(r.message);
}

SampleRecord get_record(Reader& in) {
  SampleRecord r;
  r.level = in.get<double>();
  r.sample = in.get<std::int32_t>();
  r.seed = in.get<std::uint64_t>();
  r.quantity = static_cast<Quantity>(in.get<std::int32_t>());
  r.R = in.get<std::int32_t>();
  r.k = in.get<double>();
  r.value = in.get<double>();
  r.blade = in.get<std::int32_t>();
  r.omega_ratio = in.get<double>();
  r.status = static_cast<Status>(in.get<std::int32_t>());
  r.message = in.get_string();
  return r;
}

void put_blade(Writer& w, const SampleBlade& b) {
  w.put(b.level);
  w.put<std::int32_t>(b.sample);
  w.put<std::int32_t>(b.blade);
  const BladeProperties& p = b.properties;
  for (const double v :
       {p.mu, p.r_alpha, p.x_alpha, p.a, p.omega_h, p.omega_alpha, p.zeta_h, p.zeta_alpha}) {
    w.put(v);
  }
}

SampleBlade get_blade(Reader& in) {
  SampleBlade b;
  b.level = in.get<double>();
  b.sample = in.get<std::int32_t>();
  b.blade = in.get<std::int32_t>();
  BladeProperties& p = b.properties;
  for (double* v : {&p.mu, &p.r_alpha, &p.x_alpha, &p.a, &p.omega_h, &p.omega_alpha, &p.zeta_h,
                    &p.zeta_alpha}) {
    *v = in.get<double>();
  }
  return b;
}

constexpr std::size_t kMinRecordBytes = 60;  // fixed fields + the message length
constexpr std::size_t kBladeBytes = 80;

}  // namespace

std::vector<char> pack_payload(const RankPayload& payload) {
  Writer w;
  w.put<std::int32_t>(static_cast<std::int32_t>(payload.status));
  w.put_string(payload.message);
  w.put<std::uint64_t>(payload.outputs.size());
  for (const ItemOutput& o : payload.outputs) {
    w.put<std::uint64_t>(o.records.size());
    for (const SampleRecord& r : o.records) put_record(w, r);
    w.put<std::uint64_t>(o.blades.size());
    for (const SampleBlade& b : o.blades) put_blade(w, b);
  }
  return w.take();
}

RankPayload unpack_payload(const std::vector<char>& bytes) {
  Reader in(bytes);
  RankPayload p;
  p.status = static_cast<Status>(in.get<std::int32_t>());
  p.message = in.get_string();
  p.outputs.resize(in.get_count(16));
  for (ItemOutput& o : p.outputs) {
    o.records.resize(in.get_count(kMinRecordBytes));
    for (SampleRecord& r : o.records) r = get_record(in);
    o.blades.resize(in.get_count(kBladeBytes));
    for (SampleBlade& b : o.blades) b = get_blade(in);
  }
  if (!in.at_end()) throw std::runtime_error("study transport: trailing bytes in a rank payload");
  return p;
}

}  // namespace bladerow::detail
