// The conformance checks (the contract at the top of c3to/testing/field_conformance.hpp).

#include "c3to/testing/field_conformance.hpp"
#include "probes.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <thread>

namespace c3to::testing {

using detail::describes_geometry;
using detail::inside_points;
using detail::near_surface_points;
using detail::nearest_margin;
using detail::query;
using detail::SeenCells;
using detail::str;
using detail::Tally;
using detail::to_points;
using detail::uniform_points;

Violations check_sign(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c,
                      const FieldRequest& r) {
  Violations out;
  Tally inside("sign", c), outside("sign", c);
  std::vector<Vec3> probes = uniform_points(w.region, 4000, 11);
  const std::vector<Vec3> near = near_surface_points(w, c.band, 2000, 12);
  probes.insert(probes.end(), near.begin(), near.end());
  const std::vector<Vec3> in = inside_points(w, 800, 21);
  probes.insert(probes.end(), in.begin(), in.end());
  const FieldSamples s = query(field, to_points(probes), false);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const double exact = w.truth.distance(probes[i]);
    if (std::abs(exact) <= c.accuracy) continue;
    // Unknown space under occupied is solid by definition: it must read < 0 inside the real
    // solids, and may read < 0 outside them.
    if (s.status[i] != PointStatus::kObserved && !(exact < 0.0 && describes_geometry(s.status[i], r))) continue;
    std::ostringstream d;
    d << "at " << str(probes[i]) << " (" << to_string(s.status[i]) << ") exact " << exact << " m, read "
      << s.distance[i] << " m";
    Tally& t = exact < 0.0 ? inside : outside;
    if ((exact < 0.0) == (s.distance[i] < 0.0) && s.distance[i] != 0.0) t.pass();
    else t.fail(d.str() + (exact < 0.0 ? ": inside a solid must read < 0" : ": outside must read > 0"));
  }
  // A map from scans observes little of a solid's interior: the count is required where unknown
  // space counts as solid.
  if (!c.has_unknown_space || r.unknown_space == "occupied") inside.report(out, "points inside solids");
  else inside.report_failures(out, "points inside solids");
  outside.report(out, "points outside solids");
  return out;
}

Violations check_zero_crossing(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c,
                               const FieldRequest& r) {
  Violations out;
  Tally t("zero_crossing", c);
  const double step = 1.5 * c.accuracy + 1e-3;
  std::vector<Vec3> surface, plus, minus;
  for (const Vec3& p : near_surface_points(w, 0.05, 1500, 13)) {
    Vec3 g;
    const double d = w.truth.distance(p, &g);
    const Vec3 s = p - d * g;
    Vec3 gs;
    if (std::abs(w.truth.distance(s, &gs)) > 1e-6) continue;  // not a clean projection (edges, corners)
    // Skip surface points near edges, where the normal offset leaves the nearest face.
    if (std::abs(w.truth.distance(s + step * gs) - step) > 1e-6 || std::abs(w.truth.distance(s - step * gs) + step) > 1e-6)
      continue;
    surface.push_back(s);
    plus.push_back(s + step * gs);
    minus.push_back(s - step * gs);
  }
  const FieldSamples a = query(field, to_points(plus), false), b = query(field, to_points(minus), false);
  for (std::size_t i = 0; i < surface.size(); ++i) {
    if (a.status[i] != PointStatus::kObserved || !describes_geometry(b.status[i], r)) continue;
    if (a.distance[i] > 0.0 && b.distance[i] < 0.0) {
      t.pass();
    } else {
      std::ostringstream d;
      d << "across the surface at " << str(surface[i]) << ": " << a.distance[i] << " m at +" << step << " m, "
        << b.distance[i] << " m at -" << step << " m (expected > 0 then < 0)";
      t.fail(d.str());
    }
  }
  // Under free, the inside of a surface seen only from outside is unknown: counted under occupied.
  if (!c.has_unknown_space || r.unknown_space == "occupied") t.report(out, "surface crossings");
  else t.report_failures(out, "surface crossings");
  return out;
}

Violations check_accuracy(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  Tally t("accuracy", c);
  const std::vector<Vec3> probes = near_surface_points(w, c.band, 2000, 14);
  const FieldSamples s = query(field, to_points(probes), false);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (s.status[i] != PointStatus::kObserved) continue;
    const double exact = w.truth.distance(probes[i]);
    if (std::abs(s.distance[i] - exact) <= c.accuracy) {
      t.pass();
    } else {
      std::ostringstream d;
      d << "at " << str(probes[i]) << " exact " << exact << " m, read " << s.distance[i] << " m (accuracy "
        << c.accuracy << " m)";
      t.fail(d.str());
    }
  }
  t.report(out, "observed points near surfaces");
  return out;
}

