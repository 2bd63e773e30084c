#include "full/harness/harness_checkpoint.hpp"

#include "src/core/byte_codec.hpp"

namespace heddle::full {

namespace {

constexpr char kMagic[9] = "HEDDLECK";

void put_vector3(ByteWriter& w, const Eigen::Vector3d& v) {
  w.put(v.x()).put(v.y()).put(v.z());
}
Eigen::Vector3d get_vector3(ByteReader& r) {
  const double x = r.get<double>(), y = r.get<double>(), z = r.get<double>();
  return {x, y, z};
}

void put_report(ByteWriter& w, const RunReport& p) {
  w.put(p.steps).put(p.iterations).put(p.cutbacks).put(p.seconds).put(p.assembly_seconds);
  w.put(p.contact_seconds).put(p.factorization_seconds).put(p.analyses).put(p.factorizations);
  w.put(p.krylov_iterations).put(p.lu_fallbacks).put(p.analyze_seconds).put(p.factorize_seconds);
  w.put(p.solve_seconds).put(p.dofs).put(p.relaxed_solves).put(p.column_clearance).put(p.retried_steps);
}
RunReport get_report(ByteReader& r) {
  RunReport p;
  p.steps = r.get<int>(), p.iterations = r.get<int>(), p.cutbacks = r.get<int>();
  p.seconds = r.get<double>(), p.assembly_seconds = r.get<double>();
  p.contact_seconds = r.get<double>(), p.factorization_seconds = r.get<double>();
  p.analyses = r.get<int>(), p.factorizations = r.get<int>();
  p.krylov_iterations = r.get<int>(), p.lu_fallbacks = r.get<int>();
  p.analyze_seconds = r.get<double>(), p.factorize_seconds = r.get<double>();
  p.solve_seconds = r.get<double>(), p.dofs = r.get<int>(), p.relaxed_solves = r.get<int>();
  p.column_clearance = r.get<double>(), p.retried_steps = r.get<int>();
  return p;
}

// A remembered point (History or SeenSide): two doubles and a vector.
template <class T>
void put_points(ByteWriter& w, const std::map<ContactMemory::PairKey, std::vector<T>>& m, double T::*first,
                double T::*second, Eigen::Vector3d T::*vec) {
  w.put<std::uint64_t>(m.size());
  for (const auto& [key, points] : m) {
    w.put(key.first).put(key.second).put(static_cast<std::uint64_t>(points.size()));
    for (const T& p : points)
      w.put(p.*first).put(p.*second), put_vector3(w, p.*vec);
  }
}
template <class T>
std::map<ContactMemory::PairKey, std::vector<T>> get_points(ByteReader& r, double T::*first,
                                                            double T::*second, Eigen::Vector3d T::*vec) {
  std::map<ContactMemory::PairKey, std::vector<T>> m;
  const std::uint64_t pairs = r.get_count(2 * sizeof(int) + 8);
  for (std::uint64_t i = 0; i < pairs; ++i) {
    const int a = r.get<int>(), b = r.get<int>();
    std::vector<T>& points = m[{a, b}];
    points.resize(r.get_count(5 * sizeof(double)));
    for (T& p : points) {
      p.*first = r.get<double>(), p.*second = r.get<double>();
      p.*vec = get_vector3(r);
    }
  }
  return m;
}

void put_contact(ByteWriter& w, const ContactMemory& c) {
  w.put<std::uint64_t>(c.penalties.size());
  for (const auto& [key, k] : c.penalties)
    w.put(key.first).put(key.second).put(k);
  using H = ContactMemory::History;
  using S = ContactMemory::SeenSide;
  put_points(w, c.history, &H::parameter, &H::spacing, &H::elastic_slip);
  put_points(w, c.sides_seen, &S::p_lo, &S::p_hi, &S::normal);
  w.put<std::uint8_t>(c.imposed_sides_cleared ? 1 : 0);
}
ContactMemory get_contact(ByteReader& r) {
  ContactMemory c;
  const std::uint64_t n = r.get_count(2 * sizeof(int) + sizeof(double));
  for (std::uint64_t i = 0; i < n; ++i) {
    const int a = r.get<int>(), b = r.get<int>();
    c.penalties[{a, b}] = r.get<double>();
  }
  using H = ContactMemory::History;
  using S = ContactMemory::SeenSide;
  c.history = get_points(r, &H::parameter, &H::spacing, &H::elastic_slip);
  c.sides_seen = get_points(r, &S::p_lo, &S::p_hi, &S::normal);
  c.imposed_sides_cleared = r.get<std::uint8_t>() != 0;
  return c;
}

void put_record(ByteWriter& w, const StepRecord& s) {
  w.put(s.step).put(s.pick).put(s.step_in_stage).put(s.stage_steps);
  w.put_vector(s.target).put_vector(s.z_top).put_vector(s.force).put_vector(s.eyelet_error);
  w.put_vector(s.yarn_margin).put(s.stabilization_force);
  w.put(s.iterations).put(s.cutbacks).put(s.contacts).put(s.seconds).put(s.relaxed).put(s.retried);
}
StepRecord get_record(ByteReader& r) {
  StepRecord s;
  s.step = r.get<int>(), s.pick = r.get<int>(), s.step_in_stage = r.get<int>(), s.stage_steps = r.get<int>();
  s.target = r.get_vector<int>(), s.z_top = r.get_vector<double>();
  s.force = r.get_vector<double>(), s.eyelet_error = r.get_vector<double>();
  s.yarn_margin = r.get_vector<double>(), s.stabilization_force = r.get<double>();
  s.iterations = r.get<int>(), s.cutbacks = r.get<int>(), s.contacts = r.get<int>();
  s.seconds = r.get<double>(), s.relaxed = r.get<int>(), s.retried = r.get<int>();
  return s;
}

// A state and, recursively, its parts (a split run).
void put_state(ByteWriter& w, const SimulationState& s) {
  w.put(s.stage).put(s.step_in_stage).put(s.step_counter);
  put_report(w, s.report);
  w.put_vector(std::vector<double>(s.x.data(), s.x.data() + s.x.size()));
  w.put_vector(std::vector<double>(s.x_previous.data(), s.x_previous.data() + s.x_previous.size()));
  put_contact(w, s.contact);
  w.put<std::uint64_t>(s.parts.size());
  for (const SimulationState& part : s.parts)
    put_state(w, part);
}
SimulationState get_state(ByteReader& r, int depth) {
  SimulationState s;
  s.stage = r.get<int>(), s.step_in_stage = r.get<int>(), s.step_counter = r.get<int>();
  s.report = get_report(r);
  const std::vector<double> x = r.get_vector<double>();
  s.x = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  const std::vector<double> xp = r.get_vector<double>();
  s.x_previous = Eigen::Map<const Eigen::VectorXd>(xp.data(), static_cast<Eigen::Index>(xp.size()));
  s.contact = get_contact(r);
  s.parts.resize(r.get_count(3 * sizeof(int)));
  if (!s.parts.empty() && depth > 0) r.fail("a part of a split state is split again");
  for (SimulationState& part : s.parts)
    part = get_state(r, depth + 1);
  return s;
}
Eigen::Index state_dofs(const SimulationState& s) {
  Eigen::Index n = s.x.size();
  for (const SimulationState& part : s.parts)
    n += state_dofs(part);
  return n;
}

}  // namespace

std::string encode_checkpoint(const HarnessCheckpoint& ck) {
  ByteWriter w;
  for (int i = 0; i < 8; ++i)
    w.put(kMagic[i]);
  w.put(kCheckpointFormat);
  w.put_string(ck.case_file).put(ck.case_hash).put_string(ck.card_file).put(ck.card_hash);
  w.put(ck.first_pick).put(ck.last_pick).put(ck.dofs).put_vector(ck.columns);
  put_state(w, ck.state);
  w.put<std::uint64_t>(ck.records.size());
  for (const StepRecord& rec : ck.records)
    put_record(w, rec);
  return w.bytes();
}

HarnessCheckpoint decode_checkpoint(const std::string& bytes, const std::string& source) {
  ByteReader r(bytes, source);
  if (bytes.compare(0, 8, kMagic) != 0) r.fail("not a heddle checkpoint");
  for (int i = 0; i < 8; ++i)
    r.get<char>();
  const auto format = r.get<std::uint32_t>();
  if (format != kCheckpointFormat)
    r.fail("checkpoint format " + std::to_string(format) + ", this heddle reads format " +
           std::to_string(kCheckpointFormat));
  HarnessCheckpoint ck;
  ck.case_file = r.get_string(), ck.case_hash = r.get<std::uint64_t>();
  ck.card_file = r.get_string(), ck.card_hash = r.get<std::uint64_t>();
  ck.first_pick = r.get<int>(), ck.last_pick = r.get<int>(), ck.dofs = r.get<int>();
  ck.columns = r.get_vector<int>();
  ck.state = get_state(r, 0);
  ck.records.resize(r.get_count(8 * sizeof(int)));
  for (StepRecord& rec : ck.records)
    rec = get_record(r);
  if (!r.at_end()) r.fail("trailing bytes after the last record");
  if (state_dofs(ck.state) != ck.dofs)
    r.fail("the state has " + std::to_string(state_dofs(ck.state)) + " DOFs, the header says " +
           std::to_string(ck.dofs));
  return ck;
}

std::uint64_t content_hash(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes)
    h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace heddle::full
