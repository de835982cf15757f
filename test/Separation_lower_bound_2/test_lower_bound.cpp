// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of the graphical lower bound: the arrangement walk against the paper's pairwise
// enumeration, the set-cover engine against exhaustive search, certificates, and the values
// that theory fixes (Theorem 3, convex polygons, a single contact edge).

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Separation_lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/IO/lower_bound_io.h>
#include <CGAL/Separation_lower_bound_2/lower_bound_2.h>
#include <CGAL/Separation_lower_bound_2/internal/Filtered_feasibility.h>

#include <catch2/catch.hpp>

#include "../support/lower_bound_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef K::FT FT;
typedef K::Point_2 Point;
namespace SLB = CGAL::Separation_lower_bound_2;
namespace SC = SLB::Set_cover;
typedef SLB::Interlocked_pair_2<K> Pair;

namespace {

using namespace divsep_test;

// The maximal families by the arrangement walk, the line-by-line walk and the pairwise
// enumeration must agree.
void check_walk_against_pairwise(const Pair& pair, SLB::Vertex_model model, std::size_t k)
{
  const auto contacts = SLB::sample_contact_points(pair, k, model);
  SLB::Normal_line_arrangement_2<K> arr(contacts);
  const auto walk = SLB::maximal_family<K>(contacts.size(), [&](auto f) { arr.for_each_candidate(f); });
  const auto pairwise = SLB::maximal_family<K>(contacts.size(), [&](auto f) { SLB::for_each_pairwise_candidate(contacts, f); });
  CHECK(as_id_sets(walk.sets) == as_id_sets(pairwise.sets));
  SLB::Normal_line_walk_2<K> lines(contacts);
  const auto by_lines = SLB::maximal_family<K>(contacts.size(), [&](auto f) { lines.for_each_candidate(f); });
  CHECK(as_id_sets(by_lines.sets) == as_id_sets(walk.sets));
  CHECK(lines.number_of_vertices() == arr.number_of_vertices());
  CHECK(lines.number_of_lines() == arr.number_of_lines());
  CHECK(by_lines.candidates == walk.candidates);
  for(std::size_t i = 0; i < by_lines.sets.size(); ++i)
    for(std::size_t c = 0; c < contacts.size(); ++c)
      REQUIRE(by_lines.sets[i][c] == SLB::is_feasible(contacts[c], by_lines.motions[i]));
  // the keyed candidates (motions constructed for the maximal sets only, as compute_lower_bound_2 does)
  typedef SLB::Normal_line_walk_2<K>::Candidate Candidate;
  const auto keyed = SLB::maximal_family_of<K, Candidate>(
    contacts.size(), [&](auto f) { lines.for_each_keyed_candidate(f); }, [&](const Candidate& c) { return lines.motion(c); });
  CHECK(as_id_sets(keyed.sets) == as_id_sets(walk.sets));
  CHECK(keyed.candidates == by_lines.candidates);
  CHECK(keyed.distinct == by_lines.distinct);
  for(std::size_t i = 0; i < keyed.sets.size(); ++i)
    for(std::size_t c = 0; c < contacts.size(); ++c) REQUIRE(keyed.sets[i][c] == SLB::is_feasible(contacts[c], keyed.motions[i]));
  // the local dominance test (neighbours on the sphere of twists, union-find over equal sets) drops
  // only non-maximal sets and, when it says it is complete (no convex contact), all of them: then no
  // dominance filter runs at all
  const auto local = SLB::maximal_family_of<K, Candidate>(
    contacts.size(), [&](auto f) { lines.for_each_keyed_candidate(f, true); }, [&](const Candidate& c) { return lines.motion(c); },
    lines.local_test_is_complete());
  CHECK(as_id_sets(local.sets) == as_id_sets(walk.sets));
  CHECK(lines.number_of_candidates() == by_lines.candidates);
  CHECK(lines.number_of_vertices() == arr.number_of_vertices());
  bool has_convex = false;
  for(const auto& c : contacts) has_convex = has_convex || c.kind == SLB::Contact_kind::convex;
  CHECK(lines.local_test_is_complete() == (!has_convex && arr.number_of_vertices() > 0));
  if(lines.local_test_is_complete()) CHECK(local.candidates == local.sets.size()); // one candidate per maximal set
  for(std::size_t i = 0; i < local.sets.size(); ++i)
    for(std::size_t c = 0; c < contacts.size(); ++c) REQUIRE(local.sets[i][c] == SLB::is_feasible(contacts[c], local.motions[i]));
  // on threads: the same candidates, in the same order, with the same sets
  for(bool maximal_only : {false, true}) {
    std::vector<std::tuple<std::uint32_t, std::uint32_t, int, SLB::Bitset>> sequence[2];
    for(int run = 0; run < 2; ++run) {
      lines.set_threads(run == 0 ? 1 : 3);
      lines.for_each_keyed_candidate([&](const Candidate& c, const SLB::Bitset& b) { sequence[run].emplace_back(c.line, c.other, c.sign, b); }, maximal_only);
      CHECK(!lines.stopped());
    }
    CHECK(sequence[0] == sequence[1]);
    CHECK(!sequence[0].empty());
  }
  lines.set_threads(0);
  // the translations by the angular sweep: the same motions in the same order, each set equal to
  // the one evaluated from scratch with the reference predicate
  std::vector<std::pair<SLB::Motion_2<K>, SLB::Bitset>> swept, scratch;
  SLB::internal::for_each_translation_candidate(contacts, [&](const SLB::Motion_2<K>& m, const SLB::Bitset& b) { swept.emplace_back(m, b); });
  SLB::internal::for_each_translation_candidate_from_scratch(contacts, [&](const SLB::Motion_2<K>& m, const SLB::Bitset& b) { scratch.emplace_back(m, b); });
  REQUIRE(swept.size() == scratch.size());
  CHECK(swept.size() >= 2);
  for(std::size_t i = 0; i < swept.size(); ++i) {
    REQUIRE(!swept[i].first.is_rotation());
    CHECK(swept[i].first.direction == scratch[i].first.direction);
    CHECK(swept[i].second == scratch[i].second);
  }
  // every set is exactly the feasible set of its motion
  for(std::size_t i = 0; i < walk.sets.size(); ++i)
    for(std::size_t c = 0; c < contacts.size(); ++c) REQUIRE(walk.sets[i][c] == SLB::is_feasible(contacts[c], walk.motions[i]));
}

SLB::Lower_bound_2<K> lower_bound(const Pair& p, SLB::Vertex_model model = SLB::Vertex_model::strong, std::size_t k = 3)
{
  SLB::Lower_bound_options o;
  o.vertex_model = model;
  o.points_per_edge = k;
  return checked_lower_bound(p, o);
}

// Minimum cover by exhaustive search over subsets (small families only).
std::size_t exhaustive_minimum(std::size_t n, const std::vector<SLB::Bitset>& sets)
{
  std::size_t best = sets.size() + 1;
  for(std::size_t mask = 1; mask < (std::size_t(1) << sets.size()); ++mask) {
    SLB::Bitset u(n);
    std::size_t count = 0;
    for(std::size_t i = 0; i < sets.size(); ++i)
      if(mask >> i & 1) { u |= sets[i]; ++count; }
    if(u.count() == n) best = (std::min)(best, count);
  }
  return best;
}

// m sets of k elements drawn uniformly from {0, ..., n-1} (repeats allowed), then element i
// added to set i % m so that the family covers everything
std::vector<SLB::Bitset> random_family(std::mt19937& rng, std::size_t n, std::size_t m, std::size_t k)
{
  std::uniform_int_distribution<std::size_t> element(0, n - 1);
  std::vector<SLB::Bitset> sets(m, SLB::Bitset(n));
  for(auto& s : sets)
    for(std::size_t j = 0; j < k; ++j) s[element(rng)] = true;
  for(std::size_t i = 0; i < n; ++i) sets[i % m][i] = true;
  return sets;
}

// m sets, each element in each set with probability p, then element i added to set i % m so
// that the family covers everything
std::vector<SLB::Bitset> bernoulli_family(std::mt19937& rng, std::size_t n, std::size_t m, double p)
{
  std::bernoulli_distribution in(p);
  std::vector<SLB::Bitset> sets(m, SLB::Bitset(n));
  for(auto& s : sets)
    for(std::size_t i = 0; i < n; ++i) s[i] = in(rng);
  for(std::size_t i = 0; i < n; ++i) sets[i % m][i] = true;
  return sets;
}

} // namespace

// ---------------------------------------------------------------------------------------------
TEST_CASE("arrangement walk = pairwise enumeration on the bundled shapes", "[lower-bound][cross-check]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    for(auto model : {SLB::Vertex_model::strong, SLB::Vertex_model::paper}) check_walk_against_pairwise(p, model, 3);
  }
  const Pair cavity = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/cavity.wkt");
  check_walk_against_pairwise(cavity, SLB::Vertex_model::strong, 5);
}

