// SPDX-License-Identifier: GPL-3.0-or-later
// This file is part of divsep, an add-on package for CGAL.

#ifndef CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_WALK_2_H
#define CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_WALK_2_H

#include <CGAL/Separation_lower_bound_2/Candidate_motions_2.h>
#include <CGAL/Separation_lower_bound_2/internal/exact_value.h>
#include <CGAL/Separation_lower_bound_2/internal/ordered_pipeline.h>

#include <CGAL/Interval_nt.h>

#include <boost/functional/hash.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <numeric>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Separation_lower_bound_2 {

/*!
\ingroup PkgSeparationLowerBound2Ref

The vertices of the normal-line arrangement enumerated line by line, without
building the arrangement: for each distinct normal line, the parameters of its
crossings with every other line are sorted exactly and grouped (concurrent
lines give one vertex); a vertex is reported by the first of its lines only.
Along a line, the sign of every other constraint follows from the sorted order
alone (it changes exactly at its crossing), so after the sort no geometric
predicate is evaluated. Memory is O(lines + contacts) besides what `f` keeps.

Same candidates and feasible sets as `Normal_line_arrangement_2` (a tested
identity), several times faster, and usable where the full arrangement would not
fit in memory.
*/
template <class K>
class Normal_line_walk_2
{
public:
  /// The walk over the normal lines of `contacts` (which must outlive it): the lines, their
  /// crossings sorted exactly.
  explicit Normal_line_walk_2(const std::vector<Contact_point_2<K>>& contacts)
    : m_contacts(contacts), m_constraints(normal_constraints(contacts)), m_first(internal::first_constraints(contacts))
  {
    // distinct lines: normalised exact coefficients (a, b, c) of a x + b y + c = 0
    typedef typename K::FT FT;
    std::map<std::array<FT, 3>, std::size_t> lines;
    m_rep.resize(m_constraints.size());
    for(std::size_t k = 0; k < m_constraints.size(); ++k) {
      const auto& x = m_constraints[k];
      FT a = -x.normal.y(), b = x.normal.x(), c = x.normal.y() * x.point.x() - x.normal.x() * x.point.y();
      const FT lead = (a != 0) ? a : b;
      std::array<FT, 3> key{a / lead, b / lead, c / lead};
      for(FT& v : key) CGAL::exact(v);
      m_rep[k] = lines.emplace(key, k).first->second;
    }
    m_lines = lines.size();
    m_line_rank.assign(m_constraints.size(), 0);
    for(std::size_t k = 0; k < m_constraints.size(); ++k)
      if(m_rep[k] == k) {
        m_line_rank[k] = m_line_list.size();
        m_line_list.push_back(k);
        m_line_object.emplace_back(m_constraints[k].point, m_constraints[k].normal);
      }
    for(std::size_t k = 0; k < m_constraints.size() && !m_any_crossing; ++k)
      m_any_crossing = CGAL::orientation(m_constraints[0].normal, m_constraints[k].normal) != CGAL::COLLINEAR;
    for(const auto& c : contacts) m_convex_contacts = m_convex_contacts || c.kind == Contact_kind::convex;
    // the coordinates of every constraint, exact and enclosed in intervals, for the walk
    m_exact.resize(m_constraints.size());
    m_interval.resize(m_constraints.size());
    for(std::size_t k = 0; k < m_constraints.size(); ++k) {
      const auto& x = m_constraints[k];
      m_exact[k] = {internal::exact_value(x.point.x()), internal::exact_value(x.point.y()),
                    internal::exact_value(x.normal.x()), internal::exact_value(x.normal.y())};
      for(int c = 0; c < 4; ++c) m_interval[k][c] = CGAL::Interval_nt<false>(CGAL::to_interval(m_exact[k][c]));
    }
    for(std::size_t k : m_line_list) {
      bool moderate = true;
      for(int c = 0; c < 4; ++c) moderate = moderate && (std::max)(-m_interval[k][c].inf(), m_interval[k][c].sup()) < 1e50;
      m_moderate.push_back(moderate);
    }
  }

