// The conformance suite: builds the fields once per request and runs the checks on them.

#include "c3to/testing/field_conformance.hpp"

#include <c3to/error.hpp>

#include <sstream>

namespace c3to::testing {

void integrate_scans(FieldSource& source, const std::vector<SensorScan>& scans) {
  MapUpdater* updater = source.map_updater();
  if (updater == nullptr) throw Error("integrate_scans: the field source has no map updater");
  for (const SensorScan& scan : scans) updater->integrate(scan.cloud, scan.sensor);
  updater->wait_until_current();
}

std::string format(const Violations& violations, std::size_t limit) {
  std::ostringstream s;
  for (std::size_t i = 0; i < violations.size() && i < limit; ++i) {
    s << "  [" << violations[i].check << "] " << violations[i].detail << '\n';
  }
  if (violations.size() > limit) s << "  ... and " << violations.size() - limit << " more\n";
  return s.str();
}

ConformanceSuite::ConformanceSuite(FieldFactory factory, FieldContract contract, const ConformanceWorld& world)
    : factory_(std::move(factory)), contract_(contract), world_(world) {}

std::shared_ptr<FieldSource> ConformanceSuite::source(const FieldRequest& request, Violations& out) {
  const std::string key = request.unknown_space + "/" + std::to_string(request.unknown_distance);
  for (const auto& [k, s] : built_) {
    if (k == key) return s;
  }
  std::shared_ptr<FieldSource> s;
  try {
    s = factory_(request);
    if (!s || !s->snapshot()) throw Error("the factory returned no field or no snapshot");
  } catch (const std::exception& e) {
    out.push_back({"build", "unknown_space " + request.unknown_space + ": " + e.what()});
    return nullptr;
  }
  built_.emplace_back(key, s);
  return s;
}

std::shared_ptr<FieldSource> ConformanceSuite::field(const FieldRequest& request) {
  Violations v;
  auto s = source(request, v);
  if (!s) throw Error("field conformance: " + (v.empty() ? std::string("no field") : v.front().detail));
  return s;
}

namespace {
void append(Violations& to, const Violations& from) { to.insert(to.end(), from.begin(), from.end()); }
}  // namespace

Violations ConformanceSuite::geometry() {
  Violations out;
  const FieldRequest free;  // unknown_space: free
  auto s = source(free, out);
  if (!s) return out;
  const FieldPtr f = s->snapshot();
  append(out, check_sign(*f, world_, contract_, free));
  append(out, check_zero_crossing(*f, world_, contract_, free));
  append(out, check_accuracy(*f, world_, contract_));
  append(out, check_gradient(*f, world_, contract_));
  if (contract_.has_unknown_space) {
    // Under occupied the sign must hold in unknown space as well.
    FieldRequest occupied;
    occupied.unknown_space = "occupied";
    if (auto o = source(occupied, out)) {
      append(out, check_sign(*o->snapshot(), world_, contract_, occupied));
      append(out, check_zero_crossing(*o->snapshot(), world_, contract_, occupied));
    }
  }
  return out;
}

Violations ConformanceSuite::status() {
  Violations out;
  const std::vector<std::string> policies =
      contract_.has_unknown_space ? std::vector<std::string>{"occupied", "free", "fixed"} : std::vector<std::string>{"free"};
  for (const std::string& policy : policies) {
    FieldRequest r;
    r.unknown_space = policy;
    if (auto s = source(r, out)) append(out, check_status(*s->snapshot(), world_, contract_, r));
  }
  return out;
}

Violations ConformanceSuite::batch() {
  Violations out;
  if (auto s = source(FieldRequest{}, out)) append(out, check_batch(*s->snapshot(), world_, contract_));
  return out;
}

Violations ConformanceSuite::threads() {
  Violations out;
  // A field of its own: integrating the extra scan changes it.
  std::shared_ptr<FieldSource> s;
  try {
    s = factory_(FieldRequest{});
  } catch (const std::exception& e) {
    out.push_back({"build", e.what()});
    return out;
  }
  if (!s || !s->snapshot()) return {{"build", "the factory returned no field or no snapshot"}};
  append(out, check_threads(*s, world_, contract_));
  return out;
}

Violations ConformanceSuite::all() {
  Violations out = geometry();
  append(out, status());
  append(out, batch());
  append(out, threads());
  return out;
}

}  // namespace c3to::testing