TEST_CASE("arrangement walk = pairwise enumeration on 150 seeded random polygons", "[lower-bound][cross-check]")
{
  std::mt19937 rng(20261214);
  int tested = 0;
  for(int i = 0; i < 150; ++i) {
    const std::string wkt = (i % 3 == 2) ? random_histogram(rng, 2 + i % 4) : random_star(rng, 4 + i % 6);
    INFO(wkt);
    const std::optional<Pair> p = random_pair<K>(wkt);
    if(!p) continue; // rounding made the star polygon degenerate: skip it
    check_walk_against_pairwise(*p, i % 2 ? SLB::Vertex_model::paper : SLB::Vertex_model::strong, 3);
    ++tested;
  }
  CHECK(tested >= 120);
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("Theorem 3: leaves with N notches need at least N pieces; the four-notch shape 4", "[lower-bound][theory]")
{
  for(int n = 3; n <= 8; ++n) {
    INFO("leaves " << n);
    const Pair p(SLB::generate_leaves_2<K>(n));
    const auto r = lower_bound(p);
    CHECK(r.lower_bound >= static_cast<std::size_t>(n));
    CHECK(r.cover.optimal);
  }
  const Pair four = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/four_notch.wkt");
  CHECK(lower_bound(four).lower_bound >= 4);
  CHECK(lower_bound(four, SLB::Vertex_model::paper).lower_bound >= 4);
}

TEST_CASE("convex atomic parts in ice: 2 pieces with the strong model, 1 with the paper model", "[lower-bound][theory]")
{
  // Strong model: no single motion frees every sample. The split vertex points carry both edge
  // normals, and the normals of a closed convex polygon positively span the plane (no
  // translation); about any centre c, the two points of a vertex v need cross(v - c, n1) and
  // cross(v - c, n2) of one sign, which fails at some vertex. Two opposite translations free
  // every point (n.d >= 0 or n.(-d) >= 0), so the minimum cover is 2.
  // Paper model, K = 3: all three polygons are cyclic, so the normals through the edge midpoints
  // are the perpendicular bisectors and meet at the circumcentre c; a rotation about c keeps the
  // midpoints on their lines and moves each vertex perpendicularly to v - c, which one of its two
  // edges allows (the "or" of a convex vertex): one piece suffices for that relaxation.
  const std::vector<std::string> convex = {
    "POLYGON((0 0, 4 0, 1 3))",
    "POLYGON((0 0, 1 0, 1 1, 0 1))",
    // a 12-gon with rational vertices on the unit circle: (+-1,0), (0,+-1), (+-3/5,+-4/5), (+-4/5,+-3/5)
    "POLYGON((1 0, 0.8 0.6, 0.6 0.8, 0 1, -0.6 0.8, -0.8 0.6, -1 0, -0.8 -0.6, -0.6 -0.8, 0 -1, 0.6 -0.8, 0.8 -0.6))"};
  for(const std::string& wkt : convex) {
    INFO(wkt);
    const Pair p = SLB::read_interlocked_pair_wkt<K>(wkt);
    const auto strong = lower_bound(p, SLB::Vertex_model::strong);
    CHECK(strong.lower_bound == 2);
    CHECK(strong.cover.optimal);
    const auto paper = lower_bound(p, SLB::Vertex_model::paper);
    CHECK(paper.lower_bound == 1);
    REQUIRE(paper.cover.cover.size() == 1);
    CHECK(paper.maximal_motions[paper.cover.cover[0]].is_rotation());
  }
}

TEST_CASE("degenerate: all normals parallel (B along one edge only) gives 1", "[lower-bound][degenerate]")
{
  // B is a slab under A touching only A's bottom edge: every normal line is vertical, the
  // arrangement has no vertex, and translating down frees everything.
  const Pair p = SLB::read_interlocked_pair_wkt<K>("MULTIPOLYGON(((0 0,4 0,4 2,0 2,0 0)),((-1 -3,5 -3,5 0,-1 0,-1 -3)))");
  const auto contacts = SLB::sample_contact_points(p, 3, SLB::Vertex_model::strong);
  SLB::Normal_line_arrangement_2<K> arr(contacts);
  CHECK(arr.number_of_vertices() == 0);
  CHECK(arr.number_of_lines() == 3);
  const auto r = lower_bound(p);
  CHECK(r.lower_bound == 1);
  check_walk_against_pairwise(p, SLB::Vertex_model::strong, 5);
}

TEST_CASE("degenerate: rectilinear shapes, collinear vertices, concurrent lines", "[lower-bound][degenerate]")
{
  // a comb: many concurrent and parallel normals, collinear vertices along the base
  const Pair comb = SLB::read_interlocked_pair_wkt<K>(
    "POLYGON((0 0, 2 0, 4 0, 7 0, 7 3, 6 3, 6 1, 5 1, 5 3, 4 3, 4 1, 3 1, 3 3, 2 3, 2 1, 1 1, 1 3, 0 3))");
  for(auto model : {SLB::Vertex_model::strong, SLB::Vertex_model::paper}) check_walk_against_pairwise(comb, model, 3);
  CHECK(lower_bound(comb).lower_bound >= 2);
  // the same shape with every coordinate scaled by 1e12, by 1e-12 and by 1e160 (products overflow
  // doubles: the line walk's interval filter must hand those crossings to the exact path) and
  // translated by 1e9: same bound, same family size
  const auto base = lower_bound(comb);
  for(const char* scale : {"1e12", "1e-12", "1e160"}) {
    std::ostringstream wkt;
    const FT s = SLB::parse_exact_number<FT>(scale);
    CGAL::Polygon_2<K> scaled;
    for(const Point& v : comb.atomic().vertices())
      scaled.push_back(Point(v.x() * s + SLB::parse_exact_number<FT>("1e9"), v.y() * s - SLB::parse_exact_number<FT>("1e9")));
    const auto r = lower_bound(Pair(scaled));
    CHECK(r.lower_bound == base.lower_bound);
    CHECK(r.maximal_sets.size() == base.maximal_sets.size());
    CHECK(r.arrangement_vertices == base.arrangement_vertices);
  }
}

TEST_CASE("the paper model never gives more than the strong model", "[lower-bound]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "four_notch", "mammoth"}) {
    INFO(name);
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    CHECK(lower_bound(p, SLB::Vertex_model::paper).lower_bound <= lower_bound(p).lower_bound);
    // more sample points can only add constraints
    CHECK(lower_bound(p, SLB::Vertex_model::strong, 5).lower_bound >= lower_bound(p).lower_bound);
  }
}

// ---------------------------------------------------------------------------------------------
TEST_CASE("set cover: the exact solver matches exhaustive search; bounds are valid", "[set-cover]")
{
  std::mt19937 rng(7);
  for(int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 3 + trial % 10, m = 3 + trial % 11;
    const std::vector<SLB::Bitset> sets = bernoulli_family(rng, n, m, 0.15 + 0.05 * (trial % 5));
    const std::size_t opt = exhaustive_minimum(n, sets);
    INFO("trial " << trial);
    for(auto solver : {SC::Solver::exact, SC::Solver::lp, SC::Solver::greedy}) {
      SC::Options o;
      o.solver = solver;
      const SC::Result r = SC::solve(n, sets, o);
      CHECK(SC::is_cover(n, sets, r.cover));
      CHECK(r.lower_bound <= opt);
      CHECK(r.cover.size() >= opt);
      CHECK(r.greedy_over_H <= opt);
      CHECK(r.independent.size() <= opt);
      CHECK(SC::are_independent(sets, r.independent));
      if(solver == SC::Solver::exact) {
        CHECK(r.optimal);
        CHECK(r.cover.size() == opt);
      }
      if(r.has_lp) {
        CHECK(SC::is_dual_feasible(sets, r.dual));
        CHECK(r.lp_bound <= opt);
      }
    }
    { // no quick search: the levels without a dual settle every instance, the LP never needed
      SC::Options o;
      o.quick_search_seconds = 0;
      o.level_search_seconds = 60;
      const SC::Result r = SC::solve(n, sets, o);
      CHECK(r.optimal);
      CHECK(r.cover.size() == opt);
      CHECK(SC::is_cover(n, sets, r.cover));
      CHECK_FALSE(r.has_lp);
      CHECK(r.search_bound <= opt);
    }
    if(SC::has_lp_solver()) { // no quick search, no levels without a dual: the LP first, then the search bounded by its dual
      SC::Options o;
      o.quick_search_seconds = 0;
      o.level_search_seconds = 0;
      const SC::Result r = SC::solve(n, sets, o);
      CHECK(r.optimal);
      CHECK(r.cover.size() == opt);
      CHECK(SC::is_cover(n, sets, r.cover));
      if(r.has_lp) CHECK(SC::is_dual_feasible(sets, r.dual));
    }
  }
}

TEST_CASE("set cover: LPs at nodes deeper than one set, with duals reused from other nodes", "[set-cover]")
{
  // A dual reused from a node whose excluded sets differ (a cousin's) may be infeasible where it
  // is tried: then it must not count. Random instances (20 to 40 elements, seeded) searched level
  // by level with LPs at the nodes with up to 6 sets chosen, against the search without any
  // dual; both levels and answers must agree (without the feasibility check of a reused dual,
  // seed 1 gives a wrong level here: trial 39, level 7).
  if(!SC::has_lp_solver()) return;
  for(unsigned seed : {1u, 3u}) {
    std::mt19937 rng(seed);
    std::size_t infeasible = 0, node_lps = 0;
    for(int trial = 0; trial < 100; ++trial) {
      const std::size_t n = (seed == 1 ? 20 + trial % 21 : 15 + trial % 16), m = n + n / 2 + trial % 7;
      const std::vector<SLB::Bitset> sets = random_family(rng, n, m, 3 + trial % 4);
      SC::internal::Integer_dual dual;
      REQUIRE(SC::internal::certified_lp_dual(n, sets, dual));
      const std::vector<std::size_t> greedy = SC::greedy_cover(n, sets);
      SC::internal::Branch_and_bound reference(n, sets, greedy, 0, 60); // no dual, no LP
      REQUIRE(reference.run());
      const std::size_t opt = reference.best().size();
      SC::internal::Branch_and_bound bnb(n, sets, greedy, 0, 60, &dual);
      bnb.set_node_lp_depth(seed == 1 ? 6 : 4);
      for(std::size_t t = 0; t <= opt; ++t) {
        INFO("seed " << seed << ", trial " << trial << ", optimum " << opt << ", level " << t);
        bnb.restart(0, 60, &dual);
        REQUIRE(bnb.run(t));
        CHECK(SC::is_cover(n, sets, bnb.best()));
        CHECK((bnb.best().size() <= t) == (t >= opt || greedy.size() <= t));
      }
      infeasible += bnb.node_duals_infeasible();
      node_lps += bnb.node_lps();
    }
    CHECK(node_lps > 0);
    CHECK(infeasible > 0); // the check above had something to reject
  }
}