  std::size_t number_of_lines() const { return m_lines; } ///< distinct normal lines

  /// Stops every later walk at `deadline`, checked before each line: the candidates reported
  /// until then are then incomplete and `stopped()` is true.
  void set_deadline(std::chrono::steady_clock::time_point deadline) { m_deadline = deadline; }
  /// Called before each line with the fraction of the walk done (in [0, 1], over all the walk's
  /// passes); returning false stops the walk as the deadline does (a memory limit, a user's abort).
  void set_monitor(std::function<bool(double)> monitor) { m_monitor = std::move(monitor); }
  /// Threads of the walk (0, the default: `std::thread::hardware_concurrency()`, one below 128
  /// lines). The lines are
  /// walked in parallel and the results merged in line order: the candidates reported, their order
  /// and their sets are the same for every number of threads. The monitor is called from the
  /// calling thread only.
  void set_threads(std::size_t threads) { m_threads = threads; }
  /// True when the last walk was stopped by the deadline or the monitor: its candidates are incomplete.
  bool stopped() const { return m_stopped; }
  /// Vertices reported by the last `for_each_candidate()`.
  std::size_t number_of_vertices() const { return m_vertices; }

  /*!
  A candidate motion in a few bytes: the rotation with sense `sign` about the crossing of the
  normal lines of constraints `line` and `other`, or (`other == no_line`) the motion `line` of the
  extra candidates (translations; rotations about a point of every line when no two lines cross).
  `motion()` constructs it exactly.
  */
  struct Candidate
  {
    static constexpr std::uint32_t no_line = 0xffffffffu; ///< `other` of an extra candidate
    std::uint32_t line = 0;         ///< a constraint on the first line, or the index of an extra candidate
    std::uint32_t other = no_line;  ///< a constraint on the second line
    signed char sign = 1;           ///< +1 counter-clockwise, -1 clockwise
    /// 0 and 1: counter-clockwise and clockwise rotations about a vertex, 2: the extra candidates.
    int slot() const { return other == no_line ? 2 : (sign > 0 ? 0 : 1); }
  };

  /// The exact motion of a candidate of the last `for_each_keyed_candidate()`.
  Motion_2<K> motion(const Candidate& c) const
  {
    if(c.other == Candidate::no_line) return m_extra[c.line];
    const std::size_t a = m_line_rank[c.line], b = m_line_rank[c.other];
    if(m_moderate[a] && m_moderate[b]) {
      // the kernel's own intersection: with a lazy kernel (Epeck) an interval approximation whose
      // exact value is computed only if a predicate needs it (coordinates below 1e50, so that the
      // approximation cannot overflow)
      const auto crossing = CGAL::intersection(m_line_object[a], m_line_object[b]);
      if(const typename K::Point_2* p = crossing ? boost::get<typename K::Point_2>(&*crossing) : nullptr)
        return Motion_2<K>::rotation(*p, c.sign);
    }
    typedef typename K::FT FT;
    const auto& base = m_exact[c.line];
    const ET t = crossing_parameter(c.line, c.other);
    return Motion_2<K>::rotation(typename K::Point_2(FT(base[0] + t * base[2]), FT(base[1] + t * base[3])), c.sign);
  }

  /// Calls `f(const Motion_2<K>&, const Bitset&)` for every candidate motion and its feasible set.
  template <class F>
  void for_each_candidate(F f)
  {
    for_each_keyed_candidate([&](const Candidate& c, const Bitset& b) { f(motion(c), b); });
  }