Violations check_gradient(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  Tally fd("gradient", c), direction("gradient", c);
  std::vector<Vec3> probes;
  for (const Vec3& p : near_surface_points(w, c.band, 3000, 15)) {
    if (std::abs(w.truth.distance(p)) >= 2.0 * c.accuracy + 1e-3) probes.push_back(p);
    if (probes.size() == 600) break;
  }
  const Eigen::Index n = Eigen::Index(probes.size());
  // Each probe and its six neighbours at +-fd_step, in one batch.
  Points all(3, 7 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    all.col(7 * i) = probes[std::size_t(i)];
    for (int a = 0; a < 3; ++a) {
      all.col(7 * i + 1 + 2 * a) = probes[std::size_t(i)] + c.fd_step * Vec3::Unit(a);
      all.col(7 * i + 2 + 2 * a) = probes[std::size_t(i)] - c.fd_step * Vec3::Unit(a);
    }
  }
  const FieldSamples s = query(field, all, true);
  for (Eigen::Index i = 0; i < n; ++i) {
    bool observed = true;
    for (int k = 0; k < 7; ++k) observed &= s.status[std::size_t(7 * i + k)] == PointStatus::kObserved;
    if (!observed) continue;
    const Vec3 p = probes[std::size_t(i)];
    const Vec3 g = s.gradient.col(7 * i);
    Vec3 diff;
    for (int a = 0; a < 3; ++a) diff[a] = (s.distance[7 * i + 1 + 2 * a] - s.distance[7 * i + 2 + 2 * a]) / (2 * c.fd_step);
    if ((g - diff).cwiseAbs().maxCoeff() <= c.gradient_tolerance && g.allFinite()) {
      fd.pass();
    } else {
      std::ostringstream d;
      d << "at " << str(p) << " gradient " << str(g) << ", finite differences " << str(diff) << " (tolerance "
        << c.gradient_tolerance << ")";
      fd.fail(d.str());
    }
    // "The nearest surface" is ambiguous where two are within the field's accuracy of each other.
    if (nearest_margin(w.truth, p) <= 2.0 * c.accuracy) continue;
    Vec3 exact;
    w.truth.distance(p, &exact);
    if (g.norm() > 0.0 && g.dot(exact) >= 0.5 * g.norm()) {
      direction.pass();
    } else {
      std::ostringstream d;
      d << "at " << str(p) << " gradient " << str(g) << " does not point away from the nearest surface (exact "
        << str(exact) << ")";
      direction.fail(d.str());
    }
  }
  fd.report(out, "observed points (finite differences)");
  direction.report(out, "observed points (direction)");
  return out;
}