TEST_CASE("set cover: the search by levels proves each level it finishes", "[set-cover]")
{
  // sparse random instances, whose LP bound is often more than one below the optimum
  std::mt19937 rng(5);
  std::size_t fixed = 0; // sets excluded by reduced-cost fixing, over every search with the dual
  std::size_t node_lps = 0, tried = 0; // LPs solved at nodes, and their duals tried at other nodes
  for(int trial = 0; trial < 120; ++trial) {
    const std::size_t n = 10 + trial % 9, m = 12 + trial % 7;
    const std::vector<SLB::Bitset> sets = random_family(rng, n, m, 3 + trial % 2);
    const std::size_t opt = exhaustive_minimum(n, sets);
    INFO("trial " << trial << ", optimum " << opt);
    SC::internal::Integer_dual dual;
#ifdef CGAL_USE_GLPK
    REQUIRE(SC::internal::certified_lp_dual(n, sets, dual));
#endif
    // level t, from the greedy cover, with and without the dual: finds a cover of at most t sets
    // exactly when t >= the optimum, and finishes either way; one search restarted level after
    // level, as in solve() (the sets a level's nodes excluded are usable again in the next)
    const std::vector<std::size_t> greedy = SC::greedy_cover(n, sets);
    // (with the dual also with LPs at the nodes: 1, or 1 to 3 sets chosen, where a node's reused
    // dual may come from a node whose excluded sets differ, checked before it counts)
    const SC::internal::Integer_dual* duals[] = {nullptr, &dual, &dual, &dual};
    const std::size_t lp_depths[] = {0, 0, 1, 3};
    for(int v = 0; v < 4; ++v) {
      const SC::internal::Integer_dual* d = duals[v];
      if(d && d->empty()) continue;
      SC::internal::Branch_and_bound bnb(n, sets, greedy, 0, 60, d);
      bnb.set_node_lp_depth(lp_depths[v]);
      for(std::size_t t = 0; t <= opt + 1; ++t) {
        INFO("level " << t << (d ? ", with the dual" : "") << ", LPs at nodes with 1 to " << lp_depths[v] << " sets");
        bnb.restart(0, 60, d);
        REQUIRE(bnb.run(t));
        CHECK(SC::is_cover(n, sets, bnb.best()));
        CHECK((bnb.best().size() <= t) == (t >= opt || greedy.size() <= t));
        if(t < opt) CHECK(bnb.best().size() == greedy.size()); // covers of more than t sets are not searched
      }
      if(d) fixed += bnb.fixed();
      else CHECK(bnb.fixed() == 0); // no fixing without a dual
      if(lp_depths[v] == 0) CHECK(bnb.node_lps() == 0);
      node_lps += bnb.node_lps();
      tried += bnb.node_duals_tried();
    }
    // solve() without the quick search and without the levels without a dual: the LP, then the levels
    SC::Options o;
    o.quick_search_seconds = 0;
    o.level_search_seconds = 0;
    const SC::Result r = SC::solve(n, sets, o);
    CHECK(r.optimal);
    CHECK(r.cover.size() == opt);
    CHECK(r.search_bound <= opt);
    if(r.search_bound > 0) CHECK(r.search_bound > r.lp_bound);
  }
  if(SC::has_lp_solver()) {
    CHECK(fixed > 0); // the levels above went through reduced-cost fixing
    CHECK(node_lps > 0); // and through LPs at nodes, whose duals other nodes tried (kept when
    CHECK(tried > 0);    // still feasible there and as good: the 256-edge benchmark, not here)
  }
  // An integrality gap of q - 2: the nonzero vectors u of GF(2)^q, the sets {u : u.v = 1}, one
  // per nonzero v. Each set holds 2^(q-1) of the 2^q - 1 elements, so the LP bound is
  // ceil((2^q - 1) / 2^(q-1)) = 2; sets of v_1..v_k cover everything iff only u = 0 is orthogonal
  // to every v_i, i.e. the v_i span GF(2)^q: the optimum is q (checked exhaustively for q = 4).
  for(std::size_t q = 4; q <= 5; ++q) {
    INFO("GF(2)^" << q);
    const std::size_t n = (std::size_t(1) << q) - 1;
    std::vector<SLB::Bitset> sets(n, SLB::Bitset(n));
    for(std::size_t v = 1; v <= n; ++v)
      for(std::size_t u = 1; u <= n; ++u) sets[v - 1][u - 1] = __builtin_popcountll(u & v) % 2 == 1;
    if(q == 4) REQUIRE(exhaustive_minimum(n, sets) == q);
    SC::Options o;
    o.quick_search_seconds = 0;
    o.level_search_seconds = 0; // the LP, then the levels
    const SC::Result r = SC::solve(n, sets, o);
    CHECK(r.optimal);
    CHECK(r.cover.size() == q);
    if(SC::has_lp_solver()) {
      CHECK(r.lp_bound == 2);
      CHECK(r.search_bound == q - 1); // levels 2 .. q - 2 finished without a cover; the last found one of q
    }
    o.level_search_seconds = 60; // the levels without a dual, no LP
    const SC::Result w = SC::solve(n, sets, o);
    CHECK(w.optimal);
    CHECK(w.cover.size() == q);
    CHECK_FALSE(w.has_lp);
    CHECK(w.search_bound >= q - 1); // the levels below q - 1 (or q, from a greedy cover of q + 1) finished without a cover
    CHECK(w.search_bound <= q);
    // the levels one by one: none below q finds a cover
    const std::vector<std::size_t> greedy = SC::greedy_cover(n, sets);
    for(std::size_t t = 1; t < q; ++t) {
      SC::internal::Branch_and_bound bnb(n, sets, greedy, 0, 60);
      CHECK(bnb.run(t));
      CHECK(bnb.best().size() > t);
    }
  }
}

TEST_CASE("set cover: the LP by row generation has the value of the LP over every set", "[set-cover][lp]")
{
  if(!SC::has_lp_solver()) return;
  std::mt19937 rng(5);
  for(int trial = 0; trial < 12; ++trial) {
    const std::size_t n = 20 + 10 * (trial % 4), m = 150 + 100 * (trial % 3);
    std::uniform_int_distribution<std::size_t> element(0, n - 1), size(2, 9);
    std::vector<SLB::Bitset> sets(m, SLB::Bitset(n));
    for(auto& s : sets)
      for(std::size_t j = size(rng); j > 0; --j) s[element(rng)] = true;
    for(std::size_t i = 0; i < n; ++i) sets[i % m][i] = true;
    INFO("trial " << trial);
#ifdef CGAL_USE_GLPK
    std::vector<std::size_t> all(m);
    std::iota(all.begin(), all.end(), std::size_t(0));
    std::vector<double> y;
    REQUIRE(SC::internal::packing_lp(n, sets, all, y));
    double full = 0;
    for(double v : y) full += v;
    SC::internal::Integer_dual d;
    REQUIRE(SC::internal::certified_lp_dual(n, sets, d));
    const auto exact = d.exact();
    CHECK(SC::is_dual_feasible(sets, exact));
    const double generated = CGAL::to_double(std::accumulate(exact.begin(), exact.end(), CGAL::Exact_rational(0)));
    CHECK(generated <= full + 1e-9);
    CHECK(generated >= full * (1 - 1e-9) - 1e-9);
    // the dual bound of a subset is the weight on it, rounded up
    SLB::Bitset half(n);
    for(std::size_t i = 0; i < n; i += 2) half[i] = true;
    CGAL::Exact_rational w(0);
    for(std::size_t i = 0; i < n; i += 2) w += exact[i];
    CHECK(d.bound(half) == SC::ceil_of(w));
    // a deadline already passed: one round, still exactly feasible
    SC::internal::Integer_dual early;
    REQUIRE(SC::internal::certified_lp_dual(n, sets, early, std::chrono::steady_clock::now()));
    CHECK(SC::is_dual_feasible(sets, early.exact()));
#endif
  }
}

TEST_CASE("set cover: lazy greedy, byte-table sums, repaired duals, the LP-first path", "[set-cover]")
{
  std::mt19937 rng(13);
  for(int trial = 0; trial < 60; ++trial) {
    const std::size_t n = 1 + trial * 7 % 150, m = 5 + trial * 13 % 200;
    std::bernoulli_distribution in(0.02 + 0.01 * (trial % 30));
    std::vector<SLB::Bitset> sets(m, SLB::Bitset(n));
    for(auto& s : sets)
      for(std::size_t i = 0; i < n; ++i) s[i] = in(rng);
    for(std::size_t i = 0; i < n; ++i) sets[i % m][i] = true;
    INFO("trial " << trial);
    // the plain greedy: the first set of largest gain, every round
    std::vector<std::size_t> plain;
    SLB::Bitset uncovered(n);
    uncovered.set();
    while(uncovered.any()) {
      std::size_t best = 0, gain = 0;
      for(std::size_t i = 0; i < m; ++i)
        if((sets[i] & uncovered).count() > gain) { gain = (sets[i] & uncovered).count(); best = i; }
      plain.push_back(best);
      uncovered -= sets[best];
    }
    CHECK(SC::greedy_cover(n, sets) == plain);
    // sums over a set by bytes = by bits (integers: exactly; doubles: to rounding)
    std::vector<std::int64_t> wi(n);
    std::vector<double> wd(n);
    std::uniform_int_distribution<std::int64_t> weight(0, std::int64_t(1) << 40);
    for(std::size_t i = 0; i < n; ++i) { wi[i] = weight(rng); wd[i] = std::ldexp(static_cast<double>(wi[i]), -40); }
    const SC::internal::Byte_weights<std::int64_t> by_bytes(wi);
    const SC::internal::Byte_weights<double> by_bytes_d(wd);
    for(const auto& s : sets) {
      CHECK(by_bytes(s) == SC::internal::weight_on(wi, s));
      CHECK(std::abs(by_bytes_d(s) - SC::internal::weight_on(wd, s)) <= 1e-9 * (1 + SC::internal::weight_on(wd, s)));
    }
    // any y >= 0, repaired element by element, is a feasible dual, at least as good as scaled as a whole
    std::vector<double> load(m);
    double largest = 1, total = 0;
    for(std::size_t s = 0; s < m; ++s) largest = (std::max)(largest, load[s] = SC::internal::weight_on(wd, sets[s]));
    for(double v : wd) total += v;
    const auto repaired = SC::internal::scaled_dual(SC::internal::repaired_dual(wd, sets, load), sets);
    const std::vector<CGAL::Exact_rational> repaired_y = repaired.exact();
    CHECK(SC::is_dual_feasible(sets, repaired_y));
    const double repaired_total = CGAL::to_double(std::accumulate(repaired_y.begin(), repaired_y.end(), CGAL::Exact_rational(0)));
    CHECK(repaired_total >= total / largest * (1 - 1e-6));
    if(n > 40) continue; // random covers that large can take the search long
    // the LP first (as on very large families), then the search: still the optimum
    SC::Options lp_first;
    lp_first.lp_first_memberships = 0;
    const SC::Result a = SC::solve(n, sets, lp_first), b = SC::solve(n, sets);
    CHECK(a.optimal);
    CHECK(a.cover.size() == b.cover.size());
    CHECK(SC::is_cover(n, sets, a.cover));
    if(SC::has_lp_solver()) CHECK(a.has_lp);
    // a search out of time during its set-up proves nothing and keeps the incumbent
    SC::internal::Branch_and_bound late(n, sets, plain, 0, 0.0);
    CHECK_FALSE(late.run());
    CHECK(late.best() == plain);
  }
}

TEST_CASE("set cover: the exact dual check", "[set-cover][certificate]")
{
  typedef CGAL::Exact_rational Q;
  std::vector<SLB::Bitset> sets(2, SLB::Bitset(3));
  sets[0][0] = sets[0][2] = true;
  sets[1][1] = true;
  std::vector<Q> y = {Q(1) / Q(3), Q(1), Q(2) / Q(3)}; // both sums exactly 1
  CHECK(SC::is_dual_feasible(sets, y));
  Q tiny(1);
  for(int i = 0; i < 30; ++i) tiny /= Q(10);
  y[2] += tiny; // 1 + 10^-30
  CHECK_FALSE(SC::is_dual_feasible(sets, y));
  CHECK_FALSE(SC::is_dual_feasible(sets, {Q(-1), Q(0), Q(0)}));
  CHECK_FALSE(SC::is_dual_feasible(sets, {Q(0), Q(0)})); // element 2 has no y
  CHECK_FALSE(SC::is_dual_feasible(sets, {}));
  CHECK(SC::is_dual_feasible({}, {}));
}

TEST_CASE("set cover: the time limit returns a proven bound", "[set-cover]")
{
  // a random instance whose LP bound is below the optimum, so that the search needs many nodes
  std::mt19937 rng(11);
  const std::size_t n = 36, m = 60;
  const std::vector<SLB::Bitset> sets = random_family(rng, n, m, 5);
  SC::Options o;
  o.time_limit_seconds = 60;
  const SC::Result full = SC::solve(n, sets, o);
  REQUIRE(full.optimal);
  o.time_limit_seconds = 0;
  const SC::Result r = SC::solve(n, sets, o);
  CHECK(r.timed_out);
  CHECK_FALSE(r.optimal);
  CHECK(SC::is_cover(n, sets, r.cover));
  CHECK(r.lower_bound <= full.cover.size());
  CHECK(r.lower_bound == (std::max)({r.lp_bound, r.greedy_over_H, r.independent.size()}));
  CHECK(SC::are_independent(sets, r.independent));
  if(r.has_lp) CHECK(SC::is_dual_feasible(sets, r.dual));
}

