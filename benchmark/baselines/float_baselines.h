// SPDX-License-Identifier: GPL-3.0-or-later
// FLOATING-POINT BASELINES of the lower bound, for the exactness benchmark only (never the
// library's default, never used by divsep): what the paper's doubles compute, and an exact
// judge of what they return.
//
//   float_pairwise      the paper's Algorithm 1 in double: normal lines, all pairwise
//                       intersections, sign tests in double (the paper's cross product, or
//                       CGAL::orientation: Float_sign), the same dedupe / domination / cover
//   float_triangulated  the paper's workaround: the intersection points triangulated (Delaunay,
//                       inexact kernel), the triangle centroids as rotation centres
//   the library's own engines instantiated on an inexact kernel (Normal_line_walk_2,
//                       Normal_line_arrangement_2, Twist_cone_arrangement_2)
//
// judge() re-checks a float family against the exact contacts and predicates.

#ifndef DIVSEP_BENCHMARK_FLOAT_BASELINES_H
#define DIVSEP_BENCHMARK_FLOAT_BASELINES_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace divsep_baseline {

namespace SLB = CGAL::Separation_lower_bound_2;
typedef CGAL::Simple_cartesian<double> Double_kernel;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;

/// The exact contact points rounded to the nearest doubles (the paper reads its input into doubles).
template <class KF, class KE>
std::vector<SLB::Contact_point_2<KF>> rounded_contacts(const std::vector<SLB::Contact_point_2<KE>>& exact)
{
  std::vector<SLB::Contact_point_2<KF>> out;
  for(const auto& c : exact) {
    std::vector<typename KF::Vector_2> normals;
    for(const auto& n : c.normals) normals.emplace_back(CGAL::to_double(n.x()), CGAL::to_double(n.y()));
    out.push_back(SLB::Contact_point_2<KF>{c.id, typename KF::Point_2(CGAL::to_double(c.point.x()), CGAL::to_double(c.point.y())),
                                           c.kind, std::move(normals), c.edge, c.vertex});
  }
  return out;
}

/// How a rotation's sign test is written in doubles. The two agree in real arithmetic
/// ((p - c) x (p + n - c) = (p - c) x n) and differ after rounding:
/// - `cross`: the paper's formula, the sign of w (p - c) x n (the normal component of the velocity
///   w perp(p - c) at p); the baselines' default;
/// - `orientation`: `CGAL::orientation(c, p, p + n)`, the form of the library's exact predicate
///   (`constraint_sign()`), evaluated in doubles. Far from p all its terms cancel: at a centre some
///   1e16 away (two nearly parallel normal lines) it returns 0, "on the line", for every contact.
enum class Float_sign { cross, orientation };

/// The sign of the constraint of normal `n` at `p` under `m`, in `KF`, written as `form` says.
template <class KF>
int float_constraint_sign(const typename KF::Point_2& p, const typename KF::Vector_2& n, const SLB::Motion_2<KF>& m, Float_sign form)
{
  if(!m.is_rotation() || form == Float_sign::orientation) return SLB::constraint_sign<KF>(p, n, m);
  const typename KF::FT cross = (p.x() - m.center.x()) * n.y() - (p.y() - m.center.y()) * n.x();
  return m.sign * static_cast<int>(CGAL::sign(cross));
}

/// The contacts `m` frees by the tests of `form` (the combination of `SLB::is_feasible()`).
template <class KF>
SLB::Bitset float_feasible_set(const std::vector<SLB::Contact_point_2<KF>>& contacts, const SLB::Motion_2<KF>& m, Float_sign form)
{
  SLB::Bitset b(contacts.size());
  for(std::size_t i = 0; i < contacts.size(); ++i) {
    const auto& c = contacts[i];
    const bool s0 = float_constraint_sign<KF>(c.point, c.normals[0], m, form) >= 0;
    const auto s1 = [&] { return float_constraint_sign<KF>(c.point, c.normals[1], m, form) >= 0; };
    b[i] = c.kind == SLB::Contact_kind::edge ? s0 : c.kind == SLB::Contact_kind::convex ? (s0 || s1()) : (s0 && s1());
  }
  return b;
}

