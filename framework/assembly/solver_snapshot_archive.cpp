#include "framework/assembly/solver_snapshot_archive.hpp"

#include <algorithm>
#include <cmath>

namespace xefg {

namespace {

void put_eigen(std::ostream& out, const Vector& v) {
  binary::put(out, static_cast<std::uint64_t>(v.size()));
  binary::put_array(out, v.data(), static_cast<std::size_t>(v.size()));
}

/// A vector of finite values (the state of a solid is finite wherever the physics holds).
std::vector<double> get_finite(binary::CheckpointReader& in, const char* what) {
  std::vector<double> values = in.get_vector<double>(what);
  in.require(std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); }),
             std::string(what) + " holds a non-finite value");
  return values;
}

Vector get_eigen(binary::CheckpointReader& in, const char* what) {
  const std::vector<double> values = get_finite(in, what);
  return Eigen::Map<const Vector>(values.data(), static_cast<Index>(values.size()));
}

}  // namespace

void put_solver_snapshot(std::ostream& out, const SolverSnapshot& s) {
  binary::put(out, s.time), binary::put(out, s.previous_time);
  binary::put(out, static_cast<std::uint8_t>(s.indefinite));
  put_eigen(out, s.u);
  put_eigen(out, s.previous_u);
  binary::put(out, static_cast<std::uint64_t>(s.committed.size()));
  for (const auto& h : s.committed) binary::put_vector(out, h);
  put_eigen(out, s.velocity);
  binary::put_vector(out, s.scalars);
  binary::put_vector(out, s.evaluation);
}

SolverSnapshot get_solver_snapshot(binary::CheckpointReader& in) {
  SolverSnapshot s;
  for (double* t : {&s.time, &s.previous_time}) {
    in.get(*t, "a time");
    in.require(std::isfinite(*t), "a time is not finite");
  }
  s.indefinite = in.get<std::uint8_t>("a flag") != 0;
  s.u = get_eigen(in, "the unknowns");
  s.previous_u = get_eigen(in, "the previous unknowns");
  s.committed.resize(in.get_count(sizeof(std::uint64_t), "the history terms"));
  for (auto& h : s.committed) h = get_finite(in, "a history term");
  s.velocity = get_eigen(in, "the velocity");
  s.scalars = get_finite(in, "the integrator's scalars");
  s.evaluation = get_finite(in, "the last evaluation");
  return s;
}

}  // namespace xefg