  /*!
  Calls `f(const Candidate&, const Bitset&)` for every candidate motion and its feasible set: the
  same candidates as `for_each_candidate()`, the motions not constructed (`motion()` does that for
  the few that are kept, `maximal_family_of()`).

  The crossings along a line are sorted by interval enclosures of their parameters (computed in
  double precision with directed rounding from the exact coordinates); the exact parameters are
  computed and compared only inside runs of overlapping intervals, where concurrent lines (equal
  parameters) are found. So the order and the vertices are exact, at nearly the cost of a sort of
  doubles.

  With `maximal_only`, the candidates whose sets are found to be strictly inside another
  candidate's set by the local test below are not reported (the others are, duplicates included).
  When `local_test_is_complete()`, every reported set is maximal; otherwise the reported ones
  still need a dominance filter (`maximal_family_of()` does it).

  The local test compares neighbours of the arrangement of great circles on the sphere of twists
  (the cone arrangement of the linear-algebraic method, whose vertices are our rotations, both
  senses, and translations): consecutive vertices along a line (same sense), the two senses at a
  vertex, the ends of every line with the translations along its normal's tangent (where the line
  passes from one sense to the other), and opposite translations. A set strictly inside a
  neighbour's set is not maximal, and neither is any vertex's set equal to it across a chain of
  neighbours (union-find). Complete for edge and concave contacts: their feasible regions are closed
  hemispheres or intersections of two, so the region of twists freeing a set S is convex; inside it,
  a path along the arrangement from a vertex with set S to any vertex with a larger set passes two
  neighbours, one with set S and one with a larger set (or the region is an antipodal pair: the
  two senses at a vertex, or opposite translations). Convex contacts (an *or* of two normals) make
  the region a union, possibly disconnected.
  */
  template <class F>
  void for_each_keyed_candidate(F f, bool maximal_only = false)
  {
    m_vertices = 0;
    m_stopped = false;
    m_pass = 0;
    m_passes = (maximal_only && local_test_applies()) ? 2 : 1;
    m_window = 4 * worker_threads();
    m_extra.clear();
    std::vector<Bitset> extra_sets;
    auto collect = [&](const Motion_2<K>& m, const Bitset& b) { m_extra.push_back(m); extra_sets.push_back(b); };
    if(!m_any_crossing) // no two lines cross: a point of every line, both senses
      for(std::size_t k = 0; k < m_constraints.size(); ++k)
        if(m_rep[k] == k) internal::for_each_rotation_about(m_contacts, m_constraints[k].point, collect);
    const std::size_t first_translation = m_extra.size();
    internal::for_each_translation_candidate(m_contacts, collect, [&] {
      m_stopped = m_stopped || std::chrono::steady_clock::now() >= m_deadline || (m_monitor && !m_monitor(0.0));
      return m_stopped;
    });
    if(m_stopped) return;
    auto report_extras = [&](const std::vector<char>* skip) {
      for(std::uint32_t e = 0; e < m_extra.size(); ++e) {
        if(skip && (*skip)[e]) continue;
        Candidate c;
        c.line = e;
        f(static_cast<const Candidate&>(c), extra_sets[e]);
      }
    };
    // the vertices of a line, reported to f in line order whatever thread walked them
    auto report_vertices = [&](const std::vector<char>* skip) {
      std::vector<Line_report> reports(m_window);
      run_lines([&](std::size_t i, Line_scratch& scratch, bool direct) {
        Line_report& out = reports[i % m_window];
        out.clear();
        walk_line(m_line_list[i], scratch, [&](std::size_t k, std::uint64_t key, bool first_line, const internal::Feasibility_state<K>& state) {
          if(!first_line) return; // a vertex is reported from the first of its lines only
          ++out.vertices;
          Candidate c;
          c.line = static_cast<std::uint32_t>(k);
          c.other = static_cast<std::uint32_t>((key >> 1) & 0xffffffffu);
          const char* skipped = skip ? skip->data() + node_of(key) : nullptr;
          for(int s = 0; s < 2; ++s) {
            if(skipped && skipped[s]) continue;
            c.sign = s == 0 ? 1 : -1;
            if(direct) f(static_cast<const Candidate&>(c), s == 0 ? state.ccw() : state.cw());
            else out.add(c, s == 0 ? state.ccw() : state.cw());
          }
        }, [](std::size_t, const internal::Feasibility_state<K>&) {});
      }, [&](std::size_t i) {
        Line_report& in = reports[i % m_window];
        m_vertices += in.vertices;
        for(std::size_t r = 0; r < in.size; ++r) f(static_cast<const Candidate&>(in.candidates[r]), in.sets[r]);
      });
    };
    if(!maximal_only || !local_test_applies()) {
      report_vertices(nullptr);
      if(!m_stopped) report_extras(nullptr);
      return;
    }
    // the translations along the tangent of every line's normal, and opposite translations
    std::map<typename K::Direction_2, std::size_t> translation;
    for(std::size_t e = first_translation; e < m_extra.size(); ++e) translation.emplace(typename K::Direction_2(m_extra[e].direction), e);
    // per line (by rank): the translations along +- its normal's tangent, found here as the
    // threads must not evaluate the kernel's (lazy) objects
    std::vector<std::array<std::size_t, 2>> tangent_translation(m_lines);
    for(std::size_t r = 0; r < m_lines; ++r) {
      const auto& n = m_constraints[m_line_list[r]].normal;
      for(int s : {0, 1}) {
        const int t = s == 0 ? 1 : -1;
        tangent_translation[r][s] = translation.find(typename K::Direction_2(typename K::Vector_2(-t * n.y(), t * n.x())))->second;
      }
    }
    const std::size_t threads = worker_threads();
    std::vector<internal::Dominance_closure> closures;
    closures.reserve(threads);
    for(std::size_t w = 0; w < threads; ++w) closures.emplace_back(nodes());
    for(const auto& t : translation) {
      const std::size_t o = translation.find(-t.first)->second;
      closures[0].compare(t.second, extra_sets[t.second], o, extra_sets[o]);
    }
    // neighbours along each line: consecutive vertices compared through the points that changed
    // between them, the two senses at a vertex through the counts of one-sense points; the first
    // vertex's sets kept for the translations at the line's ends
    run_lines([&](std::size_t i, Line_scratch& scratch, bool) {
      internal::Dominance_closure& closure = closures[scratch.worker];
      Bitset* first_set = scratch.first_set;
      std::size_t previous_node = 0, first_node = 0;
      bool on_line = false;
      walk_line(m_line_list[i], scratch, [&](std::size_t, std::uint64_t key, bool, const internal::Feasibility_state<K>& state) {
        const std::size_t v = node_of(key);
        closure.relate(v, v + 1, state.senses_relation());
        if(on_line) {
          for(int s = 0; s < 2; ++s) closure.relate(previous_node + s, v + s, state.change_relation(s));
        } else {
          first_set[0] = state.ccw();
          first_set[1] = state.cw();
          first_node = v;
        }
        previous_node = v;
        on_line = true;
      }, [&](std::size_t line, const internal::Feasibility_state<K>& state) {
        // where the line leaves the plane: its ends, either sense, meet the tangent translations and
        // each other (the other sense comes back from the opposite end); the state is the last vertex's
        const Bitset* last_set[2] = {&state.ccw(), &state.cw()};
        for(const std::size_t e : tangent_translation[m_line_rank[line]]) {
          for(int s = 0; s < 2; ++s) {
            closure.compare(first_node + s, first_set[s], e, extra_sets[e]);
            closure.compare(previous_node + s, *last_set[s], e, extra_sets[e]);
          }
        }
        closure.compare(first_node, first_set[0], previous_node + 1, *last_set[1]);
        closure.compare(first_node + 1, first_set[1], previous_node, *last_set[0]);
      });
    }, [](std::size_t) {});
    if(m_stopped) return;
    for(std::size_t w = 1; w < closures.size(); ++w) closures[0].merge(closures[w]);
    closures.erase(closures.begin() + 1, closures.end());
    ++m_pass;
    const std::vector<char> skipped = closures[0].skipped();
    closures.clear();
    report_vertices(&skipped);
    if(!m_stopped) report_extras(&skipped);
  }