TEST_CASE("set cover: independent elements stop at their deadline with an independent subset", "[set-cover][limits]")
{
  std::mt19937 rng(5);
  const std::size_t n = 300, m = 9000; // more than the 4096 sets between two looks at the clock
  const std::vector<SLB::Bitset> sets = random_family(rng, n, m, 4);
  const std::vector<std::size_t> all = SC::independent_elements(n, sets);
  REQUIRE(all.size() > 1);
  CHECK(SC::are_independent(sets, all));
  CHECK(SC::independent_elements(n, sets, (std::chrono::steady_clock::time_point::max)()) == all);
  const std::vector<std::size_t> none = SC::independent_elements(n, sets, std::chrono::steady_clock::now());
  CHECK(none.empty()); // stopped while counting
  // a deadline during the choice: whatever was chosen is independent and among the elements
  for(int ms : {1, 2, 5, 20}) {
    const auto part = SC::independent_elements(n, sets, std::chrono::steady_clock::now() + std::chrono::milliseconds(ms));
    CHECK(SC::are_independent(sets, part));
    CHECK(part.size() <= all.size());
  }
}

TEST_CASE("set cover: the greedy cover stops at its deadline with no cover, and solve() then proves nothing", "[set-cover][limits]")
{
  // 5000 singletons: 5000 choices, more than the 4096 between two looks at the clock
  const std::size_t n = 5000;
  std::vector<SLB::Bitset> sets(n, SLB::Bitset(n));
  for(std::size_t i = 0; i < n; ++i) sets[i].set(n - 1 - i);
  bool stopped = false;
  const std::vector<std::size_t> full = SC::greedy_cover(n, sets, (std::chrono::steady_clock::time_point::max)(), &stopped);
  CHECK_FALSE(stopped);
  CHECK(full.size() == n);
  CHECK(SC::is_cover(n, sets, full));
  CHECK(SC::greedy_cover(n, sets, std::chrono::steady_clock::now(), &stopped).empty());
  CHECK(stopped);
  SC::Options o;
  o.time_limit_seconds = 0;
  const SC::Result r = SC::solve(n, sets, o);
  CHECK(r.cover.empty());
  CHECK(r.lower_bound == 0);
  CHECK(r.timed_out);
  CHECK_FALSE(r.optimal);
  o.time_limit_seconds = 60; // and with time, the whole family is the minimum
  const SC::Result q = SC::solve(n, sets, o);
  CHECK(q.optimal);
  CHECK(q.lower_bound == n);
}

TEST_CASE("maximal family: the dominance filter and the motions stop when asked, the family marked incomplete", "[limits]")
{
  // 6000 distinct sets on 6000 contacts (singletons, and the first 1000 pairs {i, i + 1}),
  // more than the 4096 sets between two questions
  const std::size_t n = 6000;
  auto enumerate = [&](auto f) {
    for(std::size_t i = 0; i < n; ++i) {
      SLB::Bitset b(n);
      b.set(i);
      if(i < 1000) b.set(i + 1);
      f(SLB::Motion_2<K>::translation(K::Vector_2(FT(static_cast<int>(i) + 1), FT(1))), b);
    }
  };
  const auto whole = SLB::maximal_family<K>(n, enumerate);
  CHECK(whole.complete);
  const auto asked = SLB::maximal_family<K>(n, enumerate, [] { return false; });
  CHECK(asked.complete);
  CHECK(asked.sets == whole.sets);
  // maximal: the 1000 pairs and the 4999 singletons {1001} ... {5999} ({1000} lies in the last pair)
  CHECK(whole.sets.size() == 5999);
  CHECK(whole.motions.size() == whole.sets.size());
  const auto stopped = SLB::maximal_family<K>(n, enumerate, [] { return true; });
  CHECK_FALSE(stopped.complete);
  CHECK(stopped.sets.empty()); // stopped in the dominance filter
  CHECK(stopped.motions.empty());
  // the enumeration vouching for maximality: the motions are made until the stop
  const auto ids = [](const SLB::Motion_2<K>& m) { return m; };
  const auto maximal = SLB::maximal_family_of<K, SLB::Motion_2<K>>(n, enumerate, ids, true, [] { return true; });
  CHECK_FALSE(maximal.complete);
  CHECK(maximal.sets.size() == 4095);
  CHECK(maximal.motions.size() == maximal.sets.size());
}

TEST_CASE("limits: a stopped candidate phase proves nothing, a stopped check proves what it checked", "[lower-bound][limits]")
{
  const Pair mammoth = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/mammoth.wkt");
  {
    SLB::Lower_bound_options o; // a deadline already past: stopped before the candidates
    o.deadline = std::chrono::steady_clock::now();
    const auto r = SLB::compute_lower_bound_2(mammoth, o);
    CHECK_FALSE(r.complete);
    CHECK(r.stopped_in == "contacts");
    CHECK(r.lower_bound == 0);
    CHECK_THAT(SLB::verify_lower_bound_2(r).problem, Catch::Contains("nothing is proven"));
  }
  {
    SLB::Lower_bound_options o; // the monitor stops the line walk after ten lines
    std::size_t calls = 0;
    double last = -1;
    bool monotone = true;
    o.monitor = [&](const char* phase, double f) {
      if(std::string(phase) != "candidates") return true;
      monotone = monotone && f >= last && f <= 1;
      last = f;
      return ++calls <= 10;
    };
    const auto r = SLB::compute_lower_bound_2(mammoth, o);
    CHECK_FALSE(r.complete);
    CHECK(r.stopped_in == "candidates");
    CHECK(calls == 11);
    CHECK(monotone);
    CHECK_FALSE(SLB::verify_lower_bound_2(r).valid);
  }
  {
    SLB::Lower_bound_options o; // a monitor that never stops changes nothing
    double last = -1;
    o.monitor = [&](const char*, double f) { last = f; return true; };
    const auto r = SLB::compute_lower_bound_2(mammoth, o);
    CHECK(r.complete);
    CHECK(last == 1.0);
    CHECK(r.lower_bound == lower_bound(mammoth).lower_bound);
  }
  if(SC::has_lp_solver()) {
    SLB::Lower_bound_options o;
    o.cover.always_lp = true;
    o.cover.reduce = false; // the bound rests on the LP dual and the independent contacts only
    const auto r = SLB::compute_lower_bound_2(mammoth, o);
    REQUIRE(r.cover.has_lp);
    const SLB::Lower_bound_verdict full = SLB::verify_lower_bound_2(r, (std::chrono::steady_clock::time_point::max)());
    CHECK(full.valid);
    CHECK(full.complete);
    CHECK_FALSE(full.stopped);
    CHECK(full.bound == r.lower_bound);
    CHECK(full.contacts_checked == r.contacts.size());
    // stopped in its second part: the LP dual and the independent contacts are what it proves
    std::set<std::size_t> rests_on(r.cover.independent.begin(), r.cover.independent.end());
    for(std::size_t c = 0; c < r.contacts.size(); ++c)
      if(r.cover.dual[c] != 0) rests_on.insert(c);
    REQUIRE(rests_on.size() < r.contacts.size());
    const auto partial = SLB::internal::verify_lower_bound_until(r, [](int part) { return part == 2; });
    CHECK(partial.valid);
    CHECK_FALSE(partial.complete);
    CHECK(partial.stopped);
    CHECK(partial.contacts_checked == rests_on.size());
    CHECK(partial.bound == (std::min)(r.lower_bound, (std::max)(r.cover.lp_bound, r.cover.independent.size())));
    // a wrong membership on a contact the bound rests on is found even so; one elsewhere is not
    // looked at (the bound does not depend on it), but the full check finds it
    const std::size_t on = *rests_on.begin();
    std::size_t off = 0;
    while(rests_on.count(off)) ++off;
    std::size_t s = 0;
    while(std::find(r.cover.cover.begin(), r.cover.cover.end(), s) != r.cover.cover.end()) ++s; // not a cover set
    for(std::size_t c : {on, off}) {
      auto bad = r;
      bad.maximal_sets[s][c] = !bad.maximal_sets[s][c];
      const auto v = SLB::internal::verify_lower_bound_until(bad, [](int part) { return part == 2; });
      CHECK(v.valid == (c == off));
      CHECK_FALSE(SLB::verify_lower_bound_2(bad).valid);
    }
    // stopped in its first part: nothing is proven
    const auto none = SLB::internal::verify_lower_bound_until(r, [](int) { return true; });
    CHECK_FALSE(none.valid);
    CHECK(none.stopped);
    CHECK_THAT(none.problem, Catch::Contains("time limit"));
  }
}

TEST_CASE("certificates: the checker accepts real results and rejects tampered ones", "[lower-bound][certificate]")
{
  const Pair p = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/cavity.wkt");
  const auto r = lower_bound(p);
  REQUIRE(SLB::verify_lower_bound_2(r).valid);
  {
    auto bad = r; // a contact listed that cannot move
    const std::size_t s = bad.cover.cover[0];
    std::size_t c = 0;
    while(bad.maximal_sets[s][c]) ++c;
    bad.maximal_sets[s][c] = true;
    CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("cannot move"));
  }
  {
    auto bad = r; // a cover that misses contacts
    bad.cover.cover.pop_back();
    CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("does not cover"));
  }
  {
    auto bad = r; // an unproven bound
    bad.cover.optimal = false;
    bad.cover.has_lp = false;
    bad.cover.independent.clear();
    bad.lower_bound = r.cover.cover.size();
    CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("not justified"));
    bad.cover.search_bound = bad.lower_bound; // ... unless the search's levels proved it
    CHECK(SLB::verify_lower_bound_2(bad).valid);
    bad.cover.search_bound = r.cover.cover.size() + 1; // a search bound above a cover
    CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("search's bound exceeds"));
  }
  if(SC::has_lp_solver()) {
    SLB::Lower_bound_options o;
    o.cover.always_lp = true;
    const auto with_lp = SLB::compute_lower_bound_2(p, o);
    REQUIRE(with_lp.cover.has_lp);
    CHECK(SLB::verify_lower_bound_2(with_lp).valid);
    auto bad = with_lp; // an infeasible dual
    bad.cover.optimal = false;
    for(auto& y : bad.cover.dual) y = 1;
    CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("not feasible"));
  }
  {
    auto bad = r; // "independent" contacts that share a set
    bad.cover.optimal = false;
    const auto ids = bad.ids(bad.cover.cover[0]);
    bad.cover.independent = {ids[0], ids[1]};
    CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("share a maximal set"));
  }
  {
    auto bad = r; // a motion that does not match its set
    bad.maximal_motions[bad.cover.cover[0]] = SLB::Motion_2<K>::translation(K::Vector_2(0, -1));
    CHECK_FALSE(SLB::verify_lower_bound_2(bad).valid);
  }
}

// ---------------------------------------------------------------------------------------------
// The reduction of the set cover (dominated elements and sets) against definitions written out here.