/// Both senses of rotation about `c`, each with its set by the tests of `form`.
template <class KF, class F>
void float_rotations_about(const std::vector<SLB::Contact_point_2<KF>>& contacts, const typename KF::Point_2& c, Float_sign form, F& f)
{
  for(int s : {1, -1}) {
    const SLB::Motion_2<KF> m = SLB::Motion_2<KF>::rotation(c, s);
    f(m, float_feasible_set(contacts, m, form));
  }
}

/// The crossing of the normal lines p + t n and q + t m, computed in `KF` (two-point lines,
/// `CGAL::intersection`); nothing if `KF` finds them parallel.
template <class KF>
std::optional<typename KF::Point_2> float_crossing(const typename KF::Point_2& p, const typename KF::Vector_2& n,
                                                   const typename KF::Point_2& q, const typename KF::Vector_2& m)
{
  const typename KF::Line_2 la(p, p + n), lb(q, q + m);
  if(CGAL::parallel(la, lb)) return std::nullopt;
  const auto inter = CGAL::intersection(la, lb);
  if(!inter) return std::nullopt;
  if(const typename KF::Point_2* c = boost::get<typename KF::Point_2>(&*inter)) return *c;
  return std::nullopt;
}

/// Every crossing of two normal lines (`float_crossing()`).
template <class KF>
std::vector<typename KF::Point_2> float_crossings(const std::vector<SLB::Contact_point_2<KF>>& contacts)
{
  const auto cons = SLB::normal_constraints(contacts);
  std::vector<typename KF::Point_2> points;
  for(std::size_t a = 0; a < cons.size(); ++a)
    for(std::size_t b = a + 1; b < cons.size(); ++b)
      if(const auto c = float_crossing<KF>(cons[a].point, cons[a].normal, cons[b].point, cons[b].normal)) points.push_back(*c);
  return points;
}

/// float_pairwise: the paper's Algorithm 1 with every construction and predicate in `KF`: both
/// senses of rotation about every crossing of two normal lines (about the contact points if no
/// two cross), and the translations; sign tests written as `form` says.
template <class KF>
SLB::Maximal_family_2<KF> float_pairwise(const std::vector<SLB::Contact_point_2<KF>>& contacts, Float_sign form = Float_sign::cross)
{
  return SLB::maximal_family<KF>(contacts.size(), [&](auto f) {
    const auto points = float_crossings(contacts);
    for(const auto& c : points) float_rotations_about(contacts, c, form, f);
    if(points.empty())
      for(const auto& x : SLB::normal_constraints(contacts)) float_rotations_about(contacts, x.point, form, f);
    SLB::internal::for_each_translation_candidate_from_scratch(contacts, f);
  });
}

/// float_triangulated: the pairwise crossings, Delaunay-triangulated (Epick); both senses of
/// rotation about every triangle's centroid, plus the translations; sets by the tests of `form`.
template <class KF>
SLB::Maximal_family_2<KF> float_triangulated(const std::vector<SLB::Contact_point_2<KF>>& contacts, Float_sign form = Float_sign::cross)
{
  std::vector<Epick::Point_2> points;
  for(const auto& p : float_crossings(contacts)) points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  return SLB::maximal_family<KF>(contacts.size(), [&](auto f) {
    CGAL::Delaunay_triangulation_2<Epick> dt(points.begin(), points.end());
    std::size_t faces = 0;
    for(auto fh = dt.finite_faces_begin(); fh != dt.finite_faces_end(); ++fh, ++faces) {
      const Epick::Point_2 c = CGAL::centroid(fh->vertex(0)->point(), fh->vertex(1)->point(), fh->vertex(2)->point());
      float_rotations_about(contacts, typename KF::Point_2(c.x(), c.y()), form, f);
    }
    if(faces == 0) // fewer than three points, or all collinear: the points themselves
      for(const auto& p : points) float_rotations_about(contacts, typename KF::Point_2(p.x(), p.y()), form, f);
    SLB::internal::for_each_translation_candidate_from_scratch(contacts, f);
  });
}