  /// True when, with `maximal_only`, `for_each_keyed_candidate()` reports maximal sets only: no
  /// convex contact (an *or* of two normals), some two normal lines cross, and fewer than 2^15
  /// distinct lines (beyond, the local test is not run: its union-find numbers every pair of lines).
  bool local_test_is_complete() const { return local_test_applies() && !m_convex_contacts; }

  /// Candidate motions examined by the last `for_each_keyed_candidate()` (both senses at every
  /// vertex, and the extra candidates), whether reported or not.
  std::size_t number_of_candidates() const { return 2 * m_vertices + m_extra.size(); }

private:
  typedef internal::Exact_value_t<typename K::FT> ET; // for Epeck: the rationals behind the lazy numbers

  // The local test needs vertices, and numbers a node for each sense of each pair of lines (32 bits)
  bool local_test_applies() const { return m_any_crossing && m_lines < (std::size_t(1) << 15); }

  // Union-find nodes of the local test: the extras, then sense s at the vertex whose two lowest
  // lines have ranks a < b as node extras + 2 (pair number of (a, b)) + s (pairs that are no
  // vertex stay unused).
  std::size_t nodes() const { return m_extra.size() + m_lines * (m_lines - 1); }
  std::size_t node_of(std::uint64_t key) const
  {
    const std::size_t a = m_line_rank[static_cast<std::size_t>(key >> 33)];
    const std::size_t b = m_line_rank[static_cast<std::size_t>((key >> 1) & 0xffffffffu)];
    return m_extra.size() + 2 * (a * m_lines - a * (a + 1) / 2 + (b - a - 1));
  }