namespace {

// the elements b with no a != b such that every set holding a holds b (and, when a and b are held
// by the same sets, a < b): the definition, pair by pair
std::vector<std::size_t> undominated_by_definition(std::size_t n, const std::vector<SLB::Bitset>& sets)
{
  auto inside = [&](std::size_t a, std::size_t b) { // every set holding a holds b
    for(const auto& s : sets)
      if(s[a] && !s[b]) return false;
    return true;
  };
  std::vector<std::size_t> kept;
  for(std::size_t b = 0; b < n; ++b) {
    bool dominated = false;
    for(std::size_t a = 0; a < n && !dominated; ++a)
      dominated = a != b && inside(a, b) && (!inside(b, a) || a < b);
    if(!dominated) kept.push_back(b);
  }
  return kept;
}

// the sets inside no other set, and of equal sets the first: the definition, pair by pair
std::vector<std::size_t> maximal_by_definition(const std::vector<SLB::Bitset>& sets)
{
  std::vector<std::size_t> kept;
  for(std::size_t i = 0; i < sets.size(); ++i) {
    bool dominated = false;
    for(std::size_t j = 0; j < sets.size() && !dominated; ++j)
      dominated = j != i && sets[i].is_subset_of(sets[j]) && (sets[i] != sets[j] || j < i);
    if(!dominated) kept.push_back(i);
  }
  return kept;
}

} // namespace

TEST_CASE("set cover reduction: the transposition of 64 x 64 bits", "[set-cover][reduction]")
{
  std::mt19937_64 rng(3);
  for(int trial = 0; trial < 20; ++trial) {
    std::uint64_t rows[64], t[64];
    for(auto& x : rows) x = trial == 0 ? 0x8000000000000001ull : rng();
    std::copy(rows, rows + 64, t);
    SLB::internal::transpose_64(t);
    for(int i = 0; i < 64; ++i)
      for(int j = 0; j < 64; ++j) REQUIRE(((rows[i] >> j) & 1) == ((t[j] >> i) & 1));
  }
}

TEST_CASE("set cover reduction: dominated elements and sets match their definitions", "[set-cover][reduction]")
{
  std::mt19937 rng(5);
  for(int trial = 0; trial < 60; ++trial) {
    // up to 190 elements (three words) and 300 sets (five chunks of 64): every boundary of the
    // transposed chunks is crossed; twins and nested elements planted
    const std::size_t n = 1 + (trial * 37) % 190, m = 1 + (trial * 53) % 300;
    std::bernoulli_distribution in(0.1 + 0.1 * (trial % 8));
    std::vector<SLB::Bitset> sets(m, SLB::Bitset(n));
    for(auto& s : sets)
      for(std::size_t i = 0; i < n; ++i) s[i] = in(rng);
    for(auto& s : sets)
      for(std::size_t i = 0; i + 3 < n; i += 7) {
        s[i + 1] = s[i];          // i + 1 held by the same sets as i
        s[i + 2] = s[i + 2] || s[i]; // i + 2 in every set holding i
      }
    for(std::size_t i = 0; i < n; ++i) sets[i % m][i] = true;
    if(trial % 4 == 0 && m > 2) sets[m - 1] = sets[0]; // equal sets
    INFO("trial " << trial << ", n " << n << ", m " << m);
    CHECK(SC::undominated_elements(n, sets) == undominated_by_definition(n, sets));
    CHECK(SC::maximal_sets(sets) == maximal_by_definition(sets));
    const std::vector<std::size_t> some = undominated_by_definition(n, sets);
    const std::vector<SLB::Bitset> on_some = SC::restricted(sets, some);
    for(std::size_t s = 0; s < m; ++s)
      for(std::size_t k = 0; k < some.size(); ++k) REQUIRE(on_some[s][k] == sets[s][some[k]]);
  }
  // the deadline: nothing left out
  std::vector<SLB::Bitset> twins(5000, SLB::Bitset(2));
  for(auto& s : twins) s.set();
  CHECK(SC::undominated_elements(2, twins).size() == 1);
  CHECK(SC::undominated_elements(2, twins, std::chrono::steady_clock::now()).size() == 2);
}

TEST_CASE("set cover reduction: maximal sets of families whose elements are in hundreds of kept sets", "[set-cover][reduction]")
{
  // the kept sets through the rarest element exceed 256 here: the search goes through the AND of the
  // rarest elements' columns; the answer must stay the definition's
  std::mt19937 rng(17);
  for(int trial = 0; trial < 6; ++trial) {
    const std::size_t n = 24 + 20 * trial, m = 1500 + 300 * trial;
    std::bernoulli_distribution in(0.35 + 0.05 * trial);
    std::vector<SLB::Bitset> sets(m, SLB::Bitset(n));
    for(auto& s : sets)
      for(std::size_t i = 0; i < n; ++i) s[i] = in(rng);
    for(std::size_t k = 0; k + 1 < m; k += 5) { // subsets and equal sets of others, planted
      sets[k + 1] = sets[k];
      if(k % 10 == 0) sets[k + 1].reset(k % n);
    }
    INFO("trial " << trial << ", n " << n << ", m " << m);
    const std::vector<std::size_t> kept = SC::maximal_sets(sets);
    CHECK(kept == maximal_by_definition(sets));
    CHECK(kept.size() < m);
  }
}

TEST_CASE("set cover reduction: a round leaving out few elements of a large family keeps its sets unchecked", "[set-cover][reduction]")
{
  // checked_family_words 0: every family counts as large; each element planted as a copy of another
  // is dominated, and fewer than 1/8 of them are: the round leaves them out, the sets restricted
  // but not checked again (some then inside others), and the reduction ends there
  std::mt19937 rng(29);
  for(int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 40 + trial, m = 60 + 5 * trial;
    std::vector<SLB::Bitset> sets = bernoulli_family(rng, n, m, 0.2 + 0.01 * trial);
    for(auto& s : sets) s[1] = s[0]; // element 1 dominated by element 0 (a tie: the first kept)
    for(auto& s : sets) s[7] = s[7] || s[3]; // element 7 dominated by element 3
    INFO("trial " << trial);
    const SC::Reduction full = SC::reduce(n, sets);
    const SC::Reduction quick = SC::reduce(n, sets, (std::chrono::steady_clock::time_point::max)(), std::size_t(1) << 22, false, 0);
    REQUIRE(quick.rounds == 1);
    CHECK(!std::binary_search(quick.elements.begin(), quick.elements.end(), std::size_t(1)));
    CHECK(quick.elements.size() + quick.elements.size() / 8 >= n); // few left out
    CHECK(quick.sets.size() == sets.size()); // none left out
    CHECK(quick.restricted == SC::restricted(sets, quick.elements));
    SC::Options plain;
    plain.reduce = false;
    const std::size_t opt = SC::solve(n, sets, plain).cover.size();
    CHECK(SC::solve(quick.elements.size(), quick.restricted, plain).cover.size() == opt);
    CHECK(SC::solve(full.elements.size(), full.rounds > 0 ? full.restricted : sets, plain).cover.size() == opt);
    const SC::Result reduced = SC::solve(n, sets); // (reduced by default)
    CHECK(reduced.optimal);
    CHECK(reduced.cover.size() == opt);
  }
}

TEST_CASE("set cover reduction: the same minimum as exhaustive search on 300 seeded instances", "[set-cover][reduction]")
{
  std::mt19937 rng(11);
  std::size_t reduced = 0;
  for(int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 2 + trial % 11, m = 2 + trial % 12;
    const std::vector<SLB::Bitset> sets = bernoulli_family(rng, n, m, 0.15 + 0.1 * (trial % 6));
    INFO("trial " << trial);
    const std::size_t opt = exhaustive_minimum(n, sets);
    const SC::Reduction red = SC::reduce(n, sets);
    if(red.rounds > 0) ++reduced;
    const std::vector<SLB::Bitset>& left = red.rounds > 0 ? red.restricted : sets;
    CHECK(exhaustive_minimum(red.elements.size(), left) == opt);
    // at the fixpoint: nothing dominated is left on what is left
    CHECK(SC::undominated_elements(red.elements.size(), left).size() == red.elements.size());
    CHECK(SC::maximal_sets(left).size() == left.size());
    { // on a maximal family, saying so changes nothing
      std::vector<SLB::Bitset> maximal;
      for(std::size_t i : SC::maximal_sets(sets)) maximal.push_back(sets[i]);
      const SC::Reduction a = SC::reduce(n, maximal);
      const SC::Reduction b = SC::reduce(n, maximal, (std::chrono::steady_clock::time_point::max)(), std::size_t(1) << 22, true);
      CHECK(a.rounds == b.rounds);
      CHECK(a.elements == b.elements);
      CHECK(a.sets == b.sets);
      CHECK(a.restricted == b.restricted);
    }
    // every element left out is in every kept set holding some kept element (its dominator)
    for(std::size_t b = 0; b < n; ++b) {
      if(std::binary_search(red.elements.begin(), red.elements.end(), b)) continue;
      bool dominated = false;
      for(std::size_t a : red.elements) {
        bool inside = true;
        for(std::size_t s : red.sets) inside = inside && (!sets[s][a] || sets[s][b]);
        dominated = dominated || inside;
      }
      CHECK(dominated);
    }
    for(SC::Solver solver : {SC::Solver::exact, SC::Solver::lp}) {
      for(bool reduce : {true, false}) {
        SC::Options o;
        o.solver = solver;
        o.reduce = reduce;
        // odd trials: no quick search; then, one in two, no levels without a dual either (the LP, then the levels)
        o.quick_search_seconds = trial % 2 ? 0 : 0.25;
        o.level_search_seconds = trial % 4 == 1 ? 0 : 1;
        const SC::Result r = SC::solve(n, sets, o);
        CHECK(SC::is_cover(n, sets, r.cover));
        CHECK(r.lower_bound <= opt);
        CHECK(SC::are_independent(sets, r.independent));
        if(r.has_lp) CHECK(SC::is_dual_feasible(sets, r.dual));
        if(solver == SC::Solver::exact) {
          CHECK(r.optimal);
          CHECK(r.cover.size() == opt);
        }
        if(!reduce) CHECK(r.kernel.empty());
        for(std::size_t i : r.independent)
          if(!r.kernel.empty()) CHECK(std::binary_search(r.kernel.begin(), r.kernel.end(), i));
      }
    }
    // on a core of the elements (forced here; by default only on families of millions of
    // memberships): the same minimum, and the bound proven on the core alone
    SC::Options core;
    core.core_memberships = 0;
    core.quick_search_seconds = trial % 2 ? 0 : 0.25;
    core.level_search_seconds = trial % 4 == 1 ? 0 : 1;
    const SC::Result c = SC::solve(n, sets, core);
    CHECK(c.optimal);
    CHECK(c.cover.size() == opt);
    CHECK(SC::is_cover(n, sets, c.cover));
    CHECK(SC::are_independent(sets, c.independent));
    if(c.has_lp) CHECK(SC::is_dual_feasible(sets, c.dual));
    if(!c.kernel.empty()) {
      CHECK(std::is_sorted(c.kernel.begin(), c.kernel.end()));
      CHECK(exhaustive_minimum(c.kernel.size(), SC::restricted(sets, c.kernel)) == opt); // the core alone proves it
    }
  }
  CHECK(reduced > 150); // most instances have something to leave out
}