Violations check_status(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c,
                        const FieldRequest& r) {
  Violations out;
  const Aabb b = field.bounds();
  if (b.empty()) {
    out.push_back({"status", "bounds() is empty"});
    return out;
  }
  // Outside: beyond each face and corner of bounds(), 0.05 .. 1 m out.
  std::vector<Vec3> outside;
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 half = 0.5 * b.size(), centre = b.centre();
  for (int i = 0; i < 200; ++i) {
    Vec3 dir(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    dir /= dir.cwiseAbs().cwiseQuotient(half).maxCoeff();  // onto the box's surface
    const Vec3 on = centre + dir;
    outside.push_back(on + (0.05 + 0.95 * u(rng)) * (on - centre).normalized());
  }
  const FieldSamples s = query(field, to_points(outside), true);
  int wrong_status = 0;
  for (std::size_t i = 0; i < outside.size(); ++i) {
    const Vec3& p = outside[i];
    std::ostringstream at;
    at << "outside bounds at " << str(p) << ": ";
    if (s.status[i] != PointStatus::kOutside) {
      if (++wrong_status <= 3) out.push_back({"status", at.str() + "status " + to_string(s.status[i]) + ", expected outside"});
      continue;
    }
    if (!std::isfinite(s.distance[i]) || !s.gradient.col(Eigen::Index(i)).allFinite()) {
      out.push_back({"status", at.str() + "the value or gradient is not finite"});
    } else if (c.has_unknown_space && r.unknown_space == "fixed" &&
               (s.distance[i] != r.unknown_distance || !s.gradient.col(Eigen::Index(i)).isZero())) {
      out.push_back({"status", at.str() + "read " + std::to_string(s.distance[i]) + " m under fixed, expected unknown_distance " +
                                   std::to_string(r.unknown_distance) + " m with zero gradient"});
    } else if (c.has_unknown_space && r.unknown_space == "occupied" && !(s.distance[i] < 0.0)) {
      out.push_back({"status", at.str() + "read " + std::to_string(s.distance[i]) + " m under occupied, expected < 0"});
    } else if (c.exact_outside && std::abs(s.distance[i] - w.truth.distance(p)) > c.accuracy) {
      out.push_back({"status", at.str() + "read " + std::to_string(s.distance[i]) + " m, exact " +
                                   std::to_string(w.truth.distance(p)) + " m"});
    }
    if (out.size() > 20) return out;
  }
  if (wrong_status > 3) out.push_back({"status", std::to_string(wrong_status) + " outside points in all had another status"});
  // Non-finite points.
  Points bad(3, 2);
  bad.col(0) = Vec3(std::nan(""), 0.0, 0.0);
  bad.col(1) = Vec3(0.0, std::numeric_limits<double>::infinity(), 0.0);
  const FieldSamples nf = query(field, bad, true);
  for (int i = 0; i < 2; ++i) {
    if (nf.status[std::size_t(i)] != PointStatus::kOutside || !std::isfinite(nf.distance[i]) || !nf.gradient.col(i).allFinite()) {
      out.push_back({"status", std::string("a non-finite point read ") + to_string(nf.status[std::size_t(i)]) + " " +
                                   std::to_string(nf.distance[i]) + " m: expected status outside and finite values"});
    }
  }
  if (!c.has_unknown_space) return out;
  // Unobserved: points no ray came near. A field may call them unknown (then the value follows
  // unknown_space) or, for a coarse notion of observed, observed.
  static thread_local const ConformanceWorld* cached_world = nullptr;
  static thread_local std::vector<Vec3> unseen;
  if (cached_world != &w) {
    const SeenCells seen(w);
    unseen.clear();
    for (const Vec3& p : uniform_points(w.region, 6000, 17)) {
      if (!seen.seen(p)) unseen.push_back(p);
    }
    cached_world = &w;
  }
  const FieldSamples us = query(field, to_points(unseen), true);
  Tally t("status", c);
  for (std::size_t i = 0; i < unseen.size(); ++i) {
    if (us.status[i] != PointStatus::kUnknown) continue;
    std::ostringstream d;
    d << "unobserved point " << str(unseen[i]) << " read " << us.distance[i] << " m under unknown_space: " << r.unknown_space;
    const double v = us.distance[i];
    if (!std::isfinite(v)) t.fail(d.str() + ": not finite");
    else if (r.unknown_space == "occupied" && !(v < 0.0)) t.fail(d.str() + ": expected < 0");
    else if (r.unknown_space == "fixed" && (v != r.unknown_distance || !us.gradient.col(Eigen::Index(i)).isZero()))
      t.fail(d.str() + ": expected unknown_distance " + std::to_string(r.unknown_distance) + " with zero gradient");
    else t.pass();
  }
  t.report(out, "unobserved points reported unknown");
  return out;
}

Violations check_batch(const DistanceField& field, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  std::vector<Vec3> probes = uniform_points(w.region, 300, 18);
  const std::vector<Vec3> near = near_surface_points(w, c.band, 200, 19);
  probes.insert(probes.end(), near.begin(), near.end());
  const FieldSamples batch = query(field, to_points(probes), true);
  for (std::size_t i = 0; i < probes.size(); ++i) {
    const FieldSamples one = query(field, Points(probes[i]), true);
    const double dd = std::abs(one.distance[0] - batch.distance[Eigen::Index(i)]);
    const double dg = (one.gradient.col(0) - batch.gradient.col(Eigen::Index(i))).cwiseAbs().maxCoeff();
    if (one.status[0] != batch.status[i] || !(dd <= c.batch_tolerance) || !(dg <= c.batch_tolerance)) {
      std::ostringstream d;
      d << "at " << str(probes[i]) << " one point read " << one.distance[0] << " m (" << to_string(one.status[0])
        << "), in a batch " << batch.distance[Eigen::Index(i)] << " m (" << to_string(batch.status[i])
        << "); gradients differ by " << dg;
      out.push_back({"batch", d.str()});
      if (out.size() >= 5) break;
    }
  }
  return out;
}

Violations check_threads(FieldSource& source, const ConformanceWorld& w, const FieldContract& c) {
  Violations out;
  const FieldPtr snap = source.snapshot();
  if (!snap) return {{"threads", "snapshot() is null"}};
  std::vector<Vec3> probes = uniform_points(w.region, 1000, 20);
  const Points p = to_points(probes);
  const FieldSamples reference = query(*snap, p, true);
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) {
    threads.emplace_back([&] {
      for (int round = 0; round < 4; ++round) {
        const FieldSamples s = query(*snap, p, true);
        if (s.distance != reference.distance || s.gradient != reference.gradient || s.status != reference.status) ++mismatches;
      }
    });
  }
  const std::uint64_t before = snap->revision();
  std::string integrate_error;
  if (source.map_updater() && !w.extra_scans.empty()) {
    try {
      integrate_scans(source, w.extra_scans);
    } catch (const std::exception& e) {
      integrate_error = e.what();
    }
  }
  for (auto& t : threads) t.join();
  if (mismatches > 0) {
    out.push_back({"threads", std::to_string(mismatches.load()) + " of 16 concurrent queries of one snapshot differed from the "
                                                                  "single-threaded answer"});
  }
  if (!integrate_error.empty()) out.push_back({"threads", "integrate() threw: " + integrate_error});
  if (source.map_updater() && !w.extra_scans.empty()) {
    const FieldSamples after = query(*snap, p, true);
    if (after.distance != reference.distance || after.status != reference.status) {
      out.push_back({"threads", "a snapshot changed after integrate(): snapshots must be immutable"});
    }
    const FieldPtr next = source.snapshot();
    if (!next || next->revision() <= before) {
      out.push_back({"threads", "integrate() published no snapshot with a larger revision"});
    }
  }
  return out;
}

}  // namespace c3to::testing