  std::size_t worker_threads() const
  {
    if(m_threads == 0 && m_line_list.size() < 128) return 1; // starting threads would cost more than they save
    const std::size_t t = m_threads ? m_threads : static_cast<std::size_t>(std::thread::hardware_concurrency());
    return (std::max)(std::size_t(1), (std::min)(t, m_line_list.size()));
  }

  // What a thread needs to walk a line.
  struct Line_scratch
  {
    Line_scratch(const Normal_line_walk_2& w, std::size_t index)
      : worker(index), sign(w.m_constraints.size(), 0), side(w.m_constraints.size(), 0), group(w.m_constraints.size(), 0),
        lo(w.m_constraints.size()), hi(w.m_constraints.size()), t(w.m_constraints.size()), has_exact(w.m_constraints.size(), 0),
        state(w.m_contacts, w.m_first, true)
    {}
    std::size_t worker;
    std::vector<signed char> sign, side;
    std::vector<std::size_t> group;
    std::vector<double> lo, hi;
    std::vector<ET> t;
    std::vector<char> has_exact;
    std::vector<std::size_t> crossing, unsure, starts;
    internal::Feasibility_state<K> state;
    Bitset first_set[2];
  };

  // The candidates a line reports, kept until the calling thread passes them on in line order.
  struct Line_report
  {
    std::vector<Candidate> candidates;
    std::vector<Bitset> sets;
    std::size_t size = 0, vertices = 0;
    void clear() { size = 0; vertices = 0; }
    void add(const Candidate& c, const Bitset& b)
    {
      if(size == candidates.size()) { candidates.push_back(c); sets.push_back(b); }
      else { candidates[size] = c; sets[size] = b; }
      ++size;
    }
  };

  // Calls work(i, scratch, direct) for the i-th distinct line, i = 0, 1, ..., and done(i) after
  // it, on the calling thread and in order (`internal::run_ordered()`: with more than one
  // thread, work runs on worker threads at most m_window lines ahead of done). Stops before a
  // line at the deadline or when the monitor (called from this thread, before each line) says so.
  template <class Work, class Done>
  void run_lines(Work work, Done done) const
  {
    const std::size_t n = m_line_list.size();
    auto fraction = [&](std::size_t i) {
      return (static_cast<double>(m_pass) + static_cast<double>(i) / static_cast<double>((std::max)(n, std::size_t(1)))) / static_cast<double>(m_passes);
    };
    if(!internal::run_ordered(
         n, worker_threads(), m_window, [&](std::size_t w) { return Line_scratch(*this, w); }, work, done,
         [&](std::size_t i) { return !m_monitor || m_monitor(fraction(i)); },
         [&] { return std::chrono::steady_clock::now() >= m_deadline; }))
      m_stopped = true;
  }