TEST_CASE("set cover core: restrictions read through transposed columns match their definition", "[set-cover][reduction]")
{
  std::mt19937 rng(20261220);
  for(int trial = 0; trial < 12; ++trial) {
    const std::size_t n = 70 + 37 * trial, m = 50 + 61 * trial; // several blocks of 64 sets and of 64 elements
    const auto sets = bernoulli_family(rng, n, m, trial % 3 == 0 ? 0.05 : 0.4);
    SC::internal::Element_columns columns(sets);
    SC::internal::Core_restrictions state; // the core grows at its end, as in solve()
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::shuffle(order.begin(), order.end(), rng);
    for(std::size_t k : {std::size_t(1), std::size_t(5), n / 2, n / 2 + 1, n}) {
      const std::vector<std::size_t> elements(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k));
      bool stopped = false;
      const auto got = SC::internal::maximal_restrictions(sets, elements, columns, state, (std::chrono::steady_clock::time_point::max)(), stopped);
      CHECK(!stopped);
      // by definition: the restrictions, the first of each distinct non-empty one, the maximal ones
      std::vector<SLB::Bitset> all(m, SLB::Bitset(k));
      for(std::size_t i = 0; i < m; ++i)
        for(std::size_t j = 0; j < k; ++j) all[i][j] = sets[i][elements[j]];
      std::vector<SLB::Bitset> distinct;
      std::vector<std::size_t> of;
      for(std::size_t i = 0; i < all.size(); ++i)
        if(all[i].any() && std::find(distinct.begin(), distinct.end(), all[i]) == distinct.end()) {
          distinct.push_back(all[i]);
          of.push_back(i);
        }
      std::vector<SLB::Bitset> expected_sets;
      std::vector<std::size_t> expected_of;
      for(std::size_t i = 0; i < distinct.size(); ++i) {
        bool inside = false;
        for(std::size_t j = 0; j < distinct.size() && !inside; ++j) inside = j != i && distinct[i].is_subset_of(distinct[j]);
        if(!inside) { expected_sets.push_back(distinct[i]); expected_of.push_back(of[i]); }
      }
      CHECK(got.first == expected_sets);
      CHECK(got.second == expected_of);
      // a cover of the restrictions (the greedy one), lifted to sets of the family: each has its
      // slot's restriction, and together they cover at least what the first sets having them cover
      const std::vector<std::size_t> cover = SC::greedy_cover(k, got.first);
      const std::vector<std::size_t> lifted = SC::internal::lifted_cover(sets, elements, got.first, got.second, cover, columns,
                                                                         (std::chrono::steady_clock::time_point::max)());
      REQUIRE(lifted.size() == cover.size());
      SLB::Bitset by_lift(n), by_first(n);
      for(std::size_t j = 0; j < lifted.size(); ++j) {
        REQUIRE(lifted[j] < m);
        CHECK(got.first[cover[j]].is_subset_of(all[lifted[j]]));
        by_lift |= sets[lifted[j]];
        by_first |= sets[got.second[cover[j]]];
      }
      CHECK(by_lift.count() >= by_first.count());
    }
  }
}

TEST_CASE("set cover reduction: bundled shapes, the same bound and minimum with and without it", "[lower-bound][reduction]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "mammoth", "four_notch"}) {
    INFO(name);
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    SLB::Lower_bound_options with, without;
    without.cover.reduce = false;
    const auto a = checked_lower_bound(p, with), b = checked_lower_bound(p, without);
    CHECK(a.cover.optimal);
    CHECK(b.cover.optimal);
    CHECK(a.lower_bound == b.lower_bound);
    CHECK(a.cover.cover.size() == b.cover.cover.size());
    CHECK(SC::is_cover(a.contacts.size(), a.maximal_sets, a.cover.cover));
    CHECK(b.cover.kernel.empty());
    REQUIRE_FALSE(a.cover.kernel.empty()); // every bundled shape has dominated contacts
    CHECK(a.cover.kernel.size() < a.contacts.size());
    CHECK(a.cover.reduced_sets <= a.maximal_sets.size());
    SLB::Lower_bound_options on_core; // the core strategy of very large families, forced
    on_core.cover.core_memberships = 0;
    const auto c = checked_lower_bound(p, on_core);
    CHECK(c.cover.optimal);
    CHECK(c.lower_bound == b.lower_bound);
    REQUIRE_FALSE(c.cover.kernel.empty());
    const auto v = SLB::verify_lower_bound_2(c, (std::chrono::steady_clock::time_point::max)(), SLB::Check_scope::what_the_bound_rests_on);
    CHECK(v.valid);
    CHECK(v.bound == c.lower_bound);
    CHECK_FALSE(v.stopped);
    CHECK(v.complete == (v.contacts_checked == c.contacts.size()));
    if(!v.complete) CHECK(v.contacts_checked < c.contacts.size());
  }
}

TEST_CASE("contact subsets: labelled, checked, never above the bound of all the contacts", "[lower-bound][subset]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "mammoth", "four_notch"}) {
    INFO(name);
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const auto full = checked_lower_bound(p, SLB::Lower_bound_options());
    REQUIRE(full.cover.optimal);
    CHECK(full.sampled_ids.empty());
    CHECK(full.contacts_sampled == full.contacts.size());
    const std::size_t n = full.contacts.size();
    for(std::size_t m : {std::size_t(1), std::size_t(7), n / 3, n / 2, n - 1}) {
      INFO(m << " of " << n);
      SLB::Lower_bound_options o;
      o.max_contacts = m;
      const auto r = checked_lower_bound(p, o);
      REQUIRE(r.contacts.size() == m);
      CHECK(r.contacts_sampled == n);
      REQUIRE(r.sampled_ids.size() == m);
      CHECK(r.sampled_ids == SLB::evenly_spaced_ids(n, m));
      for(std::size_t i = 0; i < m; ++i) { // the sampled contacts themselves, renumbered
        const auto& c = r.contacts[i];
        const auto& f = full.contacts[r.sampled_ids[i]];
        CHECK(c.id == i);
        CHECK(c.point == f.point);
        CHECK(c.kind == f.kind);
        CHECK(c.normals == f.normals);
      }
      CHECK(r.cover.optimal);
      CHECK(r.lower_bound <= full.lower_bound);
      // the full minimum cover's motions free every contact of the subset: its minimum is at most theirs
      for(const auto& c : r.contacts) {
        bool freed = false;
        for(std::size_t s : full.cover.cover) freed = freed || SLB::is_feasible(c, full.maximal_motions[s]);
        CHECK(freed);
      }
      // the same subset named by its ids, in any order: the same family and bound
      SLB::Lower_bound_options by_ids;
      by_ids.contact_ids = r.sampled_ids;
      std::reverse(by_ids.contact_ids.begin(), by_ids.contact_ids.end());
      by_ids.max_contacts = 2; // the explicit ids take precedence
      const auto q = checked_lower_bound(p, by_ids);
      CHECK(q.sampled_ids == r.sampled_ids);
      CHECK(as_id_sets(q.maximal_sets) == as_id_sets(r.maximal_sets));
      CHECK(q.lower_bound == r.lower_bound);
      std::ostringstream os;
      SLB::write_lower_bound_json(os, r);
      CHECK_THAT(os.str(), Catch::Contains("\"contact_subset\": {\"sampled\": " + std::to_string(n) + ", \"used\": " + std::to_string(m)));
    }
    // a subset of all of them, or more than there are, is the full run
    SLB::Lower_bound_options all;
    all.max_contacts = n + 5;
    const auto a = checked_lower_bound(p, all);
    CHECK(a.sampled_ids.empty());
    CHECK(as_id_sets(a.maximal_sets) == as_id_sets(full.maximal_sets));
    std::ostringstream os;
    SLB::write_lower_bound_json(os, a);
    CHECK_THAT(os.str(), Catch::Contains("\"contact_subset\": null"));
    // bad ids: out of range, repeated
    SLB::Lower_bound_options bad;
    bad.contact_ids = {0, n};
    CHECK_THROWS_AS(SLB::compute_lower_bound_2(p, bad), SLB::Invalid_input);
    bad.contact_ids = {1, 0, 1};
    CHECK_THROWS_AS(SLB::compute_lower_bound_2(p, bad), SLB::Invalid_input);
  }
  // the checker holds a subset's ids to what they claim
  const Pair p = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/mammoth.wkt");
  SLB::Lower_bound_options o;
  o.max_contacts = 30;
  const auto r = checked_lower_bound(p, o);
  auto bad = r;
  std::swap(bad.sampled_ids[0], bad.sampled_ids[1]);
  CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("not increasing"));
  bad = r;
  bad.sampled_ids.back() = r.contacts_sampled;
  CHECK_FALSE(SLB::verify_lower_bound_2(bad).valid);
  bad = r;
  bad.sampled_ids.pop_back();
  CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("differ in number"));
  bad = r;
  bad.sampled_contacts[r.sampled_ids[3]].point = bad.sampled_contacts[r.sampled_ids[4]].point;
  CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("contact 3 is not sampled contact"));
  CHECK(SLB::evenly_spaced_ids(10, 4) == std::vector<std::size_t>{0, 2, 5, 7});
  CHECK(SLB::evenly_spaced_ids(3, 8) == std::vector<std::size_t>{0, 1, 2});
  CHECK(SLB::evenly_spaced_ids(5, 0).empty());
}

TEST_CASE("contact subsets grown until the cover frees every contact: the bound of all the contacts", "[lower-bound][subset]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "mammoth", "four_notch"}) {
    INFO(name);
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const auto full = checked_lower_bound(p, SLB::Lower_bound_options());
    REQUIRE(full.cover.optimal);
    const std::size_t n = full.contacts.size();
    for(std::size_t m : {std::size_t(4), n / 4, n / 2})
    for(std::size_t reach : {std::size_t(0), std::size_t(2), SLB::Lower_bound_options().grow_neighbours}) {
      INFO("from " << m << " of " << n << ", neighbours " << reach);
      SLB::Lower_bound_options o;
      o.max_contacts = m;
      o.grow_contacts = true;
      o.grow_neighbours = reach;
      const auto r = checked_lower_bound(p, o);
      CHECK(r.cover.optimal);
      CHECK(r.lower_bound == full.lower_bound); // the subset's minimum, once its cover frees everything, is the full one
      CHECK(r.contact_rounds >= 1);
      if(r.sampled_ids.empty()) continue; // grown to every contact: the full run itself
      REQUIRE(r.frees_all_sampled);
      CHECK(r.sampled_contacts.size() == n);
      for(const auto& c : full.contacts) { // every contact freed by a motion of the cover, by the reference predicate
        bool freed = false;
        for(std::size_t s : r.cover.cover) freed = freed || SLB::is_feasible(c, r.maximal_motions[s]);
        CHECK(freed);
      }
      std::ostringstream os;
      SLB::write_lower_bound_json(os, r);
      CHECK_THAT(os.str(), Catch::Contains("\"rounds\": " + std::to_string(r.contact_rounds) + ", \"frees_all_sampled\": true"));
    }
  }
  // a claim the cover does not make good is refused
  const Pair p = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/mammoth.wkt");
  SLB::Lower_bound_options o;
  o.max_contacts = 4;
  const auto r = checked_lower_bound(p, o);
  REQUIRE_FALSE(r.frees_all_sampled);
  REQUIRE(r.cover.optimal);
  auto bad = r;
  bad.frees_all_sampled = true;
  CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("is freed by no motion of the cover"));
  o.grow_contacts = true;
  const auto g = checked_lower_bound(p, o);
  REQUIRE(g.frees_all_sampled);
  bad = g;
  bad.cover.optimal = false;
  CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("not proven minimum"));
  bad = g;
  bad.sampled_contacts.clear();
  CHECK_FALSE(SLB::verify_lower_bound_2(bad).valid);
}