/// The motion `m` of a float family, read exactly (a double is a rational).
template <class KE, class KF>
SLB::Motion_2<KE> exact_motion(const SLB::Motion_2<KF>& m)
{
  typedef typename KE::FT FT;
  if(m.is_rotation())
    return SLB::Motion_2<KE>::rotation(typename KE::Point_2(FT(CGAL::to_double(m.center.x())), FT(CGAL::to_double(m.center.y()))), m.sign);
  return SLB::Motion_2<KE>::translation(typename KE::Vector_2(FT(CGAL::to_double(m.direction.x())), FT(CGAL::to_double(m.direction.y()))));
}

/// A baseline's result judged exactly.
struct Judgement
{
  std::string status = "ok";   ///< "ok", or how the baseline failed
  std::size_t sets = 0;        ///< maximal sets the baseline found
  std::size_t lower_bound = 0; ///< its claimed lower bound (same set-cover engine)
  bool optimal = false;        ///< the cover was solved to optimality
  std::size_t invalid_cover = 0; ///< cover sets claiming a contact its motion cannot free, exactly
  std::size_t invalid_sets = 0;  ///< the same over all its maximal sets
  std::size_t unsound_sets = 0;  ///< its sets that no rigid motion frees: in no exact maximal set
  std::size_t missed = 0;        ///< exact maximal sets the baseline does not have
  double seconds = 0;            ///< baseline time: candidates, maximal sets and cover
};

/// True iff every contact claimed by `set` is exactly feasible for `m` read exactly.
template <class KE, class KF>
bool claims_hold(const std::vector<SLB::Contact_point_2<KE>>& exact, const SLB::Motion_2<KF>& m, const SLB::Bitset& set)
{
  const SLB::Motion_2<KE> e = exact_motion<KE>(m);
  for(std::size_t c = set.find_first(); c != SLB::Bitset::npos; c = set.find_next(c))
    if(!SLB::is_feasible(exact[c], e)) return false;
  return true;
}

/// Solves the cover of a float family and judges it against the exact maximal sets.
template <class KE, class KF>
Judgement judge(const std::vector<SLB::Contact_point_2<KE>>& exact, const std::vector<SLB::Bitset>& exact_maximal,
                const SLB::Maximal_family_2<KF>& family, const SLB::Set_cover::Options& options, double family_seconds)
{
  Judgement j;
  j.sets = family.sets.size();
  const std::set<SLB::Bitset> found(family.sets.begin(), family.sets.end());
  for(const auto& s : exact_maximal) j.missed += !found.count(s);
  for(std::size_t s = 0; s < family.sets.size(); ++s) j.invalid_sets += !claims_hold(exact, family.motions[s], family.sets[s]);
  // a set is sound iff it lies in some exact maximal set (the exact sets through its rarest element)
  std::vector<std::vector<std::size_t>> containing(exact.size());
  for(std::size_t i = 0; i < exact_maximal.size(); ++i)
    for(std::size_t e = exact_maximal[i].find_first(); e != SLB::Bitset::npos; e = exact_maximal[i].find_next(e))
      containing[e].push_back(i);
  for(const auto& s : family.sets) {
    std::size_t rare = s.find_first();
    for(std::size_t e = s.find_first(); e != SLB::Bitset::npos; e = s.find_next(e))
      if(containing[e].size() < containing[rare].size()) rare = e;
    bool sound = false;
    for(std::size_t i : containing[rare])
      if(s.is_subset_of(exact_maximal[i])) { sound = true; break; }
    j.unsound_sets += !sound;
  }
  SLB::Bitset all(exact.size());
  for(const auto& s : family.sets) all |= s;
  if(!all.all()) { // some contact is in no set: the cover (and the "bound") does not exist
    j.status = "a contact in no set";
    j.seconds = family_seconds;
    return j;
  }
  const auto t = std::chrono::steady_clock::now();
  const SLB::Set_cover::Result cover = SLB::Set_cover::solve(exact.size(), family.sets, options);
  j.seconds = family_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  j.lower_bound = cover.lower_bound;
  j.optimal = cover.optimal;
  for(std::size_t s : cover.cover) j.invalid_cover += !claims_hold(exact, family.motions[s], family.sets[s]);
  return j;
}

} // namespace divsep_baseline

#endif // DIVSEP_BENCHMARK_FLOAT_BASELINES_H