  // Walks line k (a line's first constraint), calling vertex(k, key, first_line, state) at each
  // vertex along it in order (key: the vertex's two lowest lines, line << 33 | other line << 1;
  // first_line: k is the lower; state: the feasible sets there, its changes since the previous
  // vertex recorded) and end_line(k, state) after the last vertex, if any.
  template <class Vertex, class End_line>
  void walk_line(std::size_t k, Line_scratch& x, Vertex vertex, End_line end_line) const
  {
    typedef CGAL::Interval_nt<false> I;
    const std::size_t nc = m_constraints.size();
    auto exact_t = [&](std::size_t j) -> const ET& {
      if(!x.has_exact[j]) { x.t[j] = crossing_parameter(k, j); x.has_exact[j] = 1; }
      return x.t[j];
    };
    x.crossing.clear();
    x.unsure.clear();
    {
      CGAL::Protect_FPU_rounding<true> upward; // Interval_nt<false> needs it
      const I &bx = m_interval[k][0], &by = m_interval[k][1], &dx = m_interval[k][2], &dy = m_interval[k][3];
      for(std::size_t j = 0; j < nc; ++j) {
        x.has_exact[j] = 0;
        if(m_rep[j] == k) { x.sign[j] = 0; x.side[j] = 0; continue; } // the line itself
        const I &px = m_interval[j][0], &py = m_interval[j][1], &nx = m_interval[j][2], &ny = m_interval[j][3];
        const I den = dx * ny - dy * nx; // cross(d, n_j)
        if(!(den.inf() > 0 || den.sup() < 0)) { x.unsure.push_back(j); continue; }
        // the line of j crosses at base.point + t d; the orientation of base.point + s d with
        // respect to line j is sign(cross(n_j, base.point - p_j) + s cross(n_j, d)): it is 0 at
        // s = t, and has the sign of cross(n_j, d) = -den beyond it
        const I tj = ((px - bx) * ny - (py - by) * nx) / den;
        if(!(std::isfinite(tj.inf()) && std::isfinite(tj.sup()))) { x.unsure.push_back(j); continue; } // overflow
        x.lo[j] = tj.inf();
        x.hi[j] = tj.sup();
        x.side[j] = den.inf() > 0 ? -1 : 1;
        x.crossing.push_back(j);
      }
    }
    for(std::size_t j : x.unsure) { // decided exactly: the sign of the denominator, the parameter
      const ET den = m_exact[k][2] * m_exact[j][3] - m_exact[k][3] * m_exact[j][2];
      const CGAL::Sign ds = CGAL::sign(den);
      if(ds == CGAL::ZERO) { // parallel: a constant sign along the line, orientation(p_j, p_j + n_j, p_k)
        const auto &b = m_exact[k], &c = m_exact[j];
        x.sign[j] = static_cast<signed char>(CGAL::sign(c[2] * (b[1] - c[1]) - c[3] * (b[0] - c[0])));
        x.side[j] = 0;
        continue;
      }
      const std::pair<double, double> iv = CGAL::to_interval(exact_t(j));
      x.lo[j] = iv.first;
      x.hi[j] = iv.second;
      x.side[j] = static_cast<signed char>(-static_cast<int>(ds));
      x.crossing.push_back(j);
    }
    if(x.crossing.empty()) return;
    // sorted by lower ends; a run whose intervals overlap (one chain) is sorted exactly, and an
    // interval that starts beyond every earlier upper end lies beyond all of them
    std::vector<std::size_t>& crossing = x.crossing;
    std::sort(crossing.begin(), crossing.end(), [&](std::size_t a, std::size_t b) { return x.lo[a] < x.lo[b]; });
    x.starts.clear();
    for(std::size_t i = 0; i < crossing.size();) {
      std::size_t end = i + 1;
      double reach = x.hi[crossing[i]];
      while(end < crossing.size() && x.lo[crossing[end]] <= reach) reach = (std::max)(reach, x.hi[crossing[end++]]);
      if(end - i > 1) {
        for(std::size_t q = i; q < end; ++q) exact_t(crossing[q]);
        std::sort(crossing.begin() + i, crossing.begin() + end, [&](std::size_t a, std::size_t b) { return x.t[a] < x.t[b]; });
        for(std::size_t q = i; q < end; ++q)
          if(q == i || x.t[crossing[q - 1]] < x.t[crossing[q]]) x.starts.push_back(q);
      } else {
        x.starts.push_back(i);
      }
      i = end;
    }
    const std::vector<std::size_t>& starts = x.starts;
    x.starts.push_back(crossing.size());
    for(std::size_t g = 0; g + 1 < starts.size(); ++g)
      for(std::size_t i = starts[g]; i < starts[g + 1]; ++i) x.group[crossing[i]] = g;
    // signs at the first vertex: before their crossing, constraints have the opposite sign
    for(std::size_t j : crossing) x.sign[j] = x.group[j] == 0 ? 0 : static_cast<signed char>(-x.side[j]);
    x.state.begin_step();
    for(std::size_t i = 0; i < m_contacts.size(); ++i) x.state.update(i, x.sign);
    for(std::size_t g = 0; g + 1 < starts.size(); ++g) {
      if(g > 0) {
        x.state.begin_step();
        for(std::size_t i = starts[g - 1]; i < starts[g]; ++i) x.sign[crossing[i]] = x.side[crossing[i]];
        for(std::size_t i = starts[g]; i < starts[g + 1]; ++i) x.sign[crossing[i]] = 0;
        for(std::size_t i = starts[g - 1]; i < starts[g + 1]; ++i) x.state.update(m_constraints[crossing[i]].contact, x.sign);
      }
      // the vertex's key: its two lowest lines (k may be one), each a line's first constraint
      std::size_t low = k, second = nc;
      for(std::size_t i = starts[g]; i < starts[g + 1]; ++i) {
        const std::size_t r = m_rep[crossing[i]];
        if(r < low) { second = low; low = r; }
        else if(r != low && r < second) second = r;
      }
      vertex(k, (std::uint64_t(low) << 33) | (std::uint64_t(second) << 1), low == k, static_cast<const internal::Feasibility_state<K>&>(x.state));
    }
    end_line(k, static_cast<const internal::Feasibility_state<K>&>(x.state));
  }