TEST_CASE("contact subsets grown without being asked above grow_above contacts, else all of them", "[lower-bound][subset]")
{
  for(const char* name : {"cavity", "spiral", "dumbbell", "mammoth", "four_notch"}) {
    INFO(name);
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    SLB::Lower_bound_options o;
    const auto full = checked_lower_bound(p, o); // below 3000 contacts: all of them
    REQUIRE(full.sampled_ids.empty());
    REQUIRE_FALSE(full.grown_automatically);
    const std::size_t n = full.contacts.size();
    o.grow_above = n - 1;
    o.grow_from = n / 4;
    const auto r = checked_lower_bound(p, o);
    CHECK(r.lower_bound == full.lower_bound);
    CHECK(r.cover.optimal);
    if(!r.sampled_ids.empty()) { // the growth proved the minimum of all the contacts
      CHECK(r.grown_automatically);
      CHECK(r.frees_all_sampled);
      std::ostringstream os;
      SLB::write_lower_bound_json(os, r);
      CHECK_THAT(os.str(), Catch::Contains("\"frees_all_sampled\": true, \"grown_automatically\": true"));
    } else { // else the complete run
      CHECK_FALSE(r.grown_automatically);
      CHECK(r.maximal_sets == full.maximal_sets);
    }
    o.grow_above = n; // not above: all of them
    const auto same = checked_lower_bound(p, o);
    CHECK(same.sampled_ids.empty());
    CHECK(same.maximal_sets == full.maximal_sets);
    o.grow_above = 0; // never
    CHECK(checked_lower_bound(p, o).sampled_ids.empty());
  }
  const Pair p = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/mammoth.wkt");
  SLB::Lower_bound_options o;
  o.grow_above = 10;
  o.grow_from = 20;
  o.max_contacts = 40; // a subset asked for: no growth
  auto r = checked_lower_bound(p, o);
  CHECK(r.contacts.size() == 40);
  CHECK(r.contact_rounds == 1);
  CHECK_FALSE(r.grown_automatically);
  // a greedy cover not proven minimum ends the growth (after a round or two here): the complete run follows
  o.max_contacts = 0;
  o.cover.solver = SLB::Set_cover::Solver::greedy;
  SLB::Lower_bound_options greedy_all = o;
  greedy_all.grow_above = 0;
  const auto all = checked_lower_bound(p, greedy_all);
  r = checked_lower_bound(p, o);
  CHECK(r.sampled_ids.empty());
  CHECK_FALSE(r.grown_automatically);
  CHECK(r.lower_bound == all.lower_bound);
  // ... and when that one is stopped, the grown round's bound stands, on its subset
  int runs = 0;
  o.monitor = [&](const char* phase, double) { return std::string(phase) != "contacts" || ++runs < 2; };
  r = checked_lower_bound(p, o);
  CHECK(runs >= 2); // (a greedy cover proven minimum lets the growth go on: a round may be the one stopped)
  CHECK(r.complete);
  CHECK(r.grown_automatically);
  CHECK(r.contacts.size() == 20);
  CHECK_FALSE(r.frees_all_sampled);
  CHECK(r.lower_bound <= all.lower_bound);
}

TEST_CASE("a subset's minimum cover exchanged for one whose motions free more of the sampled contacts", "[lower-bound][subset]")
{
  std::size_t cases = 0, improved = 0;
  for(const char* name : {"cavity", "spiral", "dumbbell", "mammoth", "four_notch"}) {
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    for(std::size_t m : {std::size_t(3), std::size_t(6), std::size_t(12), std::size_t(25)}) {
      INFO(name << ", " << m << " contacts");
      SLB::Lower_bound_options o;
      o.max_contacts = m;
      const auto r = checked_lower_bound(p, o);
      if(r.sampled_ids.empty() || !r.cover.optimal) continue;
      ++cases;
      const std::vector<std::size_t> before = SLB::internal::not_freed_by_cover(r);
      auto x = r;
      const std::vector<std::size_t> left = SLB::internal::exchange_for_freeing(x, (std::chrono::steady_clock::time_point::max)());
      CHECK(x.cover.cover.size() == r.cover.cover.size()); // still a minimum cover of the subset
      CHECK(SC::is_cover(m, x.maximal_sets, x.cover.cover));
      CHECK(SLB::verify_lower_bound_2(x).valid);
      CHECK(left.size() <= before.size());
      if(left.size() < before.size()) ++improved;
      // what it returns is what the reference predicate says of the new cover
      std::vector<std::size_t> reference;
      for(std::size_t c = 0; c < x.sampled_contacts.size(); ++c) {
        bool freed = false;
        for(std::size_t s : x.cover.cover) freed = freed || SLB::is_feasible(x.sampled_contacts[c], x.maximal_motions[s]);
        if(!freed) reference.push_back(c);
      }
      CHECK(left == reference);
      // past its deadline: the cover as it was
      auto y = r;
      CHECK(SLB::internal::exchange_for_freeing(y, std::chrono::steady_clock::now()) == before);
      CHECK(y.cover.cover == r.cover.cover);
    }
  }
  INFO(improved << " of " << cases << " covers improved");
  CHECK(cases >= 10);
  CHECK(improved >= 1); // the exchange does something on these shapes
}

TEST_CASE("certificates: a bound on the reduced instance rests on its contacts", "[lower-bound][certificate][reduction]")
{
  const Pair mammoth = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/mammoth.wkt");
  const auto r = lower_bound(mammoth);
  REQUIRE(r.cover.optimal);
  REQUIRE_FALSE(r.cover.kernel.empty());
  std::set<std::size_t> rests_on(r.cover.kernel.begin(), r.cover.kernel.end());
  rests_on.insert(r.cover.independent.begin(), r.cover.independent.end());
  // stopped after the contacts of the reduced instance: the whole bound is proven
  const auto partial = SLB::internal::verify_lower_bound_until(r, [](int part) { return part == 2; });
  CHECK(partial.valid);
  CHECK(partial.stopped);
  CHECK_FALSE(partial.complete);
  CHECK(partial.bound == r.lower_bound);
  CHECK(partial.contacts_checked == rests_on.size());
  // a wrong membership on one of them is found so; one elsewhere only by the full check
  std::size_t off = 0;
  while(rests_on.count(off)) ++off;
  std::size_t s = 0;
  while(std::find(r.cover.cover.begin(), r.cover.cover.end(), s) != r.cover.cover.end()) ++s;
  for(std::size_t c : {*rests_on.begin(), off}) {
    auto bad = r;
    bad.maximal_sets[s][c] = !bad.maximal_sets[s][c];
    CHECK(SLB::internal::verify_lower_bound_until(bad, [](int part) { return part == 2; }).valid == (c == off));
    CHECK_FALSE(SLB::verify_lower_bound_2(bad).valid);
  }
  auto bad = r; // a contact id out of range
  bad.cover.kernel.push_back(r.contacts.size());
  CHECK_THAT(SLB::verify_lower_bound_2(bad).problem, Catch::Contains("out of range"));
  std::ostringstream os;
  SLB::write_lower_bound_json(os, r);
  CHECK_THAT(os.str(), Catch::Contains("\"reduced\": {\"contacts\": " + std::to_string(r.cover.kernel.size())));
}

TEST_CASE("certificates: the filtered membership test is is_feasible(), degenerate motions included", "[lower-bound][certificate]")
{
  for(const char* name : {"cavity", "mammoth", "four_notch"}) {
    const Pair p = SLB::read_interlocked_pair_wkt_file<K>(std::string(DIVSEP_DATA_DIR) + "/" + name + ".wkt");
    const auto contacts = SLB::sample_contact_points(p, 3, SLB::Vertex_model::strong);
    const SLB::internal::Filtered_feasibility<K> filtered(contacts);
    std::vector<std::size_t> all(contacts.size());
    std::iota(all.begin(), all.end(), std::size_t(0));
    std::vector<SLB::Motion_2<K>> motions;
    for(std::size_t c = 0; c < contacts.size(); c += 5) {
      const auto& x = contacts[c];
      for(int s : {1, -1}) {
        motions.push_back(SLB::Motion_2<K>::rotation(x.point, s));                                  // on every normal of x
        motions.push_back(SLB::Motion_2<K>::rotation(x.point + (FT(7) / FT(3)) * x.normals[0], s));        // on one normal line
        motions.push_back(SLB::Motion_2<K>::rotation(x.point + K::Vector_2(FT(1) / FT(10), FT(-2) / FT(7)), s));
      }
      const K::Vector_2 t(-x.normals[0].y(), x.normals[0].x()); // along the edge: a right angle with its normal
      motions.push_back(SLB::Motion_2<K>::translation(t));
      motions.push_back(SLB::Motion_2<K>::translation(-t));
      motions.push_back(SLB::Motion_2<K>::translation(x.normals[0]));
    }
    INFO(name << ": " << motions.size() << " motions");
    std::size_t mismatches = 0, calls = 0;
    for(const auto& m : motions)
      filtered.for_each(m, all, [&](std::size_t k, std::size_t c, bool f) {
        ++calls;
        if(k != c || f != SLB::is_feasible(contacts[c], m)) ++mismatches;
      });
    CHECK(calls == motions.size() * contacts.size());
    CHECK(mismatches == 0);
  }
}

TEST_CASE("lower-bound JSON carries the certificate", "[lower-bound][json]")
{
  const Pair p = SLB::read_interlocked_pair_wkt_file<K>(DIVSEP_DATA_DIR "/dumbbell.wkt");
  const auto r = lower_bound(p);
  std::ostringstream os;
  SLB::write_lower_bound_json(os, r);
  const std::string j = os.str();
  CHECK_THAT(j, Catch::Contains("\"format\": \"divsep-lower-bound-1\""));
  CHECK_THAT(j, Catch::Contains("\"lower_bound\": " + std::to_string(r.lower_bound)));
  CHECK_THAT(j, Catch::Contains("\"type\":\"rotation\"") || Catch::Contains("\"type\":\"translation\""));
  CHECK_THAT(j, Catch::Contains("\"search\": null")); // settled by the quick search: no level proved anything
  CHECK(std::count(j.begin(), j.end(), '{') == std::count(j.begin(), j.end(), '}'));
  auto levels = r; // a bound proven by the search's levels is written out
  levels.cover.search_bound = 2;
  std::ostringstream os2;
  SLB::write_lower_bound_json(os2, levels);
  CHECK_THAT(os2.str(), Catch::Contains("\"search\": 2,"));
}

// ---------------------------------------------------------------------------------------------
// The floating-point baselines of the exactness benchmark (benchmark/baselines/float_baselines.h) and
// their exact judge.

#include <float_baselines.h> // the benchmark's baselines (target divsep_float_baselines)

namespace {

// A comb with integer vertices: with K = 3 every contact, normal and crossing of normal lines is
// a multiple of 1/2, so doubles make no error at all. Its exact bound and rounded contacts.
struct Dyadic_comb
{
  typedef divsep_baseline::Double_kernel KD;
  const Pair comb = SLB::read_interlocked_pair_wkt<K>(
    "POLYGON((0 0, 2 0, 4 0, 7 0, 7 3, 6 3, 6 1, 5 1, 5 3, 4 3, 4 1, 3 1, 3 3, 2 3, 2 1, 1 1, 1 3, 0 3))");
  const SLB::Lower_bound_2<K> exact = lower_bound(comb);
  const std::vector<SLB::Contact_point_2<KD>> cd = divsep_baseline::rounded_contacts<KD>(exact.contacts);

  divsep_baseline::Judgement judge(const SLB::Maximal_family_2<KD>& f) const
  {
    return divsep_baseline::judge<K>(exact.contacts, exact.maximal_sets, f, SC::Options(), 0);
  }
};

} // namespace

TEST_CASE("float baselines: where doubles are exact, float_pairwise is the exact method", "[baseline]")
{
  const Dyadic_comb d;
  const auto& exact = d.exact;
  const auto f = divsep_baseline::float_pairwise<Dyadic_comb::KD>(d.cd);
  CHECK(as_id_sets(f.sets) == as_id_sets(exact.maximal_sets));
  const auto j = d.judge(f);
  CHECK(j.status == "ok");
  CHECK(j.lower_bound == exact.lower_bound);
  CHECK(j.invalid_cover == 0);
  CHECK(j.invalid_sets == 0);
  CHECK(j.unsound_sets == 0);
  CHECK(j.missed == 0);
  // the triangulated variant only samples triangle centroids: valid sets, but it misses some
  const auto t = d.judge(divsep_baseline::float_triangulated<Dyadic_comb::KD>(d.cd));
  CHECK(t.invalid_sets == 0);
  CHECK(t.unsound_sets == 0);
}

TEST_CASE("float baselines: the judge catches invalid, unsound and missing sets", "[baseline]")
{
  typedef Dyadic_comb::KD KD;
  const Dyadic_comb d;
  const auto& exact = d.exact;
  const auto& cd = d.cd;
  const auto clean = divsep_baseline::float_pairwise<KD>(cd);
  auto judge = [&](const SLB::Maximal_family_2<KD>& f) { return d.judge(f); };
  {
    // a set whose motion is replaced by a translation into the normal of one of its edge contacts
    auto f = clean;
    std::size_t s = 0, c = SLB::Bitset::npos;
    for(; s < f.sets.size() && c == SLB::Bitset::npos; ++s)
      for(std::size_t i = f.sets[s].find_first(); i != SLB::Bitset::npos; i = f.sets[s].find_next(i))
        if(cd[i].kind == SLB::Contact_kind::edge) { c = i; break; }
    REQUIRE(c != SLB::Bitset::npos);
    --s;
    f.motions[s] = SLB::Motion_2<KD>::translation(-cd[c].normals[0]);
    const auto j = judge(f);
    CHECK(j.invalid_sets == 1);
    CHECK(j.unsound_sets == 0); // the set itself is still a feasible set (of its old motion)
  }
  {
    // a set with every contact: no rigid motion frees it, and the "bound" drops to 1
    auto f = clean;
    SLB::Bitset all(exact.contacts.size());
    all.set();
    f.sets.push_back(all);
    f.motions.push_back(SLB::Motion_2<KD>::translation(KD::Vector_2(0, 1)));
    const auto j = judge(f);
    CHECK(j.unsound_sets == 1);
    CHECK(j.invalid_sets >= 1);
    CHECK(j.lower_bound == 1);
    CHECK(j.lower_bound < exact.lower_bound);
  }
  {
    // one maximal set dropped: missed
    auto f = clean;
    f.sets.pop_back();
    f.motions.pop_back();
    CHECK(judge(f).missed == 1);
  }
  {
    // a contact in no set: no cover, no bound
    auto f = clean;
    for(auto& s : f.sets) s[0] = false;
    CHECK(judge(f).status == "a contact in no set");
  }
}

// ---------------------------------------------------------------------------------------------
// The adversarial families of the exactness benchmark (benchmark/baselines/adversarial_inputs.h):
// float_pairwise's bound itself is wrong on them, above the exact one or below it.

#include <adversarial_inputs.h>

namespace {

// A generated member as divsep reads it (through its WKT), its exact bound with the certificate
// checked, and the algebraic method's family and bound, which must be the same.
struct Adversarial
{
  typedef divsep_baseline::Double_kernel KD;
  Pair pair;
  SLB::Lower_bound_2<K> exact;
  std::vector<SLB::Contact_point_2<KD>> cd;
  SLB::Maximal_family_2<KD> family; // float_pairwise's
  divsep_baseline::Judgement pairwise;

  explicit Adversarial(const CGAL::Polygon_2<K>& a) : pair(through_wkt(a)), exact(checked(pair)), cd(divsep_baseline::rounded_contacts<KD>(exact.contacts))
  {
    SLB::Lower_bound_options o;
    o.engine = SLB::Candidate_engine::cone_arrangement;
    const auto algebraic = SLB::compute_lower_bound_2(pair, o);
    CHECK(algebraic.lower_bound == exact.lower_bound);
    CHECK(as_id_sets(algebraic.maximal_sets) == as_id_sets(exact.maximal_sets));
    family = divsep_baseline::float_pairwise<KD>(cd);
    pairwise = divsep_baseline::judge<K>(exact.contacts, exact.maximal_sets, family, SC::Options(), 0);
  }

  static Pair through_wkt(const CGAL::Polygon_2<K>& a)
  {
    std::ostringstream os;
    SLB::write_interlocked_pair_wkt(os, Pair(a));
    const Pair p = SLB::read_interlocked_pair_wkt<K>(os.str());
    CHECK(p.atomic() == a);
    return p;
  }

  static SLB::Lower_bound_2<K> checked(const Pair& p)
  {
    SLB::Lower_bound_2<K> r = lower_bound(p);
    CHECK(SLB::verify_lower_bound_2(r).valid);
    CHECK(r.cover.optimal);
    return r;
  }
};

} // namespace

TEST_CASE("float baselines: concurrent slits make float_pairwise's bound too high", "[baseline][adversarial]")
{
  std::size_t too_high = 0;
  for(unsigned seed = 0; seed < 6; ++seed) {
    INFO("concurrent slits " << seed);
    Point q;
    const CGAL::Polygon_2<K> a = divsep_baseline::concurrent_slits<K>(seed, &q);
    CHECK(a.size() == 12);
    const Adversarial m(a);
    // the mechanism, exactly: three tips (reflex vertices) whose normal lines pass through q, and
    // a minimum cover that uses the rotation about q freeing all three
    SLB::Bitset tips(m.exact.contacts.size());
    for(const auto& c : m.exact.contacts)
      for(const auto& n : c.normals)
        if(c.kind == SLB::Contact_kind::concave && CGAL::collinear(q, c.point, c.point + n)) tips.set(c.id);
    REQUIRE(tips.count() == 3);
    bool at_q = false;
    for(std::size_t s : m.exact.cover.cover)
      at_q = at_q || (m.exact.maximal_motions[s].is_rotation() && m.exact.maximal_motions[s].center == q && tips.is_subset_of(m.exact.maximal_sets[s]));
    CHECK(at_q);
    // no other centre frees the three tips: every exact set holding them is a rotation about q
    for(std::size_t s = 0; s < m.exact.maximal_sets.size(); ++s)
      if(tips.is_subset_of(m.exact.maximal_sets[s])) CHECK(m.exact.maximal_motions[s].center == q);
    CHECK(m.exact.lower_bound == 2);
    REQUIRE(m.pairwise.status == "ok");
    CHECK(m.pairwise.lower_bound >= m.exact.lower_bound);
    if(m.pairwise.lower_bound > m.exact.lower_bound) {
      ++too_high;
      // it lost the three-tip set: no float set holds the three tips
      for(const auto& s : m.family.sets) CHECK(!tips.is_subset_of(s));
    }
  }
  CHECK(too_high >= 2);
}

TEST_CASE("float baselines: near-concurrent slits make float_pairwise's bound too low", "[baseline][adversarial]")
{
  std::size_t too_low = 0;
  for(unsigned seed = 0; seed < 6; ++seed) {
    INFO("near-concurrent slits " << seed);
    Point q;
    divsep_baseline::concurrent_slits<K>(seed, &q);
    const CGAL::Polygon_2<K> a = divsep_baseline::near_concurrent_slits<K>(seed);
    const Adversarial m(a);
    // the third tip's normal line misses q now, and no motion frees the three tips together
    SLB::Bitset tips(m.exact.contacts.size());
    std::size_t through_q = 0;
    for(const auto& c : m.exact.contacts)
      if(c.kind == SLB::Contact_kind::concave && (c.point == a.vertex(2) || c.point == a.vertex(6) || c.point == a.vertex(10))) {
        tips.set(c.id);
        for(const auto& n : c.normals) through_q += CGAL::collinear(q, c.point, c.point + n);
      }
    REQUIRE(tips.count() == 3);
    CHECK(through_q == 2);
    for(const auto& s : m.exact.maximal_sets) CHECK(!tips.is_subset_of(s));
    // the doubles cannot see a shift of 1e-20: the rounded contacts are the concurrent polygon's
    const Adversarial concurrent(divsep_baseline::concurrent_slits<K>(seed));
    REQUIRE(m.cd.size() == concurrent.cd.size());
    for(std::size_t i = 0; i < m.cd.size(); ++i) CHECK(m.cd[i].point == concurrent.cd[i].point);
    REQUIRE(m.pairwise.status == "ok");
    CHECK(m.pairwise.lower_bound == concurrent.pairwise.lower_bound);
    if(m.pairwise.lower_bound < m.exact.lower_bound) {
      ++too_low;
      CHECK(m.pairwise.unsound_sets > 0); // its three-tip set: no rigid motion frees it
    }
  }
  CHECK(too_low >= 2);
}

TEST_CASE("float baselines: parallel notches make the orientation form of the test too low", "[baseline][adversarial]")
{
  std::size_t too_low = 0;
  for(unsigned seed = 0; seed < 6; ++seed) {
    INFO("parallel notches " << seed);
    const CGAL::Polygon_2<K> a = divsep_baseline::parallel_notches<K>(seed);
    CHECK(a.size() == 16);
    // point-symmetric: the walls of opposite notches are exactly parallel
    for(std::size_t i = 0; i < 8; ++i) CHECK(CGAL::parallel(a.edge(i), a.edge(i + 8)));
    const Adversarial m(a);
    // the paper's cross product keeps its far centres' sets sound here; CGAL::orientation in
    // doubles cancels to 0 at them and accepts sets no rigid motion frees
    CHECK(m.pairwise.unsound_sets == 0);
    const auto j = divsep_baseline::judge<K>(m.exact.contacts, m.exact.maximal_sets,
                                             divsep_baseline::float_pairwise<Adversarial::KD>(m.cd, divsep_baseline::Float_sign::orientation),
                                             SC::Options(), 0);
    REQUIRE(j.status == "ok");
    if(j.lower_bound < m.exact.lower_bound) {
      ++too_low;
      CHECK(j.unsound_sets > 0);
    }
  }
  CHECK(too_low >= 2);
}