  // The parameter t of the crossing of line j with line k, at point_k + t normal_k, exactly.
  ET crossing_parameter(std::size_t k, std::size_t j) const
  {
    const auto &b = m_exact[k], &x = m_exact[j];
    return ((x[0] - b[0]) * x[3] - (x[1] - b[1]) * x[2]) / (b[2] * x[3] - b[3] * x[2]);
  }

  const std::vector<Contact_point_2<K>>& m_contacts;
  std::vector<Normal_constraint_2<K>> m_constraints;
  std::vector<std::size_t> m_first;
  std::vector<std::size_t> m_rep;
  std::size_t m_lines = 0, m_vertices = 0;
  bool m_any_crossing = false, m_convex_contacts = false;
  std::vector<std::size_t> m_line_rank; // of every line's first constraint: 0, 1, ... in order
  std::vector<std::size_t> m_line_list; // every line's first constraint, in order
  std::vector<typename K::Line_2> m_line_object; // every line, by rank, for the motions
  std::vector<char> m_moderate;                  // by rank: the line's coordinates are below 1e50
  std::vector<std::array<ET, 4>> m_exact;                   // exact p.x, p.y, n.x, n.y of every constraint
  std::vector<std::array<CGAL::Interval_nt<false>, 4>> m_interval; // their enclosures
  std::vector<Motion_2<K>> m_extra;                         // the extra candidates of the last walk
  std::chrono::steady_clock::time_point m_deadline = (std::chrono::steady_clock::time_point::max)();
  std::function<bool(double)> m_monitor;
  mutable bool m_stopped = false;
  std::size_t m_pass = 0, m_passes = 1; // of the last walk, for the monitor's fraction
  std::size_t m_threads = 0, m_window = 4;  // threads (0: the hardware's), lines walked ahead of the report
};

} // namespace Separation_lower_bound_2
} // namespace CGAL

#endif // CGAL_SEPARATION_LOWER_BOUND_2_NORMAL_LINE_WALK_2_H
